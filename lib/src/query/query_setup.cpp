#include "throwkit/query/query_setup.hpp"

#include <algorithm>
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
    lim.speed_cap = std::min(std::strtod(value_of(meta, "cap", "inf").c_str(), nullptr), rs.profile.cart_speed_max);
    lim.rotation_cap = rs.profile.cart_rot_speed_max;
  }
  return lim;
}

LimitScale run_limit_scale(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& hedgehog_path,
                           const LimitScale& given, std::string* warning) {
  const LimitScale built = limit_scale_of(meta, hedgehog_path);
  if (warning) {
    warning->clear();
    if (built.velocity > given.velocity || built.cartesian_factor(1) > given.cartesian_factor(1))
      *warning = hedgehog_path + " was built at limit scale " + built.text() + ", its speeds exceed this run's " +
                 given.text() + ": the query keeps only the throws within this run's limits (build it at " +
                 given.text() + " to plan from all of its cells)";
  }
  return smaller_limit_scale(built, given);
}

}  // namespace throwkit::query
