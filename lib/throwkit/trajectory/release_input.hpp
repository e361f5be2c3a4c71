// Release states read from a file: a THROWSET .tkb (hedgehog-query's output, array `throws`) or a
// FLIPSET (flip-solve's, array `flips`), f64 rows x C, columns read by name (q1..qN, dq1..dqN,
// optional ddq1..ddqN and target_x, target_y, target_z).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/query/throw_table.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit::trajectory {

using query::kKindThrowset;  // the kind hedgehog-query writes (query/throw_table.hpp)

//! One release state of the file.
struct ReleaseRow {
  long row = 0;  //!< 0-based row in the file
  Eigen::VectorXd q, dq;  //!< release state [rad, rad/s]
  Eigen::VectorXd ddq;    //!< release acceleration [rad/s^2] (columns ddq1..N; zero without them)
  Eigen::Vector3d target;  //!< target point [m] (NaN when the file has no target columns)
  bool ball = true;        //!< a point-mass throw (THROWSET); false for a FLIPSET's bottle flip
};

//! Reads every row (or only row `only` when >= 0) of PATH for `robot`'s arm. Errors (file_error,
//! exit 3): neither a THROWSET nor a FLIPSET; made for another robot (its robot_sha256 differs
//! from the URDF's) or another chain (base, tip), both named; missing column q<i>/dq<i>;
//! non-finite entries. `only` past the last row -> ValueError "row K is past the last row (N rows)".
std::vector<ReleaseRow> read_release_states(const std::string& path, const RobotModel& robot, long only = -1);

}  // namespace throwkit::trajectory
