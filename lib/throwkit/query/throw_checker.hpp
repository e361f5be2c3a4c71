// Independent verification of a throw: the release tip pose and velocity from KDL's velocity
// forward kinematics (pose and twist J dq in one pass; not the fast revolute chain the solver
// used), then the flight from there with the
// BRT's own flight model (closed form or RK4 with drag) down to the box height. A throw is
// returned only when it lands within the tolerance of the box and keeps every limit.
#pragma once

#include <string>

#include <Eigen/Core>

#include "throwkit/flight/flight.hpp"
#include "throwkit/query/throw_solver.hpp"
#include "throwkit/robot/kinematics.hpp"

namespace throwkit::query {

//! The checker; holds KDL solvers, so one object per thread.
class ThrowChecker {
 public:
  ThrowChecker(const RobotModel& robot, const ThrowLimits& limits, const flight::Model& flight);

  //! Landing error [m] of throw t at `target` (base frame), +inf when it never comes down to
  //! the box height; `why` (when given) names the first broken limit ("" when none).
  double landing_error(const Throw& t, const Eigen::Vector3d& target, std::string* why = nullptr);

 private:
  Kinematics kin_;
  ThrowLimits limits_;
  flight::Model flight_;
};

}  // namespace throwkit::query
