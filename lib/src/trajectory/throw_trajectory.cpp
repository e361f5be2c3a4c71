// The throw trajectory planner: per-joint jerk-limited approach and braking, synchronised on the
// slowest joint, Cartesian limits checked through the fast revolute chain and met by time-scaling.
#include "throwkit/trajectory/throw_trajectory.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <string>

#include "throwkit/core/error.hpp"
#include "throwkit/core/limit_slack.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::trajectory {

namespace {

// Short numbers for messages (6 significant digits: "2.175", "0.1").
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
std::string jname(const char* what, int i) { return std::string(what) + std::to_string(i + 1); }

Error no_solution(const std::string& m) { return Error(Exit::no_solution, m); }

// A Cartesian quantity over its limit by no more than the shared slack still holds: a release
// twist at the cap, accepted by the query's checker, must be accepted here too.
constexpr double kRatioMax = kLimitRatioMax;

// The Cartesian time-scaling search: a trial aims at this worst ratio, and a passing scale is
// kept once its worst ratio is within kScaleTol per derivative order of the limit (or the bracket
// of passing and failing scales is that narrow).
constexpr double kScaleTarget = 0.995;
constexpr double kScaleTol = 1e-2;
// A trial's exact peak is looked for from the last trial's worst instant with steps of this
// fraction of the phase (Planner::peak_near).
constexpr double kPeakWindow = 0.03;

// Position limits are met to this tolerance [rad]: a motion that ends at rest exactly on a limit
// lands there only up to rounding. clamp_positions then moves piece start positions that exceed a
// limit by less than it onto the limit.
constexpr double kPosTol = 1e-9;
void clamp_positions(std::vector<Piece>& ps, double lo, double hi) {
  for (Piece& p : ps) p.q = std::min(hi, std::max(lo, p.q));
}

JointDynLimits scaled(const ArmLimits& L, int i, double s) {
  return {L.dq_max[i] * s, L.ddq_max[i] * s * s, L.dddq_max[i] * s * s * s};
}

}  // namespace

ArmLimits ArmLimits::from(const RobotModel& robot, const LimitsProfile& p) {
  const int n = robot.dof();
  if (p.ddq_max.size() != n)
    throw input_error("limits profile: joint_acceleration_max has " + std::to_string(p.ddq_max.size()) +
                      " values, the chain has " + std::to_string(n) + " joints");
  if (p.dddq_max.size() != n)
    throw input_error("limits profile: joint_jerk_max has " + std::to_string(p.dddq_max.size()) +
                      " values, the chain has " + std::to_string(n) + " joints");
  ArmLimits L;
  L.q_min = robot.limits().q_min;
  L.q_max = robot.limits().q_max;
  L.dq_max = robot.limits().dq_max;
  L.ddq_max = p.ddq_max;
  L.dddq_max = p.dddq_max;
  L.cart_v = p.cart_speed_max;
  L.cart_a = p.cart_accel_max;
  L.cart_j = p.cart_jerk_max;
  L.rot_v = p.cart_rot_speed_max;
  L.rot_a = p.cart_rot_accel_max;
  L.rot_j = p.cart_rot_jerk_max;
  return L;
}

ArmState ThrowTrajectory::at(double t) const {
  ArmState s;
  const int n = dof();
  s.q.resize(n);
  s.dq.resize(n);
  s.ddq.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& ps = joints[i];
    // last piece with t0 <= t
    auto it = std::upper_bound(ps.begin(), ps.end(), t, [](double x, const Piece& p) { return x < p.t0; });
    std::size_t cur = it == ps.begin() ? 0 : static_cast<std::size_t>(it - ps.begin() - 1);
    const JointState x = state_at(ps, t, cur);
    s.q[i] = x.q;
    s.dq[i] = x.dq;
    s.ddq[i] = x.ddq;
  }
  return s;
}

void ThrowTrajectory::state(double t, std::size_t* cursor, double* q, double* dq, double* ddq) const {
  for (int i = 0; i < dof(); ++i) {
    const JointState x = state_at(joints[i], t, cursor[i]);
    q[i] = x.q, dq[i] = x.dq, ddq[i] = x.ddq;
  }
}

Planner::Planner(const RevoluteChain& chain, ArmLimits limits, PlanOptions options)
    : chain_(chain), tip_(chain), lim_(std::move(limits)), opt_(options) {
  const int n = chain_.dof();
  if (lim_.q_min.size() != n || lim_.q_max.size() != n || lim_.dq_max.size() != n ||
      lim_.ddq_max.size() != n || lim_.dddq_max.size() != n)
    throw internal_error("trajectory planner: limits do not match the chain's " + std::to_string(n) + " joints");
  if (!(opt_.cart_step > 0) || !std::isfinite(opt_.cart_step))
    throw ValueError("cart_step", "Cartesian check step must be > 0 s, got " + num(opt_.cart_step));
  if (!(opt_.release_delay >= 0) || !std::isfinite(opt_.release_delay))
    throw ValueError("release_delay", "release delay must be >= 0 s, got " + num(opt_.release_delay));
  if (!(opt_.time_grid >= 0) || !std::isfinite(opt_.time_grid))
    throw ValueError("time_grid", "time grid must be >= 0 s, got " + num(opt_.time_grid));
}

CartesianPeaks Planner::cartesian_peaks(const ThrowTrajectory& tr, double t0, double t1, bool stop_at_violation,
                                        double step) const {
  if (!(step > 0)) step = opt_.cart_step;
  CartesianPeaks pk;
  const int n = tr.dof();
  const double span = t1 - t0;
  const long steps = std::max(2L, static_cast<long>(std::ceil(span / step - 1e-9)));
  const double h = span / static_cast<double>(steps);
  if (!(h > 0)) return pk;
  std::vector<std::size_t> cur(n, 0);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  Eigen::Vector3d p;
  double q[RevoluteChain::kMaxDof], dq[RevoluteChain::kMaxDof], ddq[RevoluteChain::kMaxDof];
  // a ring of the last three twists for central differences
  Eigen::Matrix<double, 6, 1> tw[3];
  const auto twist = [&](double t) {
    tr.state(t, cur.data(), q, dq, ddq);
    chain_.jacobian(q, p, J);
    return Eigen::Matrix<double, 6, 1>(J * Eigen::Map<const Eigen::VectorXd>(dq, n));
  };
  const auto note = [&](double t, double value, double limit, int order) {
    if (std::isfinite(limit) && value / limit > pk.worst_ratio) {
      pk.worst_ratio = value / limit;
      pk.t_worst = t;
      pk.worst_order = order;
    }
  };
  for (long k = 0; k <= steps; ++k) {
    const double t = k == steps ? t1 : t0 + h * static_cast<double>(k);
    tw[k % 3] = twist(t);
    const Eigen::Matrix<double, 6, 1>& c = tw[k % 3];
    const double v = c.head<3>().norm(), w = c.tail<3>().norm();
    pk.v = std::max(pk.v, v);
    pk.w = std::max(pk.w, w);
    note(t, v, lim_.cart_v, 1);
    note(t, w, lim_.rot_v, 1);
    if (k >= 1) {  // mean acceleration over [t - h, t]
      const Eigen::Matrix<double, 6, 1> a = (c - tw[(k + 2) % 3]) / h;
      pk.a = std::max(pk.a, a.head<3>().norm());
      pk.dw = std::max(pk.dw, a.tail<3>().norm());
      note(t, a.head<3>().norm(), lim_.cart_a, 2);
      note(t, a.tail<3>().norm(), lim_.rot_a, 2);
    }
    if (k >= 2) {  // second difference: mean jerk around t - h
      const Eigen::Matrix<double, 6, 1> jk = (c - 2 * tw[(k + 2) % 3] + tw[(k + 1) % 3]) / (h * h);
      pk.j = std::max(pk.j, jk.head<3>().norm());
      pk.ddw = std::max(pk.ddw, jk.tail<3>().norm());
      note(t, jk.head<3>().norm(), lim_.cart_j, 3);
      note(t, jk.tail<3>().norm(), lim_.rot_j, 3);
    }
    if (stop_at_violation && pk.worst_ratio > kRatioMax) break;
  }
  return pk;
}

namespace {

// Every joint's approach from rest at t = 0 to its release state, each with its own duration.
struct JointApproaches {
  std::vector<std::vector<Piece>> pieces;
  double t_app = 0;  // the slowest joint's duration [s]
  int slowest = 0;
  double scale = 1;
};

// The approaches with limits scaled by s_app (velocity x s, acceleration x s^2, jerk x s^3: a
// time-scaling by 1/s).
JointApproaches plan_approaches(const ArmLimits& L, const Eigen::VectorXd& start, const Eigen::VectorXd& q_r,
                                const Eigen::VectorXd& dq_r, const Eigen::VectorXd& ddq_r, double s_app) {
  const int n = static_cast<int>(start.size());
  JointApproaches ja;
  ja.scale = s_app;
  ja.pieces.assign(n, {});
  std::vector<std::vector<Piece>>& app = ja.pieces;
  double& t_app = ja.t_app;
  for (int i = 0; i < n; ++i) {
    const double d = q_r[i] - start[i];
    // The time-optimal shape at the scaled limits first; when none of its family stays within the
    // position limits (a turn-around at reduced acceleration needs more room), this joint alone
    // uses the smallest larger scale whose family fits (bisection, the fit verified).
    const auto fit = [&](double s, std::vector<Piece>& out) {
      const JointDynLimits l = scaled(L, i, s);
      out.reserve(7);  // two ramps of up to 3 pieces and a cruise: one allocation
      for (const ApproachShape& c : approach_candidates(d, dq_r[i], l, ddq_r[i])) {
        out.clear();
        append_approach(out, 0, start[i], dq_r[i], c, l, ddq_r[i]);
        const PieceExtrema e = piece_extrema(out);
        // (a release acceleration can make the last ramp overshoot the speed limit)
        if (e.q_min >= L.q_min[i] - kPosTol && e.q_max <= L.q_max[i] + kPosTol &&
            within_limit(e.dq_abs, L.dq_max[i]))
          return c.duration;
      }
      return -1.0;
    };
    double dur = fit(s_app, app[i]);
    if (dur < 0 && s_app < 1) {
      std::vector<Piece> tmp;
      double lo = s_app, hi = 1;
      double dhi = fit(hi, tmp);
      if (dhi >= 0) {
        std::vector<Piece> best = tmp;
        for (int it = 0; it < 30 && hi - lo > 1e-4 * hi; ++it) {
          const double mid = (lo + hi) / 2, dm = fit(mid, tmp);
          if (dm >= 0) {
            hi = mid;
            dhi = dm;
            best = tmp;
          } else {
            lo = mid;
          }
        }
        app[i] = best;
        dur = dhi;
      }
    }
    const bool ok = dur >= 0;
    if (ok) {
      clamp_positions(app[i], L.q_min[i], L.q_max[i]);
      if (dur > t_app) {
        t_app = dur;
        ja.slowest = i;
      }
    }
    if (!ok)
      throw no_solution("the approach of joint " + std::to_string(i + 1) + " from q" + std::to_string(i + 1) +
                        " = " + num(start[i]) + " rad to " + num(q_r[i]) + " rad at " + num(dq_r[i]) +
                        " rad/s cannot stay within its position limits [" + num(L.q_min[i]) + ", " +
                        num(L.q_max[i]) + "] rad");
  }
  return ja;
}

// The trajectory: the approaches synchronised on the slowest joint, then braking with limits
// scaled by s_brk.
ThrowTrajectory build(const ArmLimits& L, const PlanOptions& opt, const Eigen::VectorXd& start,
                      const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r, const Eigen::VectorXd& ddq_r,
                      const JointApproaches& ja, double s_brk) {
  const int n = static_cast<int>(start.size());
  ThrowTrajectory tr;
  tr.joints.assign(n, {});
  tr.scale_approach = ja.scale;
  tr.scale_brake = s_brk;
  tr.slowest_joint = ja.slowest;
  const std::vector<std::vector<Piece>>& app = ja.pieces;
  const double t_app = ja.t_app;
  // Rest before the approach: the gripper command must not precede t = 0, and the release may
  // have to fall on the time grid.
  double t_rel = std::max(t_app, opt.release_delay);
  if (opt.time_grid > 0) t_rel = std::ceil(t_rel / opt.time_grid - 1e-9) * opt.time_grid;
  tr.t_release = t_rel;
  tr.t_start_pad = t_rel - t_app;
  tr.t_gripper = t_rel - opt.release_delay;
  tr.approach_joint_only = t_app;
  double t_end = t_rel;
  for (int i = 0; i < n; ++i) {
    auto& ps = tr.joints[i];
    ps.reserve(app[i].size() + 6);  // rest, the approach, up to 4 braking pieces: one allocation
    double dur = 0;
    for (const Piece& p : app[i]) dur += p.dt;
    // each joint waits at rest, then runs its own profile (the slowest one: shift 0 up to rounding)
    const double shift = std::max(0.0, t_rel - dur);
    if (shift > 0) ps.push_back({0, shift, start[i], 0, 0, 0});
    for (Piece p : app[i]) {
      p.t0 += shift;
      ps.push_back(p);
    }
    if (ps.empty()) ps.push_back({0, t_rel, start[i], 0, 0, 0});
  }
  // Braking. Proportional (default): every joint follows dq_i(t) = dq_r,i phi(t), one jerk-limited
  // ramp of phi from 1 to 0 under the tightest joint's A_i/|dq_r,i| and J_i/|dq_r,i|, so the joint
  // motion stays on the release direction and the hand's J ddq points along -v at the start of the
  // braking. Falls back to each joint's own fastest stop when that one leaves a position limit.
  // With a release acceleration ddq_r, joint i follows dq_r,i phi(t) + ddq_r,i psi(t): psi takes
  // the acceleration from 1 back to 0 with no net velocity (psi(0) = 0, psi'(0) = 1, both 0 at
  // its end) under the jerk left to it, so the braking starts exactly at the release state and
  // stays near the release direction; each joint's bounds are the sums of the two parts'.
  tr.brake_proportional = false;
  const bool release_acc = ddq_r.cwiseAbs().maxCoeff() > 0;
  if (opt.proportional_brake && dq_r.cwiseAbs().maxCoeff() > 0) {
    double a_bar = std::numeric_limits<double>::infinity(), j_bar = a_bar, j_psi = a_bar;
    for (int i = 0; i < n; ++i)
      if (ddq_r[i] != 0) j_psi = std::min(j_psi, scaled(L, i, s_brk).j / 2 / std::abs(ddq_r[i]));
    for (int i = 0; i < n; ++i)
      if (dq_r[i] != 0) {
        const JointDynLimits lb = scaled(L, i, s_brk);
        const double a_share = s_brk * s_brk * (L.ddq_max[i] - std::abs(ddq_r[i]));  // what psi leaves
        const double j_share = lb.j - (ddq_r[i] != 0 ? std::abs(ddq_r[i]) * j_psi : 0);
        a_bar = std::min(a_bar, a_share / std::abs(dq_r[i]));
        j_bar = std::min(j_bar, j_share / std::abs(dq_r[i]));
      }
    std::vector<Piece> unit, kick;
    double te = append_ramp(unit, t_rel, 0, 1, 0, a_bar, j_bar);
    if (release_acc) te = std::max(te, append_ramp_acc(kick, t_rel, 0, 0, 1, 0, 0, 1, j_psi));
    std::vector<std::vector<Piece>> brake(static_cast<size_t>(n));
    bool inside = a_bar > 0 && j_bar > 0;
    if (!release_acc && inside) {
      const double reach = eval_piece(unit.back(), unit.back().dt).q;  // integral of phi [s]
      for (int i = 0; i < n && inside; ++i) {
        const double stop = q_r[i] + dq_r[i] * reach;
        inside = stop >= L.q_min[i] - kPosTol && stop <= L.q_max[i] + kPosTol;  // monotonic: the end is the extremum
      }
      for (int i = 0; i < n && inside; ++i) {
        const double v = dq_r[i];
        if (v == 0) {
          brake[i].push_back({t_rel, 0, q_r[i], 0, 0, 0});
          continue;
        }
        for (const Piece& u : unit) brake[i].push_back({u.t0, u.dt, q_r[i] + v * u.q, v * u.dq, v * u.ddq, v * u.jerk});
      }
    } else if (inside) {
      // the two profiles' pieces merged on the union of their boundaries
      std::vector<double> cuts{t_rel, te};
      for (const auto* ps : {&unit, &kick})
        for (const Piece& u : *ps) cuts.push_back(u.t0), cuts.push_back(u.t0 + u.dt);
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      std::size_t cu = 0, ck = 0;
      const auto jerk_in = [](const std::vector<Piece>& ps, double t) {
        for (const Piece& u : ps)
          if (t >= u.t0 && t < u.t0 + u.dt) return u.jerk;
        return 0.0;
      };
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double t0 = cuts[k], dt = cuts[k + 1] - t0, tm = t0 + dt / 2;
        if (!(dt > 0)) continue;
        const JointState u = state_at(unit, t0, cu), w = kick.empty() ? JointState{} : state_at(kick, t0, ck);
        const double ju = jerk_in(unit, tm), jw = jerk_in(kick, tm);
        for (int i = 0; i < n; ++i) {
          const double v = dq_r[i], a = ddq_r[i];
          brake[i].push_back({t0, dt, q_r[i] + v * u.q + a * w.q, v * u.dq + a * w.dq, v * u.ddq + a * w.ddq,
                              v * ju + a * jw});
        }
      }
      for (int i = 0; i < n && inside; ++i) {
        if (brake[i].empty()) brake[i].push_back({t_rel, 0, q_r[i], 0, 0, 0});
        brake[i].front().q = q_r[i], brake[i].front().dq = dq_r[i], brake[i].front().ddq = ddq_r[i];
        const PieceExtrema e = piece_extrema(brake[i]);
        inside = e.q_min >= L.q_min[i] - kPosTol && e.q_max <= L.q_max[i] + kPosTol &&
                 within_limit(e.dq_abs, L.dq_max[i]);
      }
    }
    if (inside) {
      tr.brake_proportional = true;
      for (int i = 0; i < n; ++i) {
        if (release_acc) clamp_positions(brake[i], L.q_min[i], L.q_max[i]);
        tr.joints[i].insert(tr.joints[i].end(), brake[i].begin(), brake[i].end());
      }
      tr.t_end = te;
      return tr;
    }
  }
  for (int i = 0; i < n; ++i) {
    auto& ps = tr.joints[i];
    const std::size_t b = ps.size();
    // the fastest stop at the braking scale; when it leaves a position limit, this joint alone
    // brakes at a larger scale (up to its full limits)
    const auto stop_at = [&](double s, double& te_out) {
      ps.resize(b);
      const JointDynLimits lb = scaled(L, i, s);
      te_out = append_ramp_acc(ps, t_rel, q_r[i], dq_r[i], ddq_r[i], 0, 0, std::max(lb.a, std::abs(ddq_r[i])), lb.j);
      if (ps.size() == b) ps.push_back({t_rel, 0, q_r[i], 0, 0, 0});
      // the braking starts exactly at the release state
      ps[b].q = q_r[i];
      ps[b].dq = dq_r[i];
      ps[b].ddq = ddq_r[i];
      const std::vector<Piece> brake(ps.begin() + static_cast<long>(b), ps.end());
      return piece_extrema(brake);
    };
    const auto inside = [&](const PieceExtrema& e) {
      return e.q_min >= L.q_min[i] - kPosTol && e.q_max <= L.q_max[i] + kPosTol && within_limit(e.dq_abs, L.dq_max[i]);
    };
    double te = 0;
    PieceExtrema e = stop_at(s_brk, te);
    if (!inside(e) && s_brk < 1) {
      double lo = s_brk, hi = 1;
      if (inside(stop_at(hi, te))) {
        for (int it = 0; it < 30 && hi - lo > 1e-4 * hi; ++it) {
          const double mid = (lo + hi) / 2;
          (inside(stop_at(mid, te)) ? hi : lo) = mid;
        }
      }
      e = stop_at(hi, te);
    }
    if (!inside(e) && e.q_min >= L.q_min[i] - kPosTol && e.q_max <= L.q_max[i] + kPosTol)
      throw no_solution("no feasible stop: braking joint " + std::to_string(i + 1) + " from " + num(dq_r[i]) +
                        " rad/s at " + num(ddq_r[i]) + " rad/s^2 passes its speed limit " + num(L.dq_max[i]) +
                        " rad/s");
    if (!inside(e)) {
      const double stop = e.q_min < L.q_min[i] ? e.q_min : e.q_max;
      throw no_solution("no feasible stop: braking joint " + std::to_string(i + 1) + " from " +
                        num(dq_r[i]) + " rad/s at " + num(q_r[i]) + " rad reaches " + num(stop) +
                        " rad, outside its position limits [" + num(L.q_min[i]) + ", " + num(L.q_max[i]) +
                        "] rad");
    }
    {
      std::vector<Piece> brake(ps.begin() + static_cast<long>(b), ps.end());
      clamp_positions(brake, L.q_min[i], L.q_max[i]);
      std::copy(brake.begin(), brake.end(), ps.begin() + static_cast<long>(b));
    }
    t_end = std::max(t_end, te);
  }
  tr.t_end = t_end;
  return tr;
}

}  // namespace

ThrowTrajectory Planner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& q_r,
                              const Eigen::VectorXd& dq_r, double brake_scale) const {
  return plan(start, q_r, dq_r, Eigen::VectorXd::Zero(dq_r.size()), brake_scale);
}

ThrowTrajectory Planner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r,
                              const Eigen::VectorXd& ddq_r, double brake_scale) const {
  const int n = chain_.dof();
  if (start.size() != n || q_r.size() != n || dq_r.size() != n || ddq_r.size() != n)
    throw ValueError("configuration", "a configuration needs " + std::to_string(n) + " joint values");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(start[i]) || start[i] < lim_.q_min[i] || start[i] > lim_.q_max[i])
      throw ValueError("start", "start joint position " + jname("q", i) + " = " + num(start[i]) +
                        " rad is outside its limits [" + num(lim_.q_min[i]) + ", " + num(lim_.q_max[i]) + "] rad");
    if (!std::isfinite(q_r[i]) || q_r[i] < lim_.q_min[i] || q_r[i] > lim_.q_max[i])
      throw ValueError("q_release", "release joint position " + jname("q", i) + " = " + num(q_r[i]) +
                        " rad is outside its limits [" + num(lim_.q_min[i]) + ", " + num(lim_.q_max[i]) + "] rad");
    if (!std::isfinite(dq_r[i]) || !within_limit(dq_r[i], lim_.dq_max[i]))
      throw ValueError("dq_release", "release joint velocity " + jname("dq", i) + " = " + num(dq_r[i]) +
                        " rad/s exceeds its limit " + num(lim_.dq_max[i]) + " rad/s");
    // below the limit: the braking needs some acceleration of its own
    if (!std::isfinite(ddq_r[i]) || !(std::abs(ddq_r[i]) < lim_.ddq_max[i]))
      throw ValueError("ddq_release", "release joint acceleration " + jname("ddq", i) + " = " + num(ddq_r[i]) +
                        " rad/s^2 is not below its limit " + num(lim_.ddq_max[i]) + " rad/s^2");
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  Eigen::Vector3d p;
  chain_.jacobian(q_r.data(), p, J);
  const Eigen::Matrix<double, 6, 1> tw = J * dq_r;
  if (opt_.cartesian) {
    if (!within_limit(tw.head<3>().norm(), lim_.cart_v))
      throw no_solution("release tip speed " + num(tw.head<3>().norm()) + " m/s exceeds the Cartesian limit " +
                        num(lim_.cart_v) + " m/s");
    if (!within_limit(tw.tail<3>().norm(), lim_.rot_v))
      throw no_solution("release tip rotation speed " + num(tw.tail<3>().norm()) +
                        " rad/s exceeds the Cartesian limit " + num(lim_.rot_v) + " rad/s");
  }
  double bound = 0;
  for (int i = 0; i < n; ++i)
    bound = std::max(bound, approach_lower_bound(q_r[i] - start[i], dq_r[i], lim_.dq_max[i], lim_.ddq_max[i]));

  JointApproaches approaches = plan_approaches(lim_, start, q_r, dq_r, ddq_r, 1);
  ThrowTrajectory tr = build(lim_, opt_, start, q_r, dq_r, ddq_r, approaches, 1);
  CartesianPeaks peaks_app, peaks_brk;
  const double joint_only = tr.approach_joint_only;
  if (opt_.cartesian) {
    // Time-scale the phase whose proof fails: the largest scale s in (0, 1] that passes, to about
    // 1 %. A pure time-scaling by 1/s would divide a quantity of derivative order p (speed 1,
    // acceleration 2, jerk 3) by s^p; the release velocity is not scaled, so the next trial is
    // s (kScaleTarget / r)^(1/p) from the worst ratio r, with p from the last two trials once
    // they exist, kept inside the bracket of passing and failing scales (bisection when it falls
    // outside). A trial's r is the exact peak near the last worst instant (peak_near, cheap);
    // once that is within kScaleTol p of the limit the trial is proved, and a proof that fails
    // elsewhere restarts the steering from its own worst instant.
    const auto phase = [&](const ThrowTrajectory& t, bool approach, bool stop = false, double first = -1) {
      return approach ? certified_peaks(t, 0, t.t_release, stop, first)
                      : certified_peaks(t, t.t_release, t.t_end, stop, first);
    };
    // the approach is searched first with the braking at scale 1, then the braking
    for (const bool approach : {true, false}) {
      CartesianPeaks& kept = approach ? peaks_app : peaks_brk;  // the passing proof
      double t_phase0 = approach ? 0 : tr.t_release;  // the last trial's phase: start, duration
      double d_phase = approach ? tr.t_release : tr.t_end - tr.t_release;
      // The approach (long, nearly always over a limit at scale 1): its exact peak first, and a
      // proof only when that passes. The braking (short, mostly within the limits): the proof
      // first, then the exact peak around its worst instant.
      CartesianPeaks last;
      if (approach) last = peak_near(tr, t_phase0, t_phase0 + d_phase, -1, kPeakWindow * d_phase, false);
      if (!approach || last.worst_ratio <= kRatioMax) {
        const CartesianPeaks pk = phase(tr, approach, approach, last.t_worst);
        if (pk.worst_ratio <= kRatioMax) {
          kept = pk;
          continue;
        }
        last = pk;
        if (!approach) {
          const CartesianPeaks peak =
              peak_near(tr, t_phase0, t_phase0 + d_phase, last.t_worst, kPeakWindow * d_phase, last.worst_order == 3);
          if (peak.worst_ratio > last.worst_ratio) last = peak;
        }
      }
      double lo = 0, hi = 1, s = 1;  // lo passes at the tracked peak (0: none yet), hi fails
      double s_prev = 0, r_prev = 0;  // the trial before, for the secant
      int order_prev = 0;
      bool proved = false;
      ThrowTrajectory best;
      JointApproaches best_app;
      // a trial: the trajectory at scale x and its phase
      struct Trial {
        JointApproaches ja;
        ThrowTrajectory t;
        double t0, duration;
      };
      const auto make = [&](double x) {
        Trial tl;
        if (approach) tl.ja = plan_approaches(lim_, start, q_r, dq_r, ddq_r, x);
        tl.t = build(lim_, opt_, start, q_r, dq_r, ddq_r, approach ? tl.ja : approaches, approach ? 1 : x);
        tl.t0 = approach ? 0 : tl.t.t_release;
        tl.duration = approach ? tl.t.t_release : tl.t.t_end - tl.t.t_release;
        return tl;
      };
      // proves a trial's phase (a violation ends the proof; the instant `first` is proved
      // first); a pass is kept in kept, best, best_app
      const auto prove = [&](Trial& tl, double first) {
        const CartesianPeaks pk = phase(tl.t, approach, true, first);
        if (pk.worst_ratio <= kRatioMax) {
          kept = pk;
          best = std::move(tl.t);
          if (approach) best_app = std::move(tl.ja);
        }
        return pk;
      };
      const auto attempt = [&](double x) {
        Trial tl = make(x);
        return prove(tl, -1).worst_ratio <= kRatioMax;
      };
      // the caller's braking scale first
      proved = !approach && brake_scale > 0 && brake_scale < 1 && attempt(brake_scale);
      for (int k = 0; k < 60 && !proved; ++k) {
        // the bracket is narrow: prove its passing end
        bool prove_now = lo > 0 && hi - lo <= kScaleTol * hi;
        double next = lo;
        if (!prove_now) {
          // the ratio falls more slowly than s^p (the release velocity keeps its value): once
          // two trials bound the same order, use the power the two show (secant in log-log)
          double power = last.worst_order;
          bool predictable = true;  // the last two trials behave like a time-scaling
          if (order_prev == last.worst_order && s_prev > 0 && r_prev != last.worst_ratio) {
            const double p_two = std::log(r_prev / last.worst_ratio) / std::log(s_prev / s);
            predictable = p_two >= 0.2;  // faster than a time-scaling: keep the order's power
            if (predictable) power = std::min(power, p_two);
          }
          next = s * std::pow(kScaleTarget / std::max(last.worst_ratio, 1e-3), 1.0 / power);
          // Not so (a joint that needs a larger scale of its own to stay within its position
          // limits, a binding instant that moved, a ratio that rose as the scale fell): bisect,
          // or step down while nothing passes, by 3 % within 10 % of the limit (a window of
          // passing scales can be that narrow) and by 10 % further away.
          if (!predictable) next = lo > 0 ? (lo + hi) / 2 : (last.worst_ratio < 1.1 ? 0.97 : 0.9) * std::min(s, hi);
          next = std::max(next, s / 4);
          // just over a limit with nothing passing yet: small steps, the ratio need not fall
          // monotonically (a braking slowed down far enough can raise the tip's speed again)
          if (lo == 0 && last.worst_ratio < 1.02) next = std::max(next, 0.97 * s);
          if (!(next > lo && next < hi)) next = lo > 0 ? (lo + hi) / 2 : hi / 2;
          if (s <= 1.0 / 64) break;
          next = std::max(next, 1.0 / 64);
        }
        Trial tl = make(next);
        // where the last trial was worst, mapped in proportion to the new phase
        const double guess =
            std::clamp(tl.t0 + (last.t_worst - t_phase0) / d_phase * tl.duration, tl.t0, tl.t0 + tl.duration);
        t_phase0 = tl.t0, d_phase = tl.duration;
        double first = guess;  // the instant the proof takes first
        if (!prove_now) {
          // steer on the exact peak there, which is cheap; prove only within the band
          const CartesianPeaks peak =
              peak_near(tl.t, tl.t0, tl.t0 + tl.duration, guess, kPeakWindow * tl.duration, last.worst_order == 3);
          s_prev = s, r_prev = last.worst_ratio, order_prev = last.worst_order;
          s = next, last = peak, first = peak.t_worst;
          if (peak.worst_ratio > kRatioMax) {
            hi = s;
            continue;
          }
          lo = s;
          prove_now = peak.worst_ratio >= 1 - kScaleTol * peak.worst_order || hi - lo <= kScaleTol * hi;
          if (!prove_now) continue;
        }
        const CartesianPeaks pk = prove(tl, first);
        if (pk.worst_ratio <= kRatioMax) {
          proved = true;
          break;
        }
        // a peak elsewhere (or a bound that cannot be proved): this scale fails, and the search
        // goes on from the proof's worst instant
        hi = next, lo = 0, s = next, last = pk;
        s_prev = 0, order_prev = 0;
      }
      if (!proved) {
        // The worst ratio need not fall as the scale does (slow final ramps can overshoot the
        // release speed, a joint may need a larger scale of its own): sweep down from the top
        // in 7 % steps, then bisect between the first passing scale and the failing one above.
        double up = 1, pass = 0;
        for (double x = 0.93; x > 1.0 / 64 && pass == 0; up = x, x *= 0.93)
          if (attempt(x)) pass = x;
        for (int k = 0; pass > 0 && k < 8 && up - pass > kScaleTol * up; ++k) {
          const double mid = (pass + up) / 2;
          (attempt(mid) ? pass : up) = mid;
        }
        proved = pass > 0;
      }
      if (!proved)
        throw no_solution(std::string("the tip's Cartesian limits cannot be met during the ") +
                          (approach ? "approach" : "braking") + " even slowed down 64 times");
      tr = std::move(best);
      if (approach) approaches = std::move(best_app);
    }
  }
  // Every proof above reads the pieces one at a time: they must join up (a gap would be a jump of
  // the arm that no proof sees), and the release state must be the one asked for.
  for (int i = 0; i < n; ++i) {
    const std::vector<Piece>& ps = tr.joints[static_cast<size_t>(i)];
    for (size_t k = 0; k + 1 < ps.size(); ++k) {
      const JointState e = eval_piece(ps[k], ps[k].dt);
      const Piece& b = ps[k + 1];
      if (std::abs(e.q - b.q) > 1e-9 || std::abs(e.dq - b.dq) > 1e-9 * (1 + std::abs(b.dq)) ||
          std::abs(e.ddq - b.ddq) > 1e-7 * (1 + std::abs(b.ddq)) || std::abs(ps[k].t0 + ps[k].dt - b.t0) > 1e-12)
        throw internal_error("trajectory planner: joint " + std::to_string(i + 1) + "'s pieces do not join at t = " +
                             num(b.t0) + " s");
    }
    std::size_t cur = 0;
    const JointState r = state_at(ps, tr.t_release, cur);
    if (std::abs(r.q - q_r[i]) > 1e-9 || std::abs(r.dq - dq_r[i]) > 1e-9 || std::abs(r.ddq - ddq_r[i]) > 1e-7)
      throw internal_error("trajectory planner: joint " + std::to_string(i + 1) + " misses the release state");
  }
  if (!(tr.t_end <= kMaxTrajectoryDuration))
    throw no_solution("the throw would last " + num(tr.t_end) + " s, longer than " + num(kMaxTrajectoryDuration) + " s");
  tr.approach_bound = bound;
  tr.approach_joint_only = joint_only;
  // peaks on the same grids the checks used: the approach up to release, the braking after it
  if (opt_.cartesian || opt_.report_peaks) {
  // (with the limits enforced, the passing scans of the search are these same scans)
  const CartesianPeaks pa = opt_.cartesian ? peaks_app : cartesian_peaks(tr, 0, tr.t_release);
  const CartesianPeaks pb = opt_.cartesian ? peaks_brk : cartesian_peaks(tr, tr.t_release, tr.t_end);
  tr.peaks = pa.worst_ratio >= pb.worst_ratio ? pa : pb;
  tr.peaks.v = std::max(pa.v, pb.v);
  tr.peaks.a = std::max(pa.a, pb.a);
  tr.peaks.j = std::max(pa.j, pb.j);
  tr.peaks.w = std::max(pa.w, pb.w);
  tr.peaks.dw = std::max(pa.dw, pb.dw);
  tr.peaks.ddw = std::max(pa.ddw, pb.ddw);
  }

  // Release condition: tip acceleration along the release velocity, a = J ddq + dJ/dt dq (exact,
  // TipMotionModel), at and after release (5 ms, 0.25 ms step).
  const double vn = tw.head<3>().norm();
  tr.release_push = -std::numeric_limits<double>::infinity();
  tr.release_push_time = 0;
  if (vn > 0) {
    const Eigen::Vector3d u = tw.head<3>() / vn;
    double q[RevoluteChain::kMaxDof], dq[RevoluteChain::kMaxDof], ddq[RevoluteChain::kMaxDof];
    std::vector<std::size_t> cur(static_cast<std::size_t>(n), 0);
    for (int k = 0; k <= 20; ++k) {
      tr.state(tr.t_release + 2.5e-4 * k, cur.data(), q, dq, ddq);
      const double along = tip_.twist_rate(q, dq, ddq).a.dot(u);
      tr.release_push = std::max(tr.release_push, along);
      if (along > 0) tr.release_push_time = 2.5e-4 * k;
    }
  } else {
    tr.release_push = 0;
  }
  return tr;
}

}  // namespace throwkit::trajectory
