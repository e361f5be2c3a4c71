// Proof that the tip's Cartesian speed, acceleration and jerk stay within their limits over a
// time span of a trajectory, at every instant. At nodes the twist V and its derivative A = V'
// are exact (TipMotionModel::at); over the interval between two nodes the joints' speeds,
// accelerations and jerks are bounded exactly from their pieces, which bounds the tip's jerk
// (TipMotionModel::derivative_bounds, JB). Where that bound is too loose, an interval is first
// cut at the joints' piece boundaries inside it, so that on each part the joint jerks x are
// constant: the tip's jerk is then exact at both nodes (j_a, j_b) and Lipschitz in between with
// the snap bound S: JB = (|j_a| + |j_b| + S H) / 2. Then on [t_a, t_b], H = t_b - t_a:
//   jerk          <= JB
//   acceleration  <= (|A_a| + |A_b| + JB H) / 2          (|A| is JB-Lipschitz from both ends)
//   speed         <= max(|V_a|, |V_b|, |V_a + A_a H/2| + JB H^2/8, |V_b - A_b H/2| + JB H^2/8)
// (each half of the interval from its nearer node by Taylor's theorem; |V_a + A_a s| + JB s^2/2
// is convex in s, so its maximum over [0, H/2] is at an end); with constant joint jerks also the
// third-order versions with j and S, and versions through each joint's acceleration variation
// that hold across piece boundaries (below; docs/trajectory.md). An interval whose bounds do not
// all hold is cut (at a piece boundary) or halved, down to a minimum width; a node whose own
// exact value breaks a limit ends the halving there (a real violation).
#include <algorithm>
#include <cmath>
#include <limits>

#include "throwkit/core/limit_slack.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::trajectory {

namespace {

constexpr double kRatioMax = kLimitRatioMax;
// The scale search keeps a proof whose worst ratio is within 1 % per derivative order of a limit,
// so that ratio must be close to the trajectory's own: bounds within 5 % of a limit and more than
// 0.1 % above the largest exact node value seen so far are tightened down to intervals of
// kTightStep [s].
constexpr double kTight = 0.95;
constexpr double kTightStep = 2e-3;
// The proof's steps double while an interval is proved without cutting and its bounds stay below
// this ratio (far from every limit), up to kMaxStepGrowth times cert_step.
constexpr double kGrowBelow = 0.8;
constexpr double kMaxStepGrowth = 4;

struct Node {
  double t = 0;
  TipMotion m;  // m.j, m.ddw: the tip's jerk without the joint jerks' own part J x
  TipJacobian J;
};

struct JerkBound {
  double linear = 0, angular = 0;
};

double ratio(double value, double limit) { return std::isfinite(limit) ? value / limit : 0; }

}  // namespace

CartesianPeaks Planner::certified_peaks(const ThrowTrajectory& tr, double t0, double t1, bool stop_at_violation,
                                        double first) const {
  CartesianPeaks pk;
  const int n = tr.dof();
  if (!(t1 > t0)) return pk;
  std::size_t cur[RevoluteChain::kMaxDof] = {}, bcur[RevoluteChain::kMaxDof] = {};
  double q[RevoluteChain::kMaxDof], dq[RevoluteChain::kMaxDof], ddq[RevoluteChain::kMaxDof];
  double d1[RevoluteChain::kMaxDof], d2[RevoluteChain::kMaxDof], d3[RevoluteChain::kMaxDof];
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, RevoluteChain::kMaxDof, 1> x(n);
  const auto eval = [&](double t) {
    tr.state(t, cur, q, dq, ddq);
    Node nd;
    nd.t = t;
    nd.m = tip_.at(q, dq, ddq, nullptr, &nd.J);
    return nd;
  };
  bool violated = false;
  double seen = 0;      // the largest exact node ratio so far
  bool split = false;   // an interval was cut or halved (since the flag was last cleared)
  double accepted = 0;  // the bound ratio of the last interval accepted
  const auto note = [&](double t, double value, double limit, int order) {
    const double r = ratio(value, limit);
    if (r > pk.worst_ratio) pk.worst_ratio = r, pk.t_worst = t, pk.worst_order = order;
  };
  const double h_min = opt_.cert_min_step;
  // returns false when a violation ends the scan
  const auto check = [&](const Node& a, const Node& b, auto&& self) -> bool {
    const double H = b.t - a.t;
    bool constant_jerk = true;
    double cut = -1;  // a piece boundary inside, the nearest to the middle
    // the acceleration's variation on each half: sum_i reach_i TV_i (linear), sum_i TV_i (angular)
    double var_l[2] = {0, 0}, var_w[2] = {0, 0};
    for (int i = 0; i < n; ++i) {
      const MotionBounds mb = motion_bounds(tr.joints[i], a.t, b.t, bcur[i]);
      d1[i] = mb.dq, d2[i] = mb.ddq, d3[i] = mb.jerk, x[i] = mb.jerk_value;
      for (int k = 0; k < 2; ++k) var_l[k] += tip_.reach(i) * mb.ddq_variation[k], var_w[k] += mb.ddq_variation[k];
      constant_jerk = constant_jerk && mb.pieces <= 1;
      if (mb.inner_cut > 0 && (cut < 0 || std::abs(mb.inner_cut - (a.t + b.t) / 2) < std::abs(cut - (a.t + b.t) / 2)))
        cut = mb.inner_cut;
    }
    // the tip's jerk: exact at both nodes (J x + the rest) when the joint jerks x are constant,
    // Lipschitz in between with the snap bound; else the plain third-order bound
    const TipDerivativeBounds db = tip_.derivative_bounds(d1, d2, d3);
    JerkBound jb{db.linear[3], db.angular[3]};
    double node_jl = 0, node_jw = 0;  // exact node jerks (constant joint jerks only)
    Eigen::Vector3d jla = Eigen::Vector3d::Zero(), jlb = jla, jwa = jla, jwb = jla;
    if (constant_jerk) {
      const Eigen::Matrix<double, 6, 1> xa = a.J * x, xb = b.J * x;
      jla = xa.head<3>() + a.m.j, jlb = xb.head<3>() + b.m.j;
      jwa = xa.tail<3>() + a.m.ddw, jwb = xb.tail<3>() + b.m.ddw;
      const double la = jla.norm(), lb = jlb.norm(), wa = jwa.norm(), wb = jwb.norm();
      node_jl = std::max(la, lb), node_jw = std::max(wa, wb);
      jb.linear = std::min(jb.linear, std::max(node_jl, (la + lb + db.linear[4] * H) / 2));
      jb.angular = std::min(jb.angular, std::max(node_jw, (wa + wb + db.angular[4] * H) / 2));
    }
    const double h = H / 2;  // each half from its nearer node
    // second order: |V_a + A_a s| + JB s^2/2 is convex in s, so its maximum is at an end
    const auto speed = [&](const Eigen::Vector3d& va, const Eigen::Vector3d& aa, const Eigen::Vector3d& vb,
                           const Eigen::Vector3d& ab, double j) {
      const double rem = j * h * h / 2;
      return std::max({va.norm(), vb.norm(), (va + aa * h).norm() + rem, (vb - ab * h).norm() + rem});
    };
    const auto accel = [&](const Eigen::Vector3d& aa, const Eigen::Vector3d& ab, double j) {
      return std::max({aa.norm(), ab.norm(), (aa.norm() + ab.norm() + j * H) / 2});
    };
    double v = speed(a.m.v, a.m.a, b.m.v, b.m.a, jb.linear);
    double w = speed(a.m.w, a.m.dw, b.m.w, b.m.dw, jb.angular);
    double acc = accel(a.m.a, b.m.a, jb.linear), dw = accel(a.m.dw, b.m.dw, jb.angular);
    {
      // Through the acceleration's variation instead of the jerk's maximum: the jerk is J(q) x
      // plus a rest that holds no joint jerk, |J_i| <= reach_i (|z_i| = 1 for the rotation), so
      // on a half from its node |A(a + s) - A_a| <= G + C s, G = sum_i reach_i (variation of
      // q''_i on the half) and C the rest's bound (the jerk bound with no joint jerk), and
      // |V(a + s)| <= |V_a + A_a s| + G s + C s^2/2 (convex in s: the maximum is at an end). A
      // jerk phase of a few ms inside a long interval then costs its own change of
      // acceleration, not the jerk limit times the interval.
      const auto speed_var = [&](const Eigen::Vector3d& va, const Eigen::Vector3d& aa, const Eigen::Vector3d& vb,
                                 const Eigen::Vector3d& ab, const double* g, double c) {
        return std::max({va.norm(), vb.norm(), (va + aa * h).norm() + g[0] * h + c * h * h / 2,
                         (vb - ab * h).norm() + g[1] * h + c * h * h / 2});
      };
      const auto accel_var = [&](const Eigen::Vector3d& aa, const Eigen::Vector3d& ab, const double* g, double c) {
        return std::max({aa.norm(), ab.norm(), (aa.norm() + ab.norm() + g[0] + g[1] + c * H) / 2});
      };
      v = std::min(v, speed_var(a.m.v, a.m.a, b.m.v, b.m.a, var_l, db.linear_rest3));
      w = std::min(w, speed_var(a.m.w, a.m.dw, b.m.w, b.m.dw, var_w, db.angular_rest3));
      acc = std::min(acc, accel_var(a.m.a, b.m.a, var_l, db.linear_rest3));
      dw = std::min(dw, accel_var(a.m.dw, b.m.dw, var_w, db.angular_rest3));
    }
    if (constant_jerk) {
      // third order with the exact node jerks and the snap bound S: P(s) = V + A s + j s^2/2
      // departs from its chord over [0, h] by at most |j| h^2/8, the chord's norm is at most its
      // larger end, and V departs from P by at most S s^3/6
      const auto speed3 = [&](const Eigen::Vector3d& va, const Eigen::Vector3d& aa, const Eigen::Vector3d& ja,
                              const Eigen::Vector3d& vb, const Eigen::Vector3d& ab, const Eigen::Vector3d& jbv,
                              double snap) {
        const double rem = snap * h * h * h / 6;  // the chord's ends: the node and P(h)
        return std::max(std::max(va.norm(), (va + aa * h + ja * (h * h / 2)).norm()) + ja.norm() * h * h / 8,
                        std::max(vb.norm(), (vb - ab * h + jbv * (h * h / 2)).norm()) + jbv.norm() * h * h / 8) +
               rem;
      };
      const auto accel3 = [&](const Eigen::Vector3d& aa, const Eigen::Vector3d& ja, const Eigen::Vector3d& ab,
                              const Eigen::Vector3d& jbv, double snap) {
        const double rem = snap * h * h / 2;
        return std::max({aa.norm(), ab.norm(), (aa + ja * h).norm() + rem, (ab - jbv * h).norm() + rem});
      };
      v = std::min(v, speed3(a.m.v, a.m.a, jla, b.m.v, b.m.a, jlb, db.linear[4]));
      w = std::min(w, speed3(a.m.w, a.m.dw, jwa, b.m.w, b.m.dw, jwb, db.angular[4]));
      acc = std::min(acc, accel3(a.m.a, jla, b.m.a, jlb, db.linear[4]));
      dw = std::min(dw, accel3(a.m.dw, jwa, b.m.dw, jwb, db.angular[4]));
    }
    const double r = std::max({ratio(v, lim_.cart_v), ratio(w, lim_.rot_v), ratio(acc, lim_.cart_a),
                               ratio(dw, lim_.rot_a), ratio(jb.linear, lim_.cart_j), ratio(jb.angular, lim_.rot_j)});
    const double tm = (a.t + b.t) / 2;
    // exact values at the nodes: a violation there is real (halving cannot remove it) and its
    // size, not the bound's, guides the time-scaling
    const double nv = std::max(a.m.v.norm(), b.m.v.norm()), nw = std::max(a.m.w.norm(), b.m.w.norm());
    const double na = std::max(a.m.a.norm(), b.m.a.norm()), ndw = std::max(a.m.dw.norm(), b.m.dw.norm());
    const double node_r =
        std::max({ratio(nv, lim_.cart_v), ratio(nw, lim_.rot_v), ratio(na, lim_.cart_a), ratio(ndw, lim_.rot_a),
                  ratio(node_jl, lim_.cart_j), ratio(node_jw, lim_.rot_j)});
    seen = std::max(seen, node_r);
    if (node_r > kRatioMax) {
      violated = true;
      // at the node that breaks the limit more (where the scale search looks next)
      const auto worst_at = [&](const Node& nd, double jl, double jw) {
        return std::max({ratio(nd.m.v.norm(), lim_.cart_v), ratio(nd.m.w.norm(), lim_.rot_v),
                         ratio(nd.m.a.norm(), lim_.cart_a), ratio(nd.m.dw.norm(), lim_.rot_a), ratio(jl, lim_.cart_j),
                         ratio(jw, lim_.rot_j)});
      };
      const double tn = worst_at(a, jla.norm(), jwa.norm()) >= worst_at(b, jlb.norm(), jwb.norm()) ? a.t : b.t;
      note(tn, nv, lim_.cart_v, 1);
      note(tn, nw, lim_.rot_v, 1);
      note(tn, na, lim_.cart_a, 2);
      note(tn, ndw, lim_.rot_a, 2);
      note(tn, node_jl, lim_.cart_j, 3);
      note(tn, node_jw, lim_.rot_j, 3);
      return !stop_at_violation;
    }
    // Refine where the bound fails, and also (down to kTightStep) where it passes within
    // kTight of a limit while the nodes are further away: the scale search stops at a bound
    // that close to a limit, which must then be close to the trajectory's own values.
    const bool fails = r > kRatioMax, loose = r > kTight && r > seen + 1e-3 && H > kTightStep;
    if (fails || loose) {
      split = true;
      if (cut > a.t && cut < b.t) {  // first make the joint jerks constant on each part
        const Node mid = eval(cut);
        return self(a, mid, self) && self(mid, b, self);
      }
      if (H > 2 * h_min) {
        const Node mid = eval(tm);
        return self(a, mid, self) && self(mid, b, self);
      }
      violated = violated || fails;  // cannot be proved at the narrowest width
    }
    accepted = r;
    pk.v = std::max(pk.v, v), pk.w = std::max(pk.w, w), pk.a = std::max(pk.a, acc);
    pk.dw = std::max(pk.dw, dw), pk.j = std::max(pk.j, jb.linear), pk.ddw = std::max(pk.ddw, jb.angular);
    note(tm, v, lim_.cart_v, 1);
    note(tm, w, lim_.rot_v, 1);
    note(tm, acc, lim_.cart_a, 2);
    note(tm, dw, lim_.rot_a, 2);
    note(tm, jb.linear, lim_.cart_j, 3);
    note(tm, jb.angular, lim_.rot_j, 3);
    return !(violated && stop_at_violation);
  };
  // The interval of width cert_step around `first` is proved first: a violation there ends a
  // stopping proof at once (the scale search passes where the previous trial was worst).
  const double w0 = std::min(opt_.cert_step, t1 - t0);
  double f0 = t0, f1 = t0;  // that interval ([t0, t0]: none)
  Node n0, n1;
  if (first >= t0 && first <= t1) {
    f0 = std::clamp(first - w0 / 2, t0, t1 - w0), f1 = f0 + w0;
    n0 = eval(f0), n1 = eval(f1);
    if (!check(n0, n1, check)) return pk;
  }
  // The rest from t0 to t1: steps of cert_step that double (up to kMaxStepGrowth times) while
  // an interval is proved at once with room to spare, and fall back when one needs cutting.
  const auto sweep = [&](Node a, double end, const Node* end_node) {
    double step = opt_.cert_step;
    while (a.t < end) {
      double tb = std::min(end, a.t + step);
      if (end - tb < step / 4) tb = end;  // no sliver at the end
      const Node b = tb == end && end_node ? *end_node : eval(tb);
      split = false;
      if (!check(a, b, check)) return false;
      if (split)
        step = opt_.cert_step;
      else if (accepted < kGrowBelow)
        step = std::min(2 * step, kMaxStepGrowth * opt_.cert_step);
      a = b;
    }
    return true;
  };
  if (f1 > f0) {
    if (f0 > t0 && !sweep(eval(t0), f0, &n0)) return pk;
    if (f1 < t1) sweep(n1, t1, nullptr);
  } else {
    sweep(eval(t0), t1, nullptr);
  }
  return pk;
}

}  // namespace throwkit::trajectory
