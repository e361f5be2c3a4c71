// The start pose of a throw when none is given: the Panda's and FR3's ready pose
// (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4) for a 7-joint arm whose limits hold it, else the middle of
// every joint's range.
#pragma once

#include <Eigen/Core>

#include "throwkit/robot/robot.hpp"

namespace throwkit {

Eigen::VectorXd ready_pose(const RobotModel& robot);

}  // namespace throwkit
