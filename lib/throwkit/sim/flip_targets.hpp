// A FLIPSET's flips as simulated throws: its bottle as the scene's object, and per trajectory the
// planned touchdown of the bottle's base centre (the target throw-sim measures the landing from).
// The trajectories come from throw-traj run on that FLIPSET; each names its FLIPSET row.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/flip/flipset.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/sim/mjcf_scene.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace throwkit::sim {

//! The FLIPSET's bottle, held by its top at the TCP along its bottle axis.
ObjectSpec bottle_object(const FlipsetFile& flips, double upright_tol);

//! Where flip `row` lands its bottle's base centre, world frame [m]: the top touches down at
//! `land_x` along the throwing plane's outward axis (the release tip's direction from the base
//! z axis), `grip_height` above `land_z`, and the base is `height` from the top along the pitch
//! `land_pitch` (upright: straight below the top, on the surface).
Eigen::Vector3d flip_landing_point(const RobotModel& robot, const FlipsetFile& flips, long row);

//! The landing point of every trajectory's FLIPSET row. file_error (exit 3) naming FLIPS_PATH when
//! a trajectory's row is past its last row, or a trajectory's release configuration is not that
//! row's (1e-6 rad): it was not planned from it. (read_flipset checks the robot.)
std::vector<Eigen::Vector3d> flip_targets(const trajectory::TrajectoryFile& file, const FlipsetFile& flips,
                                          const RobotModel& robot, const std::string& flips_path);

}  // namespace throwkit::sim
