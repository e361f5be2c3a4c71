// The tip's motion from the joints' motion on a revolute chain: its twist and the twist's first
// and second time derivatives, exactly, in one forward pass; and upper bounds on the tip's
// derivatives up to the fourth from upper bounds on the joints' speeds, accelerations and jerks.
// The trajectory planner uses both to prove the Cartesian limits between the instants it
// evaluates (docs/trajectory.md, "Limits, and what is proved").
#pragma once

#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/revolute_chain.hpp"

namespace throwkit {

//! Tip linear velocity v [m/s], angular velocity w [rad/s], their derivatives a [m/s^2] and dw
//! [rad/s^2], and second derivatives j [m/s^3] and ddw [rad/s^3], in the base frame (v, a, j of
//! the tip point).
struct TipMotion {
  Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), dw = Eigen::Vector3d::Zero();
  Eigen::Vector3d j = Eigen::Vector3d::Zero(), ddw = Eigen::Vector3d::Zero();
};

//! The 6 x n geometric Jacobian (rows 0-2 linear, 3-5 angular) without heap storage.
using TipJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, RevoluteChain::kMaxDof>;

//! Upper bounds of the norms of the tip's time derivatives: linear[k] of the k-th derivative of
//! its position (1 speed, 2 acceleration, 3 jerk, 4 snap), angular[k] of the (k-1)-th derivative
//! of its angular velocity; index 0 unused.
struct TipDerivativeBounds {
  double linear[5] = {}, angular[5] = {};
  //! The jerk bounds (order 3) with the joint jerks' own part J(q) q⃛ left out: the part of the
  //! tip's jerk that stays continuous where a joint's jerk jumps.
  double linear_rest3 = 0, angular_rest3 = 0;
};

//! Tip motion of one chain. Immutable; share between threads.
class TipMotionModel {
 public:
  explicit TipMotionModel(const RevoluteChain& chain);
  int dof() const { return chain_.dof(); }
  //! The tip's motion at (q, q̇, q̈, q⃛) (arrays of dof() entries; dddq null = zero joint jerks,
  //! the jerk is then the part the joint jerks x do not touch: add J(q) x); with `jac`, also
  //! the geometric Jacobian at q (as RevoluteChain::jacobian).
  TipMotion at(const double* q, const double* dq, const double* ddq, const double* dddq = nullptr,
               TipJacobian* jac = nullptr) const;
  //! The twist and its derivative only (j and ddw left zero): cheaper.
  TipMotion twist_rate(const double* q, const double* dq, const double* ddq) const;
  //! Given |q̇_i| <= d1[i], |q̈_i| <= d2[i], |q⃛_i| <= d3[i] over a time span, the tip's
  //! derivatives there, whatever the configuration (only the fixed distances between consecutive
  //! joint origins enter). Orders 1-3 always hold; order 4 only where every joint's jerk is
  //! constant (a jump of a joint jerk is an impulse of the snap).
  TipDerivativeBounds derivative_bounds(const double* d1, const double* d2, const double* d3) const;
  //! An upper bound of the tip point's distance from joint i's origin (0-based), whatever the
  //! configuration: the sum of the offsets between consecutive joint origins from i on. It
  //! bounds the linear part of the Jacobian's column i.
  double reach(int i) const { return reach_[static_cast<std::size_t>(i)]; }

 private:
  template <bool kJerk>
  TipMotion motion(const double* q, const double* dq, const double* ddq, const double* dddq, TipJacobian* jac) const;
  RevoluteChain chain_;
  std::vector<double> length_;  // |o_{i+1} - o_i|: joint i's origin to the next one's (the tip's for the last)
  std::vector<double> reach_;   // sum of length_ from i on
};

}  // namespace throwkit
