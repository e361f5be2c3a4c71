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

}  // namespace throwkit
