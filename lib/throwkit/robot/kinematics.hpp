// Forward kinematics and the geometric Jacobian of a RobotModel's chain, through KDL.
// Hot loops use RevoluteChain (revolute_chain.hpp), which is tested against this.
#pragma once

#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "throwkit/robot/robot.hpp"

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
  //! Tip pose and twist (linear velocity of the tip origin, then angular velocity, base frame)
  //! at joint velocity dq: J(q) dq, by KDL's velocity recursion in one pass over the chain.
  void pose_and_twist(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::Isometry3d& pose,
                      Eigen::Matrix<double, 6, 1>& twist);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit
