// Exact prefilters of the query's match (docs/query.md, "Best-first search"): tests that prove
// a hedgehog slot cannot yield a throw before its BRT states are searched. Each is widened by a
// relative 1e-9 so that rounding never drops a slot that could.
#pragma once

#include <cmath>

namespace throwkit::query {

//! Lowest release speed [m/s] that reaches horizontal distance r at a drop dz (release above
//! the box; negative: below it) under gravity g, at the best pitch:
//! v^2 = g (sqrt(r^2 + dz^2) - dz). Drag only raises it.
inline double min_release_speed(double g, double r, double dz) {
  const double hyp = std::sqrt(r * r + dz * dz);
  const double e = dz > 0 ? r * r / (hyp + dz) : hyp - dz;
  return std::sqrt(g * e);
}

//! The pitches [rad] the BRT states of one pitch cell have, with the sines and cosines of
//! twice its ends (kept so that may_be_slower needs no trigonometry).
struct PitchBand {
  double lo = INFINITY, hi = -INFINITY;  //!< lo > hi: the cell holds no state
  double sin_lo = 0, cos_lo = 0, sin_hi = 0, cos_hi = 0;  //!< of 2 lo and 2 hi
  static PitchBand of(double lo, double hi) {
    return {lo, hi, std::sin(2 * lo), std::cos(2 * lo), std::sin(2 * hi), std::cos(2 * hi)};
  }
};

//! Whether a state of the band (distance in (r_lo, r_hi), drop at most dz) can be slower than
//! vb under gravity g (drag only raises a state's speed). A state of distance r, drop h and
//! pitch p has v^2 = g r^2 / D, D = r sin 2p + h (1 + cos 2p); D grows with r (for 0 < p <
//! pi/2) and with h, so v^2 >= g r_lo^2 / max_p D(r_hi, dz, p) over the band. D(r_hi, dz, .) =
//! R cos(2p - psi) + dz is unimodal in p: its slope at the band's ends says where it peaks.
//! True (no proof) for a band outside (0, pi/2) or r_lo <= 0.
inline bool may_be_slower(const PitchBand& b, double vb, double g, double r_lo, double r_hi, double dz) {
  if (!(b.lo <= b.hi)) return false;
  if (!(b.lo > 0 && b.hi < M_PI / 2) || !(r_lo > 0)) return true;
  double d;
  if (!(r_hi * b.cos_lo - dz * b.sin_lo > 0)) d = r_hi * b.sin_lo + dz * (1 + b.cos_lo);       // falls from lo
  else if (!(r_hi * b.cos_hi - dz * b.sin_hi < 0)) d = r_hi * b.sin_hi + dz * (1 + b.cos_hi);  // rises to hi
  else d = std::sqrt(r_hi * r_hi + dz * dz) + dz;                                            // peaks inside
  if (!(d > 0)) return false;  // no flight reaches the window from there
  return vb * vb * d > g * r_lo * r_lo * (1 - 1e-9);
}

//! Whether every throw of yaw phi (from the tip's outward radial direction) and a pitch in
//! [lo, hi] (an interval shorter than pi, given by cos and sin of its ends) points into the
//! palm of a hand whose z axis is z = (radial, tangential, up) in the tip's radial frame: the
//! velocity's component along z is a sinusoid in the pitch, negative at both ends of such an
//! interval, it is negative all along. Turning joint 1 (vertical) turns the hand and the
//! radial frame together, so the answer belongs to the configuration and the direction alone.
inline bool into_palm(const double z[3], double cos_phi, double sin_phi, double cos_lo, double sin_lo, double cos_hi,
                      double sin_hi) {
  constexpr double kMargin = 1e-9;  // of the unit velocity: rounding stays on the solver's side
  const double a = z[0] * cos_phi + z[1] * sin_phi;
  return a * cos_lo + z[2] * sin_lo < -kMargin && a * cos_hi + z[2] * sin_hi < -kMargin;
}

}  // namespace throwkit::query
