// Constant-jerk pieces of one joint: ramps, the approach family, its lower bound, extrema.
#include "throwkit/trajectory/jerk_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "throwkit/core/bracket_max.hpp"

namespace throwkit::trajectory {

namespace {

inline double ramp_time_inline(double dv, double a_max, double j_max) {
  dv = std::abs(dv);
  if (dv == 0) return 0;
  if (std::isinf(j_max)) return dv / a_max;
  if (dv * j_max < a_max * a_max) return 2 * std::sqrt(dv / j_max);
  return dv / a_max + a_max / j_max;
}

}  // namespace

double ramp_time(double dv, double a_max, double j_max) { return ramp_time_inline(dv, a_max, j_max); }

double append_ramp(std::vector<Piece>& out, double t, double q, double v1, double v2, double a_max,
                   double j_max) {
  const double dv = std::abs(v2 - v1);
  if (dv == 0) return t;
  const double sj = v2 > v1 ? j_max : -j_max;
  double tj, ta;
  if (dv * j_max < a_max * a_max) {
    tj = std::sqrt(dv / j_max);
    ta = 0;
  } else {
    tj = a_max / j_max;
    ta = dv / a_max - tj;
  }
  Piece p{t, tj, q, v1, 0, sj};
  out.push_back(p);
  JointState s = eval_piece(p, tj);
  t += tj;
  if (ta > 0) {
    // exact plateau acceleration (the ramp reaches a_max with jerk for A/J seconds)
    p = {t, ta, s.q, s.dq, sj > 0 ? a_max : -a_max, 0};
    out.push_back(p);
    s = eval_piece(p, ta);
    t += ta;
  }
  // The last jerk phase ends at v2 with zero acceleration; start it from the state that lands
  // there exactly: acceleration +-A (or the triangle peak) and velocity v2 - a tj / 2.
  const double a_peak = sj > 0 ? j_max * tj : -j_max * tj;
  out.push_back({t, tj, s.q, v2 - a_peak * tj / 2, a_peak, -sj});
  return t + tj;
}

namespace {

// The shape of append_ramp_acc: peak acceleration, phase durations and jerks.
struct AccRamp {
  double ap, t1, t2, t3, j1, j3;
};
AccRamp acc_ramp(double v1, double a1, double v2, double a2, double A, double J) {
  const double dv = v2 - v1;
  // The velocity change is non-decreasing in the peak acceleration ap (one of a1, a2 is zero):
  // (2 ap^2 - a1^2 - a2^2) / (2J) above both ends, (a1^2 + a2^2 - 2 ap^2) / (2J) below both, and
  // the single jerk phase's (a1 + a2) |a2 - a1| / (2J) between them.
  const double mid = (a1 + a2) * std::abs(a2 - a1) / (2 * J);
  double ap = dv >= mid ? std::sqrt(std::max(0.0, (2 * J * dv + a1 * a1 + a2 * a2) / 2))
                        : -std::sqrt(std::max(0.0, (a1 * a1 + a2 * a2 - 2 * J * dv) / 2));
  double t2 = 0;
  if (std::abs(ap) > A) {  // a plateau at +-A makes up the rest
    ap = ap > 0 ? A : -A;
    const double dv_ramps = (ap > 0 ? 1 : -1) * (2 * A * A - a1 * a1 - a2 * a2) / (2 * J);
    t2 = std::max(0.0, (dv - dv_ramps) / ap);
  }
  return {ap, std::abs(ap - a1) / J, t2, std::abs(ap - a2) / J, ap >= a1 ? J : -J, a2 >= ap ? J : -J};
}

// The pieces of append_ramp_acc into out[0..2]; returns how many (zero-length phases left out).
// The last one starts from the state that lands exactly on (v2, a2).
int acc_ramp_pieces(double t, double q, double v1, double a1, double v2, double a2, double A, double J,
                    Piece out[3]) {
  const AccRamp r = acc_ramp(v1, a1, v2, a2, A, J);
  int n = 0;
  Piece p{t, r.t1, q, v1, a1, r.j1};
  JointState s{q, v1, a1};
  if (r.t1 > 0) {
    out[n++] = p;
    s = eval_piece(p, r.t1);
    t += r.t1;
  }
  if (r.t2 > 0) {
    p = {t, r.t2, s.q, s.dq, r.ap, 0};
    out[n++] = p;
    s = eval_piece(p, r.t2);
    t += r.t2;
  }
  if (r.t3 > 0) {
    const double a_start = a2 - r.j3 * r.t3;
    out[n++] = {t, r.t3, s.q, v2 - (a_start * r.t3 + r.j3 * r.t3 * r.t3 / 2), a_start, r.j3};
  }
  return n;
}

}  // namespace

double append_ramp_acc(std::vector<Piece>& out, double t, double q, double v1, double a1, double v2, double a2,
                       double a_max, double j_max) {
  if (a1 == 0 && a2 == 0) return append_ramp(out, t, q, v1, v2, a_max, j_max);
  Piece ps[3];
  const int n = acc_ramp_pieces(t, q, v1, a1, v2, a2, a_max, j_max, ps);
  for (int k = 0; k < n; ++k) out.push_back(ps[k]);
  return n > 0 ? ps[n - 1].t0 + ps[n - 1].dt : t;
}

RampSpan ramp_span(double v1, double a1, double v2, double a2, double a_max, double j_max) {
  if (a1 == 0 && a2 == 0) return {ramp_time_inline(v2 - v1, a_max, j_max), (v1 + v2) / 2 * ramp_time_inline(v2 - v1, a_max, j_max)};
  Piece ps[3];  // on the stack: this runs inside the approach's root search
  const int n = acc_ramp_pieces(0, 0, v1, a1, v2, a2, a_max, j_max, ps);
  if (n == 0) return {};
  const Piece& last = ps[n - 1];
  return {last.t0 + last.dt, eval_piece(last, last.dt).q};
}

namespace {

double ramp_disp(double v1, double v2, const JointDynLimits& lim) {
  return (v1 + v2) / 2 * ramp_time_inline(v2 - v1, lim.a, lim.j);
}

}  // namespace

std::vector<ApproachShape> approach_candidates(double d, double vr, const JointDynLimits& lim, double ar) {
  std::vector<ApproachShape> out;
  if (std::isinf(lim.j)) ar = 0;  // without a jerk limit the acceleration may jump at the release
  const double a_last = std::max(lim.a, std::abs(ar));  // the last ramp's acceleration bound
  const auto h = [&](double vc) {
    return d - ramp_disp(0, vc, lim) -
           (ar == 0 ? ramp_disp(vc, vr, lim) : ramp_span(vc, 0, vr, ar, a_last, lim.j).displacement);
  };
  const auto total = [&](double vc, double tc) {
    return ramp_time_inline(vc, lim.a, lim.j) + tc +
           (ar == 0 ? ramp_time_inline(vr - vc, lim.a, lim.j) : ramp_span(vc, 0, vr, ar, a_last, lim.j).duration);
  };
  for (const double vc : {lim.v, -lim.v}) {
    const double tc = h(vc) / vc;
    if (tc >= 0) out.push_back({vc, tc, total(vc, tc)});
  }
  // the root of h in [lo, hi] (h(lo), h(hi) of opposite signs) to 1e-15: Illinois regula falsi
  // (h is smooth on each side of a ramp's triangle/trapezoid switch; a bisection step every
  // fourth iteration keeps it robust)
  const auto root = [&](double lo, double hi, double hlo, double hhi) {
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * (1 + std::abs(lo)); ++it) {
      double mid = (lo * hhi - hi * hlo) / (hhi - hlo);
      if (!(mid > lo && mid < hi) || it % 4 == 3) mid = (lo + hi) / 2;
      const double hm = h(mid);
      if (hm == 0) {
        lo = hi = mid;
        break;
      }
      if ((hm < 0) == (hlo < 0)) {
        lo = mid, hlo = hm;
        if (side == -1) hhi /= 2;
        side = -1;
      } else {
        hi = mid, hhi = hm;
        if (side == 1) hlo /= 2;
        side = 1;
      }
    }
    const double vc = std::abs(h(lo)) < std::abs(h(hi)) ? lo : hi;
    out.push_back({vc, 0, total(vc, 0)});
  };
  // samples: a uniform grid plus the points where h is not smooth (a cusp at vc = vr and a
  // kink at vc = 0, where a ramp shrinks to nothing; the triangle/trapezoid switches)
  constexpr int kGrid = 8;
  double v[kGrid + 8], hv[kGrid + 8];
  int kCells = 0;  // samples v[0..kCells]
  for (int i = 0; i <= kGrid; ++i) v[kCells++] = i == kGrid ? lim.v : -lim.v + 2 * lim.v * i / kGrid;
  const double sw = std::isinf(lim.j) ? 0 : lim.a * lim.a / lim.j;
  // the last ramp's: its single-phase point and its plateau switches (vr and vr -+ sw at ar = 0)
  const double mid = ar == 0 ? 0 : ar * std::abs(ar) / (2 * lim.j);
  const double sw_last = ar == 0 ? sw : (2 * a_last * a_last - ar * ar) / (2 * lim.j);
  const double kinks[] = {0.0, vr - mid, sw, -sw, vr + sw_last, vr - sw_last};
  const auto kink = [&](double x) { return std::find(std::begin(kinks), std::end(kinks), x) != std::end(kinks); };
  for (const double x : kinks)
    if (x > -lim.v && x < lim.v) v[kCells++] = x;
  std::sort(v, v + kCells);
  kCells = static_cast<int>(std::unique(v, v + kCells) - v) - 1;
  for (int i = 0; i <= kCells; ++i) {
    hv[i] = h(v[i]);
    if (hv[i] == 0) out.push_back({v[i], 0, total(v[i], 0)});
  }
  for (int i = 1; i <= kCells; ++i)
    if (hv[i - 1] != 0 && hv[i] != 0 && (hv[i - 1] < 0) != (hv[i] < 0)) root(v[i - 1], v[i], hv[i - 1], hv[i]);
  // Two roots between samples of one sign (h touches zero between them): where |h| has a
  // sampled local minimum, find h's extremum there (the maximum of -sign * h, to 1e-5 of the
  // bracket, stopping once it crosses zero) and, when it crosses zero, the root on each side.
  for (int i = 0; i <= kCells; ++i) {
    const double sg = hv[i] < 0 ? -1 : 1;
    const bool left_same = i == 0 || (hv[i - 1] != 0 && (hv[i - 1] < 0) == (sg < 0));
    const bool right_same = i == kCells || (hv[i + 1] != 0 && (hv[i + 1] < 0) == (sg < 0));
    if (hv[i] == 0 || !left_same || !right_same) continue;
    if ((i > 0 && std::abs(hv[i - 1]) < std::abs(hv[i])) || (i < kCells && std::abs(hv[i + 1]) < std::abs(hv[i])))
      continue;  // not a local minimum of |h|
    const int l = std::max(i - 1, 0), r = std::min(i + 1, kCells);  // the bracket searched
    const auto g = [&](double x) { return -sg * h(x); };  // its maximum is where |h| is smallest
    const auto search = [&](Bracket b, double lo, double hlo, double hi, double hhi) {
      narrow_to_max(b, g, 1e-5 * (v[r] - v[l]), 60, [](double fb) { return fb >= 0; });
      const double xm = b.xb, hm = -sg * b.fb;
      if (hm == 0) {
        out.push_back({xm, 0, total(xm, 0)});
      } else if ((hm < 0) != (sg < 0)) {
        root(lo, xm, hlo, hm);
        root(xm, hi, hm, hhi);
      }
    };
    if (l == i || r == i || kink(v[i])) {
      // h is smooth on each side of a kink: look on the sides (inside the range) where |h| still
      // falls next to the sample (none: the sample itself is the extremum, of h's sign there)
      const double dx = 1e-5 * (v[r] - v[l]), gi = -sg * hv[i];
      if (l < i) {
        const double gl = g(v[i] - dx);
        if (gl >= gi) search({v[l], v[i] - dx, v[i], -sg * hv[l], gl, gi}, v[l], hv[l], v[i], hv[i]);
      }
      if (r > i) {
        const double gr = g(v[i] + dx);
        if (gr >= gi) search({v[i], v[i] + dx, v[r], gi, gr, -sg * hv[r]}, v[i], hv[i], v[r], hv[r]);
      }
    } else {
      search({v[l], v[i], v[r], -sg * hv[l], -sg * hv[i], -sg * hv[r]}, v[l], hv[l], v[r], hv[r]);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const ApproachShape& a, const ApproachShape& b) { return a.duration < b.duration; });
  return out;
}

double approach_lower_bound(double d, double vr, double v_max, double a_max) {
  // The same family with instant ramps, in closed form: a ramp from v1 to v2 then moves
  // (v1 + v2) |v2 - v1| / (2A), so with s1 = sign(vc) and s2 = sign(vr - vc) the displacement
  // equation h(vc) = d - [vc |vc| + (vc + vr) |vr - vc|] / (2A) reads
  // d - [(s1 - s2) vc^2 + s2 vr^2] / (2A) = 0 between its kinks at 0 and vr.
  const double A = a_max;
  const auto duration = [&](double vc, double cruise) { return (std::abs(vc) + std::abs(vr - vc)) / A + cruise; };
  const auto disp = [&](double vc) { return (vc * std::abs(vc) + (vc + vr) * std::abs(vr - vc)) / (2 * A); };
  double best = std::numeric_limits<double>::infinity();
  for (const double vc : {v_max, -v_max}) {  // cruising at a velocity limit
    const double cruise = (d - disp(vc)) / vc;
    if (cruise >= 0) best = std::min(best, duration(vc, cruise));
  }
  const double k0 = std::min(0.0, vr), k1 = std::max(0.0, vr);
  const double bounds[4] = {-v_max, std::clamp(k0, -v_max, v_max), std::clamp(k1, -v_max, v_max), v_max};
  for (int r = 0; r < 3; ++r) {
    const double lo = bounds[r], hi = bounds[r + 1];
    if (!(hi > lo)) continue;
    const double mid = (lo + hi) / 2, s1 = mid < 0 ? -1 : 1, s2 = vr - mid < 0 ? -1 : 1;
    if (s1 == s2) {  // h is constant here: every vc is a root when it is zero
      if (std::abs(d - s2 * vr * vr / (2 * A)) <= 1e-15 * (std::abs(d) + vr * vr / (2 * A)))
        best = std::min(best, duration(mid, 0));
      continue;
    }
    const double vc2 = (2 * A * d - s2 * vr * vr) / (s1 - s2);
    if (vc2 < 0) continue;
    const double vc = s1 * std::sqrt(vc2);
    if (vc >= lo && vc <= hi) best = std::min(best, duration(vc, 0));
  }
  return std::isfinite(best) ? best : 0;
}

double append_approach(std::vector<Piece>& out, double t, double q0, double vr, const ApproachShape& s,
                       const JointDynLimits& lim, double ar) {
  if (std::isinf(lim.j)) ar = 0;
  const auto end_q = [&](double q) {
    if (out.empty()) return q;
    return eval_piece(out.back(), out.back().dt).q;
  };
  const std::size_t first = out.size();
  t = append_ramp(out, t, q0, 0, s.vc, lim.a, lim.j);
  double q = out.size() > first ? end_q(q0) : q0;
  if (s.t_cruise > 0) {
    out.push_back({t, s.t_cruise, q, s.vc, 0, 0});
    t += s.t_cruise;
    q = end_q(q);
  }
  if (ar == 0) return append_ramp(out, t, q, s.vc, vr, lim.a, lim.j);
  return append_ramp_acc(out, t, q, s.vc, 0, vr, ar, std::max(lim.a, std::abs(ar)), lim.j);
}

PieceExtrema piece_extrema(const std::vector<Piece>& pieces) {
  PieceExtrema e;
  e.q_min = std::numeric_limits<double>::infinity();
  e.q_max = -e.q_min;
  const auto visit = [&](const Piece& p, double s) {
    if (!(s >= 0 && s <= p.dt)) return;
    const JointState x = eval_piece(p, s);
    e.q_min = std::min(e.q_min, x.q);
    e.q_max = std::max(e.q_max, x.q);
    e.dq_abs = std::max(e.dq_abs, std::abs(x.dq));
    e.ddq_abs = std::max(e.ddq_abs, std::abs(x.ddq));
  };
  for (const Piece& p : pieces) {
    visit(p, 0);
    visit(p, p.dt);
    if (p.dt > 0) e.jerk_abs = std::max(e.jerk_abs, std::abs(p.jerk));
    if (p.jerk != 0) {
      visit(p, -p.ddq / p.jerk);  // velocity extremum
      // position extrema: dq + ddq s + jerk s^2 / 2 = 0
      const double A = p.jerk / 2, B = p.ddq, C = p.dq, disc = B * B - 4 * A * C;
      if (disc >= 0) {
        const double r = std::sqrt(disc), qq = -(B + (B >= 0 ? r : -r)) / 2;
        if (qq != 0) visit(p, C / qq);
        visit(p, qq / A);
      }
    } else if (p.ddq != 0) {
      visit(p, -p.dq / p.ddq);
    }
  }
  return e;
}

JointState state_at(const std::vector<Piece>& ps, double t, std::size_t& cur) {
  if (ps.empty()) return {};
  if (t <= ps.front().t0) return {ps.front().q, ps.front().dq, ps.front().ddq};
  cur = std::min(cur, ps.size() - 1);
  while (cur + 1 < ps.size() && ps[cur + 1].t0 <= t) ++cur;
  while (cur > 0 && ps[cur].t0 > t) --cur;
  const Piece& p = ps[cur];
  const double s = t - p.t0;
  const double u = std::min(s, p.dt);
  const JointState x{p.q + u * (p.dq + u * (p.ddq / 2 + u * p.jerk / 6)), p.dq + u * (p.ddq + u * p.jerk / 2),
                     p.ddq + u * p.jerk};  // eval_piece, inlined: this runs per joint per node
  if (cur + 1 == ps.size() && s >= p.dt) return {x.q, 0, 0};  // at rest after the last piece
  return x;
}

MotionBounds motion_bounds(const std::vector<Piece>& ps, double ta, double tb, std::size_t& cur) {
  MotionBounds b;
  if (ps.empty()) return b;
  if (ta < ps.front().t0) {  // holding the first piece's start state
    b.dq = std::abs(ps.front().dq);
    b.ddq = std::abs(ps.front().ddq);
  }
  cur = std::min(cur, ps.size() - 1);
  while (cur + 1 < ps.size() && ps[cur + 1].t0 <= ta) ++cur;  // the piece holding ta
  while (cur > 0 && ps[cur].t0 > ta) --cur;
  for (std::size_t k = cur; k < ps.size() && ps[k].t0 < tb; ++k) {
    const Piece& p = ps[k];
    const double s0 = std::max(0.0, ta - p.t0), s1 = std::min(p.dt, tb - p.t0);
    if (s1 < s0) continue;  // ends before ta
    const auto visit = [&](double s) {
      b.dq = std::max(b.dq, std::abs(p.dq + s * (p.ddq + s * p.jerk / 2)));
      b.ddq = std::max(b.ddq, std::abs(p.ddq + s * p.jerk));
    };
    visit(s0);
    visit(s1);
    if (p.jerk != 0) {
      const double sv = -p.ddq / p.jerk;  // velocity extremum
      if (sv > s0 && sv < s1) visit(sv);
    }
    if (p.t0 > ta && (b.inner_cut < 0 || std::abs(p.t0 - (ta + tb) / 2) < std::abs(b.inner_cut - (ta + tb) / 2)))
      b.inner_cut = p.t0;
    if (s1 > s0) {
      b.jerk = std::max(b.jerk, std::abs(p.jerk));
      b.jerk_value = p.jerk;
      ++b.pieces;
      const double u0 = p.t0 + s0, u1 = p.t0 + s1, tm = (ta + tb) / 2;  // the overlap, in time
      b.ddq_variation[0] += std::abs(p.jerk) * std::max(0.0, std::min(u1, tm) - u0);
      b.ddq_variation[1] += std::abs(p.jerk) * std::max(0.0, u1 - std::max(u0, tm));
    }
  }
  return b;  // after the last piece: at rest, nothing to add
}

}  // namespace throwkit::trajectory
