// The two-finger hand looks the same turned by pi about its z axis (either finger may be on
// either side), so a turn of the last joint that orients it is only defined modulo pi.
#pragma once

#include <cmath>

namespace throwkit {

//! Angle folded into (-pi/2, pi/2]: the smallest turn equivalent to `a` for a symmetric hand.
inline double fold_half_turn(double a) {
  a = std::remainder(a, 2 * M_PI);
  if (a > M_PI / 2) a -= M_PI;
  if (a <= -M_PI / 2) a += M_PI;
  return a;
}

//! The last joint's axis counts as the hand's z axis when |axis . z| is above this.
constexpr double kHandAxisAlignDot = 0.999;

//! The turn of the last joint that puts a direction with tip-frame components (x, y, .) on the
//! hand's x axis (either way), i.e. across neither finger; axis_dot = that joint's axis . the
//! hand's z (its sign says which way the joint turns the hand).
inline double turn_to_hand_x(double x, double y, double axis_dot) {
  return (axis_dot > 0 ? 1 : -1) * fold_half_turn(std::atan2(y, x));
}

}  // namespace throwkit
