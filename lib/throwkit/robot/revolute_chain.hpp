// Fast forward kinematics of a serial chain of revolute joints, built once from a KDL chain:
// T(q) = E0 Rz(q1) E1 Rz(q2) ... Rz(qn) En with fixed rigid transforms E_i. Position, pose and
// the geometric Jacobian (column i = z_i x (p_tip - p_i)) without allocation or virtual calls;
// the hedgehog build evaluates it millions of times (KDL's solvers cost ~1.6 us per call).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>

namespace throwkit {

//! A rigid transform: rotation R and translation t [m]; x -> R x + t.
struct Rigid {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();

  Rigid operator*(const Rigid& o) const { return {R * o.R, R * o.t + t}; }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const { return R * p + t; }
  Rigid inverse() const { return {R.transpose(), -(R.transpose() * t)}; }
  //! this * Rz(angle) with c = cos(angle), s = sin(angle): only the first two columns change.
  Rigid rotz(double c, double s) const {
    Rigid out;
    out.R.col(0) = c * R.col(0) + s * R.col(1);
    out.R.col(1) = c * R.col(1) - s * R.col(0);
    out.R.col(2) = R.col(2);
    out.t = t;
    return out;
  }
};

//! A chain of revolute joints in the product form above. Immutable; share between threads.
class RevoluteChain {
 public:
  static constexpr int kMaxDof = 32;  //!< fixed-size scratch in the Jacobian
  //! Converts a KDL chain (revolute and fixed joints only; unit scale, zero offset). Checks
  //! the product form against KDL's own segment poses; throws input_error for a prismatic
  //! joint and internal_error when the conversion does not reproduce KDL.
  static RevoluteChain from_kdl(const KDL::Chain& chain);
  //! Builds a chain directly from its n + 1 fixed transforms.
  explicit RevoluteChain(std::vector<Rigid> links);
  RevoluteChain() = default;

  int dof() const { return static_cast<int>(E_.size()) - 1; }
  const std::vector<Rigid>& links() const { return E_; }

  //! Tip pose in the base frame; q has dof() entries [rad].
  Rigid pose(const double* q) const;
  //! Tip position in the base frame [m].
  Eigen::Vector3d position(const double* q) const { return pose(q).t; }
  //! Tip position p [m] and the 3 x dof linear-velocity Jacobian Jv [m/s per rad/s]
  //! (Jv must already have dof() columns: no allocation here).
  void linear_jacobian(const double* q, Eigen::Vector3d& p, Eigen::Matrix<double, 3, Eigen::Dynamic>& Jv) const;
  //! 6 x dof geometric Jacobian (rows 0-2 linear, rows 3-5 angular), as KDL's ChainJntToJacSolver.
  void jacobian(const double* q, Eigen::Vector3d& p, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const;
  //! The same with the whole tip pose (one pass: a caller that needs both pays the trig once).
  void jacobian(const double* q, Rigid& tip, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const;
  //! The same from cos q_i and sin q_i, interleaved (cs[2i], cs[2i+1]): for a caller that keeps
  //! them for configurations it sees again.
  void jacobian_cs(const double* cs, Rigid& tip, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const;
  //! Axis of joint i (0-based) at configuration q: a point on it and its unit direction.
  void joint_axis(const double* q, int i, Eigen::Vector3d& point, Eigen::Vector3d& dir) const;
  //! The chain of only the joints flagged in `moving` (size dof()); the others are folded into
  //! the fixed transforms at their value in q.
  RevoluteChain hold(const std::vector<bool>& moving, const double* q) const;

 private:
  std::vector<Rigid> E_;
};

}  // namespace throwkit
