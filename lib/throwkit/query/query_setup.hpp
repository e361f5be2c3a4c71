// What a query needs besides its files: the limits of the arm it throws with, read from the
// hedgehog's metadata (the Cartesian speed cap it was built with) and the robot's profile.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "throwkit/query/throw_solver.hpp"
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
//! the hedgehog's Cartesian cap (`cartesian_limit`, `cap` in its metadata; the rotation cap from
//! the profile).
ThrowLimits query_limits(const std::vector<std::pair<std::string, std::string>>& hedgehog_meta, const RobotSetup& rs,
                         SpeedLimits speeds);

}  // namespace throwkit::query
