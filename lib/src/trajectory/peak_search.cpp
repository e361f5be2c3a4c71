// The largest exact limit ratio of the tip's Cartesian quantities near a given instant: a local
// maximum search on exact values (no proof). Every value it returns was attained, so it is a
// lower bound of the worst ratio over the phase; the Cartesian time-scaling search steers on it
// and proves only the scale it settles on (docs/trajectory.md, "Slowing down").
#include <algorithm>
#include <cmath>
#include <vector>

#include "throwkit/core/bracket_max.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::trajectory {

namespace {

// The search stops once the bracket around the peak is this narrow [s]: near a smooth maximum
// the value's error is quadratic in the time's, far below the scale search's 1 % band.
constexpr double kPeakTimeTol = 2e-3;

double ratio(double value, double limit) { return std::isfinite(limit) ? value / limit : 0; }

}  // namespace

CartesianPeaks Planner::peak_near(const ThrowTrajectory& tr, double t0, double t1, double guess,
                                  double window, bool jerk) const {
  CartesianPeaks best;
  const int n = tr.dof();
  if (!(t1 > t0)) return best;
  std::size_t cur[RevoluteChain::kMaxDof] = {};
  double q[RevoluteChain::kMaxDof], dq[RevoluteChain::kMaxDof], ddq[RevoluteChain::kMaxDof];
  double dddq[RevoluteChain::kMaxDof];
  // the largest ratio at t, kept in best when it is the largest so far; with `jerk`, the joint
  // jerks are those of the pieces running at t inside [t0, t1] (at t1, those ending there)
  const auto f = [&](double t) {
    tr.state(t, cur, q, dq, ddq);
    if (jerk) {
      const bool from_left = t >= t1;
      for (int i = 0; i < n; ++i) {
        const std::vector<Piece>& ps = tr.joints[static_cast<std::size_t>(i)];
        std::size_t c = cur[i];
        if (from_left && c > 0 && ps[c].t0 >= t) --c;
        const Piece& p = ps[c];
        const bool inside = from_left ? t > p.t0 && t <= p.t0 + p.dt : t >= p.t0 && t < p.t0 + p.dt;
        dddq[i] = inside ? p.jerk : 0;
      }
    }
    const TipMotion m = jerk ? tip_.at(q, dq, ddq, dddq) : tip_.twist_rate(q, dq, ddq);
    const double v = m.v.norm(), w = m.w.norm(), a = m.a.norm(), dw = m.dw.norm(), j = m.j.norm(),
                 ddw = m.ddw.norm();
    const double r1 = std::max(ratio(v, lim_.cart_v), ratio(w, lim_.rot_v));
    const double r2 = std::max(ratio(a, lim_.cart_a), ratio(dw, lim_.rot_a));
    const double r3 = std::max(ratio(j, lim_.cart_j), ratio(ddw, lim_.rot_j));
    const double r = std::max({r1, r2, r3});
    if (r > best.worst_ratio) {
      best.worst_ratio = r, best.t_worst = t;
      best.worst_order = r == r1 ? 1 : r == r2 ? 2 : 3;
      best.v = v, best.w = w, best.a = a, best.dw = dw, best.j = j, best.ddw = ddw;
    }
    return r;
  };
  // Bracket a maximum: walk uphill from the guess with doubling steps until the middle of three
  // points is the highest (or an end of the phase is).
  double step = std::max(window, kPeakTimeTol);
  if (!(guess >= t0 && guess <= t1)) {  // no guess: the highest point of a grid at cert_step
    const long steps = std::max(1L, static_cast<long>(std::ceil((t1 - t0) / opt_.cert_step - 1e-9)));
    for (long k = 0; k <= steps; ++k)
      f(k == steps ? t1 : t0 + (t1 - t0) * static_cast<double>(k) / static_cast<double>(steps));
    guess = best.t_worst;
  }
  double xb = std::clamp(guess, t0, t1), fb = f(xb);
  double xa = std::max(t0, xb - step), fa = f(xa);
  double xc = std::min(t1, xb + step), fc = f(xc);
  for (int k = 0; k < 12; ++k) {
    if (fa > fb && xa > t0) {
      step *= 2;
      xc = xb, fc = fb, xb = xa, fb = fa;
      xa = std::max(t0, xb - step), fa = f(xa);
    } else if (fc > fb && xc < t1) {
      step *= 2;
      xa = xb, fa = fb, xb = xc, fb = fc;
      xc = std::min(t1, xb + step), fc = f(xc);
    } else {
      break;
    }
  }
  // a phase end that is the highest: the maximum lies between it and the middle
  if (fa > fb) xc = xb, fc = fb, xb = (xa + xc) / 2, fb = f(xb);
  if (fc > fb) xa = xb, fa = fb, xb = (xa + xc) / 2, fb = f(xb);
  Bracket br{xa, xb, xc, fa, fb, fc};
  narrow_to_max(br, f, kPeakTimeTol, 20, [](double) { return false; });
  return best;
}

}  // namespace throwkit::trajectory
