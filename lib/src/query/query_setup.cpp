#include "throwkit/query/query_setup.hpp"

#include <cstdlib>

#include "throwkit/core/error.hpp"

namespace throwkit::query {

namespace {

std::string value_of(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& key,
                     const std::string& fallback) {
  for (const auto& kv : meta)
    if (kv.first == key) return kv.second;
  return fallback;
}

}  // namespace

const char* speed_limits_name(SpeedLimits s) { return s == SpeedLimits::constant ? "constant" : "stoppable"; }

ThrowLimits query_limits(const std::vector<std::pair<std::string, std::string>>& meta, const RobotSetup& rs,
                         SpeedLimits speeds) {
  ThrowLimits lim;
  lim.q_min = rs.robot.limits().q_min;
  lim.q_max = rs.robot.limits().q_max;
  lim.dq_max = rs.robot.limits().dq_max;
  if (speeds == SpeedLimits::stoppable) {
    if (rs.profile.ddq_max.size() != rs.robot.dof())
      throw file_error(rs.limits_path, "stoppable release speeds need joint_acceleration_max (one per joint)");
    lim.ddq_max = rs.profile.ddq_max;
  }
  if (value_of(meta, "cartesian_limit", "false") == "true") {
    lim.speed_cap = std::strtod(value_of(meta, "cap", "inf").c_str(), nullptr);
    lim.rotation_cap = rs.profile.cart_rot_speed_max;
  }
  return lim;
}

}  // namespace throwkit::query
