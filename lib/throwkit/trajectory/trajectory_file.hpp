// The TRAJECTORY .tkb file: every planned throw of a run as its constant-jerk pieces plus one
// summary row per throw (docs/FORMAT.md, docs/trajectory.md; schema in trajectory_schema.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/io/schema.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/robot/limit_scale.hpp"
#include "throwkit/scene/scene_meta.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::trajectory {

inline constexpr const char* kKindTrajectory = "TRAJECTORY";

//! Run-wide metadata of a TRAJECTORY file.
struct TrajectoryMeta {
  std::string robot, robot_sha256, limits, limits_sha256, command;
  std::string base, tip;        //!< chain links
  std::string tool = "throw-traj";
  double rate = 1000;           //!< sample rate the release instant is aligned to [Hz]
  double release_delay = 0;     //!< gripper command lead [s]
  bool cartesian = true;        //!< built with the Cartesian limits enforced
  LimitScale limit_scale;       //!< the derating planned with (`limit_scale`, absent = 1)
  std::optional<scene::SceneRecord> scene;  //!< the scene planned around (throw-plan), if any
};

//! The robot part of the metadata: `robot`'s URDF, the profile at `limits_path` (hashed here),
//! the chain's links; the tool's name and command line.
TrajectoryMeta trajectory_meta_for(const RobotModel& robot, const std::string& limits_path, const std::string& tool,
                                   const std::string& command);

//! One planned throw with its input row.
struct TrajectoryRecord {
  long row = 0;  //!< row of the input THROWSET (0 for a single --q/--dq state)
  Eigen::VectorXd start, q_r, dq_r;  //!< start at rest, release state [rad, rad/s]
  Eigen::VectorXd ddq_r;  //!< release acceleration [rad/s^2] (empty: zero)
  Eigen::Vector3d target = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  //!< [m]
  ThrowTrajectory tr;
};

//! Column names of the `throws` summary table for DOF joints, in order (without_ddq: those of
//! files written before the release acceleration, which read as ddq = 0).
std::vector<std::string> trajectory_throw_columns(int dof, bool without_ddq = false);

//! Builds the file: arrays `throws` (one summary row per record) and `pieces` (rows throw index,
//! joint, t0, dt, q, dq, ddq, jerk); metadata of `meta` plus dof, version, count.
tkb::SchemaWriter make_trajectory_writer(const std::vector<TrajectoryRecord>& records, const TrajectoryMeta& meta);

//! A read TRAJECTORY file.
struct TrajectoryFile {
  TrajectoryMeta meta;
  std::vector<TrajectoryRecord> records;
};
//! Opens and checks PATH (kind, columns, piece order and continuity) and every value a reader
//! uses (the bounds of a file the planner writes): rate > 0 and release_delay in [0, kMaxTrajectoryDuration]; every number of `throws`
//! finite (the target may be all NaN: none), `throw`, `slowest_joint` and `brake_proportional`
//! integers in range, 0 <= t_start_pad <= t_release <= t_end <= kMaxTrajectoryDuration, t_gripper
//! = t_release - release_delay; each joint's pieces from t = 0 to at most t_end, at rest at its
//! start value and at the release state (q, dq) at t_release (1e-6 relative); errors: file_error
//! (exit 3).
TrajectoryFile read_trajectory_file(const std::string& path);

}  // namespace throwkit::trajectory
