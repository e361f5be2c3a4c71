// Bottle touchdown: inelastic impact about the lowest outline corner; a base that comes down flat
// on both corners (at once, or after rotating onto the second) sticks or pivots on one of them;
// then the energy check of whether the rotation about the pivot carries the centre of mass over it.
#include <algorithm>
#include <cmath>

#include "throwkit/flip/bottle.hpp"

namespace throwkit {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Base corners closer in height than this touch down together [m] (a tilt of 0.0015 rad for the
// default bottle): contact is not instantaneous at a finer scale.
constexpr double kFlatHeight = 1e-4;

// The pivot after an impact and the motion about it.
struct Pivot {
  int corner = 0;
  Eigen::Vector2d r;  // pivot to COM [m]
  double omega = 0;   // rate about the pivot [rad/s]
};

// Inelastic impact at corner c alone: angular momentum about it is conserved.
Pivot single_impact(const BottleParams& p, const Eigen::Vector2d& c, int corner, const Eigen::Vector2d& com,
                    const Eigen::Vector2d& v_com, double omega) {
  const double m = p.mass(), I = p.inertia_com();
  const Eigen::Vector2d r = com - c;
  return {corner, r, (I * omega + m * cross(r, v_com)) / (I + m * r.squaredNorm())};
}

// Both base corners a, b on the floor at once (no slip, no bounce): if the normal impulses that
// stop the bottle on both are compressive it stays, else the corner that would have to be pulled
// lifts and the impact is at the other alone.
Pivot flat_impact(const BottleParams& p, const Eigen::Vector2d& a, int ia, const Eigen::Vector2d& b, int ib,
                  const Eigen::Vector2d& com, const Eigen::Vector2d& v_com, double omega) {
  const double m = p.mass(), I = p.inertia_com();
  // N_a + N_b = -m v_y and, for the angular momentum about the COM to vanish,
  // (a_x - c_x) N_a + (b_x - c_x) N_b = -I omega + (y_base - c_y) J_x with J_x = -m v_x.
  const double y_base = 0.5 * (a.y() + b.y());
  const double total = -m * v_com.y(), moment = -I * omega + (y_base - com.y()) * (-m * v_com.x());
  const double n_b = (moment - (a.x() - com.x()) * total) / (b.x() - a.x());
  const double n_a = total - n_b;
  if (n_a >= 0 && n_b >= 0) return {n_a >= n_b ? ia : ib, com - (n_a >= n_b ? a : b), 0.0};
  return n_a < 0 ? single_impact(p, b, ib, com, v_com, omega) : single_impact(p, a, ia, com, v_com, omega);
}

}  // namespace

BottleLanding bottle_landing(const BottleParams& p, const BottleState& s) {
  BottleLanding out;
  const auto corners = bottle_corners(p, s);
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (corners[i].y() < corners[k].y()) k = i;
  out.corner = k;
  out.base_contact = k >= 2;
  out.tilt = bottle_tilt(s.theta);

  const double m = p.mass(), I = p.inertia_com();
  const Eigen::Vector2d com = bottle_com(p, s), v_com = bottle_com_velocity(p, s);
  // The impulse acts at P, so angular momentum about P is conserved through the impact;
  // afterwards the body rotates about the fixed P (no slip, no bounce).
  Pivot pv = single_impact(p, corners[k], k, com, v_com, s.omega);
  if (out.base_contact) {
    const int q = k == 2 ? 3 : 2;
    const Eigen::Vector2d pq = corners[q] - corners[k];
    if (pq.y() < kFlatHeight) {
      out.impacts = 2;
      pv = flat_impact(p, corners[k], k, corners[q], q, com, v_com, s.omega);
    } else if (pv.omega * pq.x() < 0) {
      // The rotation about P brings the other base corner Q down (its vertical speed is
      // omega (Q - P)_x): the bottle turns onto its base, gravity changing its rate on the way,
      // and the base lands flat with P at rest.
      const double i_p = I + m * pv.r.squaredNorm(), h_flat = p.height - p.com_offset();
      const double w2 = pv.omega * pv.omega + 2 * m * p.gravity * (pv.r.y() - h_flat) / i_p;
      if (w2 > 0) {
        // flat: P at the origin, Q along the floor, the COM above the base's middle
        const double side = pq.x() > 0 ? 1 : -1, w = std::copysign(std::sqrt(w2), pv.omega);
        const Eigen::Vector2d P0(0, 0), Q0(2 * p.radius * side, 0), c0(p.radius * side, h_flat);
        const Eigen::Vector2d v0 = w * Eigen::Vector2d(-c0.y(), c0.x());
        pv = flat_impact(p, P0, k, Q0, q, c0, v0, w);
        out.impacts = 2;
      }
    }
  }
  k = pv.corner;
  out.corner = k;
  const Eigen::Vector2d r = pv.r;
  const double omega = pv.omega;
  const double i_p = I + m * r.squaredNorm();
  out.omega_after = omega;
  out.kinetic_after = 0.5 * i_p * omega * omega;
  out.barrier = m * p.gravity * (r.norm() - r.y());
  if (!out.base_contact) {
    out.outcome = BottleOutcome::toppled;  // landed on its top or side
    return out;
  }
  // along the base, P to Q, in the frame of r (the flat base's, after a second impact)
  const Eigen::Vector2d u = corners[k == 2 ? 3 : 2] - corners[k];
  out.com_inside = r.x() * u.x() >= 0;
  // COM horizontal speed is −ω' r_y (r_y >= 0), so it moves toward the apex above P iff ω' r_x > 0.
  const bool toward_apex = out.omega_after * r.x() > 0;
  const bool over = toward_apex && out.kinetic_after > out.barrier;
  out.outcome = (out.com_inside != over) ? BottleOutcome::upright : BottleOutcome::toppled;
  return out;
}

BottleOutcome bottle_tilt_outcome(const BottleState& s, const BottleParams& p, double tol) {
  const auto c = bottle_corners(p, s);
  const double base_low = std::min(c[2].y(), c[3].y()), top_low = std::min(c[0].y(), c[1].y());
  return (base_low <= top_low && bottle_tilt(s.theta) <= tol) ? BottleOutcome::upright
                                                              : BottleOutcome::toppled;
}

}  // namespace throwkit
