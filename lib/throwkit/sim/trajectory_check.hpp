// Checks that a TRAJECTORY file may be executed on the loaded robot: planned for the same URDF
// (SHA-256) and chain, and within the URDF's joint position and velocity limits at every sample.
#pragma once

#include <string>

#include "throwkit/robot/robot.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace throwkit::sim {

//! file_error(path, ...) (exit 3) when the file's robot_sha256, base or tip differ from `robot`'s,
//! or when a throw's q(t) leaves [q_min, q_max] by more than 1e-6 rad or |dq(t)| exceeds dq_max by
//! more than 1e-6 rad/s at any multiple of `step` [s] or at its release instant.
void check_trajectory_for_robot(const trajectory::TrajectoryFile& file, const RobotModel& robot,
                                const std::string& path, double step);

}  // namespace throwkit::sim
