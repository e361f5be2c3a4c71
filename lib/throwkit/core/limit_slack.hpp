// The one relative slack to which a limit counts as held. A value computed at a limit (an LP
// vertex, a joint velocity scaled onto its bound, a twist at the rotation cap) lands there only up
// to rounding: the query's checker accepts a throw with this slack, so every later stage (the
// trajectory planner, its Cartesian checks) must accept the same throw with the same slack.
#pragma once

namespace throwkit {

constexpr double kLimitRelSlack = 1e-9;
//! The largest value / limit ratio that counts as held.
constexpr double kLimitRatioMax = 1 + kLimitRelSlack;

//! |value| within `limit` up to the shared relative slack (false for NaN).
inline bool within_limit(double value, double limit) {
  return value <= limit * (1 + kLimitRelSlack) && value >= -limit * (1 + kLimitRelSlack);
}

}  // namespace throwkit
