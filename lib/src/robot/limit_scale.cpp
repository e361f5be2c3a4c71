#include "throwkit/robot/limit_scale.hpp"

#include <algorithm>
#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit {

namespace {

constexpr const char* kKinds = "velocity, acceleration, jerk, cartesian";

double factor(const std::string& text, const std::string& what) {
  double f = 0;
  if (!parse_finite(text, f) || !(f > 0 && f <= 1))
    throw ValueError("limit_scale", "limit scale " + what + "must be a number in (0, 1], got '" + text + "'");
  return f;
}

}  // namespace

double LimitScale::cartesian_factor(int order) const {
  return cartesian * (order == 1 ? velocity : order == 2 ? acceleration : jerk);
}

std::string LimitScale::text() const {
  if (velocity == acceleration && velocity == jerk && cartesian == 1) return format_double(velocity);
  return "velocity=" + format_double(velocity) + ",acceleration=" + format_double(acceleration) +
         ",jerk=" + format_double(jerk) + ",cartesian=" + format_double(cartesian);
}

LimitScale parse_limit_scale(const std::string& text) {
  LimitScale s;
  if (text.find('=') == std::string::npos) {
    s.velocity = s.acceleration = s.jerk = factor(text, "");
    return s;
  }
  bool seen[4] = {false, false, false, false};
  size_t pos = 0;
  while (true) {
    const size_t comma = text.find(',', pos);
    const std::string item = text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const size_t eq = item.find('=');
    const std::string kind = item.substr(0, eq);
    double* slot[4] = {&s.velocity, &s.acceleration, &s.jerk, &s.cartesian};
    const char* names[4] = {"velocity", "acceleration", "jerk", "cartesian"};
    int k = 0;
    while (k < 4 && kind != names[k]) ++k;
    if (eq == std::string::npos || k == 4)
      throw ValueError("limit_scale", "limit scale: '" + item + "' is not KIND=F with KIND one of " + kKinds);
    if (seen[k]) throw ValueError("limit_scale", "limit scale: " + kind + " is given twice");
    seen[k] = true;
    *slot[k] = factor(item.substr(eq + 1), kind + " ");
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return s;
}

LimitScale smaller_limit_scale(const LimitScale& a, const LimitScale& b) {
  LimitScale s;
  s.velocity = std::min(a.velocity, b.velocity);
  s.acceleration = std::min(a.acceleration, b.acceleration);
  s.jerk = std::min(a.jerk, b.jerk);
  s.cartesian = std::min(a.cartesian, b.cartesian);
  return s;
}

RobotSetup scale_limits(RobotSetup rs, const LimitScale& s) {
  if (s.unit()) return rs;
  rs.robot = rs.robot.with_speed_scale(s.velocity);
  LimitsProfile& p = rs.profile;
  p.ddq_max *= s.acceleration;
  p.dddq_max *= s.jerk;
  p.cart_speed_max *= s.cartesian_factor(1);
  p.cart_rot_speed_max *= s.cartesian_factor(1);
  p.cart_accel_max *= s.cartesian_factor(2);
  p.cart_rot_accel_max *= s.cartesian_factor(2);
  p.cart_jerk_max *= s.cartesian_factor(3);
  p.cart_rot_jerk_max *= s.cartesian_factor(3);
  return rs;
}

tkb::KeySpec limit_scale_key() {
  return {"limit_scale", tkb::MetaType::text, "",
          "derating the limits were scaled by (`--limit-scale`, docs/robot.md \"Derating\"): `F`, or "
          "`velocity=F,acceleration=F,jerk=F,cartesian=F`; absent = 1 (every limit at 100 %)",
          tkb::Presence::optional};
}

void add_limit_scale(std::vector<std::pair<std::string, std::string>>& meta, const LimitScale& scale) {
  if (!scale.unit()) meta.emplace_back("limit_scale", scale.text());
}

LimitScale limit_scale_of(const std::vector<std::pair<std::string, std::string>>& meta, const std::string& file) {
  for (const auto& [k, v] : meta)
    if (k == "limit_scale") {
      try {
        return parse_limit_scale(v);
      } catch (const ValueError& e) {
        throw file_error(file, std::string("metadata limit_scale: ") + e.what());
      }
    }
  return LimitScale{};
}

}  // namespace throwkit
