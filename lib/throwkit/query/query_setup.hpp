// What a query needs besides its files: the limits of the arm it throws with, read from the
// hedgehog's metadata (the Cartesian speed cap it was built with) and the robot's profile.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "throwkit/query/throw_solver.hpp"
#include "throwkit/robot/limit_scale.hpp"
#include "throwkit/robot/robot.hpp"

namespace throwkit::query {

//! How the joint speed at release is bounded.
enum class SpeedLimits {
  stoppable,  //!< |dq_i| <= min(dq_max_i, sqrt(2 ddq_max_i d_i)): the arm can reach and brake from it
  constant,   //!< |dq_i| <= dq_max_i (the report's model)
};
const char* speed_limits_name(SpeedLimits s);

//! The query's limits for `robot` (position and speed from the URDF; with stoppable, the
//! profile's joint_acceleration_max, input_error naming the key when the profile has none) and
//! the hedgehog's Cartesian cap (`cartesian_limit`, `cap` in its metadata, lowered to the
//! profile's Cartesian speed when that is smaller: a derated `rs`, scale_limits; the rotation
//! cap from the profile).
ThrowLimits query_limits(const std::vector<std::pair<std::string, std::string>>& hedgehog_meta, const RobotSetup& rs,
                         SpeedLimits speeds);

//! The derating of a run with a hedgehog built at its own `limit_scale` (absent = 1) and
//! `given` (the run's --limit-scale): kind by kind the smaller of the two, so that neither the
//! query nor the trajectories go above either. When the hedgehog's speeds are above the given
//! scale (its velocity or Cartesian speed factor is larger), `warning` (if not null) is set to one
//! line saying so (its speeds exceed the run's; the query refuses the throws above the run's
//! limits), else cleared. A malformed `limit_scale` -> file_error naming `hedgehog_path`.
LimitScale run_limit_scale(const std::vector<std::pair<std::string, std::string>>& hedgehog_meta,
                           const std::string& hedgehog_path, const LimitScale& given, std::string* warning);

}  // namespace throwkit::query
