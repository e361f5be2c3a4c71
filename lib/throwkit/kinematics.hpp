// Forward kinematics and the geometric Jacobian of a RobotModel's chain, through KDL, plus a
// fast position-only FK for hot loops.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "throwkit/robot.hpp"

namespace throwkit {

//! FK + Jacobian with its own KDL solvers and scratch space: one object per thread.
//! Copies the model's chain, so the model may be destroyed first.
class Kinematics {
 public:
  explicit Kinematics(const RobotModel& model);
  ~Kinematics();
  Kinematics(Kinematics&&) noexcept;
  Kinematics& operator=(Kinematics&&) noexcept;  //!< a moved-from object may only be destroyed or assigned

  int dof() const;
  //! Tip position in the base frame [m]. q.size() must equal dof().
  Eigen::Vector3d position(const Eigen::VectorXd& q);
  //! Tip pose in the base frame.
  Eigen::Isometry3d pose(const Eigen::VectorXd& q);
  //! 6 x dof geometric Jacobian in the base frame: rows 0-2 linear velocity of the tip origin
  //! [m/s per rad/s], rows 3-5 angular velocity [rad/s per rad/s].
  void jacobian(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, Eigen::Dynamic>& J);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

//! Tip position only, without KDL: the chain is folded into fixed frames M_0..M_n with every
//! joint turned to rotate about z, so p = M_0 Rz(q_1) M_1 ... Rz(q_n) M_n * 0. No allocation;
//! immutable after construction, share between threads freely.
class PositionFk {
 public:
  explicit PositionFk(const RobotModel& model);

  int dof() const { return static_cast<int>(R_.size()) - 1; }
  //! Tip position in the base frame [m]. q.size() must equal dof().
  Eigen::Vector3d position(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  std::vector<Eigen::Matrix3d> R_;  // rotation of M_k
  std::vector<Eigen::Vector3d> p_;  // translation of M_k [m]
};

}  // namespace throwkit
