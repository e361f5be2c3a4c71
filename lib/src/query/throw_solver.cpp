#include "throwkit/query/throw_solver.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "throwkit/lp/farkas.hpp"
#include "throwkit/lp/lp_simplex.hpp"
#include "throwkit/lp/speed_dual.hpp"
#include "throwkit/lp/velocity_lp.hpp"
#include "throwkit/query/throw_geometry.hpp"
#include "throwkit/robot/hand_symmetry.hpp"

namespace throwkit::query {

const char* drop_name(Drop d) {
  static const char* names[kDrops] = {"geometry",    "joint1_limit",    "ascending",      "palm",      "joint7_limit",
                                      "joint_speed", "cartesian_speed", "rotation_speed", "stoppable", "verification"};
  return names[static_cast<int>(d)];
}

namespace {

constexpr double kLimitSlack = 1e-12;     // [rad]: rounding of a turned joint at its limit
constexpr double kShootTol = 1e-10;       // [m]: drag shooting stops when the range is this close
constexpr double kShootAccept = 1e-6;     // [m]: a shot that ends farther than this from the box has not converged
constexpr double kMaxShootSpeed = 100.0;  // [m/s]: no throw of an arm is faster

bool within(double x, double lo, double hi) { return x >= lo - kLimitSlack && x <= hi + kLimitSlack; }

}  // namespace

namespace {
// release_speed_bound into m (sized already: no allocation in the solver's loop).
void speed_bound_into(const ThrowLimits& lim, const Eigen::VectorXd& q, Eigen::VectorXd& m) {
  m = lim.dq_max;
  if (lim.ddq_max.size() != m.size()) return;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double room = std::max(0.0, std::min(q(i) - lim.q_min(i), lim.q_max(i) - q(i)));
    m(i) = std::min(m(i), std::sqrt(2 * lim.ddq_max(i) * room));
  }
}
}  // namespace

Eigen::VectorXd release_speed_bound(const ThrowLimits& lim, const Eigen::VectorXd& q) {
  Eigen::VectorXd m(lim.dq_max.size());
  speed_bound_into(lim, q, m);
  return m;
}

struct ThrowSolver::Impl {
  RevoluteChain chain;
  ThrowLimits lim;
  flight::Model flight;
  Eigen::Vector2d axis;
  int n;
  FullSpeedLp speed_lp;
  LpSimplex box_lp, feasible_lp;
  LpProblem box, feasible;  // min-peak LP with the angular velocity boxed; its constraints alone
  static constexpr int kConstraintRows = 9;  // velocity (3 eq) and rotation box (3 le, 3 ge) rows
  LpBasis feasible_basis, box_basis;
  // Multipliers that proved recent rotation-capped problems infeasible: most of them are, and
  // checking an old proof (one Aᵀy) is far cheaper than the simplex run that finds a new one.
  // They are proofs for `feasible` (the constraints without the peak rows).
  static constexpr int kProofs = 4;
  Eigen::VectorXd proofs[kProofs];
  int next_proof = 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J0;  // Jacobian at the aimed configuration (joint 7 not turned)
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;   // Jacobian at the release configuration
  Eigen::VectorXd q, qr, dq, bound, neg_bound;  // solve()'s scratch, sized once

  Impl(const RevoluteChain& c, const ThrowLimits& l, const flight::Model& f, const Eigen::Vector2d& a)
      : chain(c), lim(l), flight(f), axis(a), n(c.dof()), speed_lp(c.dof()), box_lp(kConstraintRows + 2 * c.dof(), c.dof() + 1),
        feasible_lp(kConstraintRows, c.dof()), box(kConstraintRows + 2 * c.dof(), c.dof() + 1),
        feasible(kConstraintRows, c.dof()), J0(6, c.dof()), J(6, c.dof()), q(c.dof()), qr(c.dof()), dq(c.dof()), bound(c.dof()),
        neg_bound(c.dof()) {
    // Min-peak LP with the angular velocity boxed: x = (dq, t), max -t.
    box.sense.assign(box.rows(), RowSense::le);
    for (int k = 0; k < 3; ++k) box.sense[k] = RowSense::eq;
    for (int k = 0; k < 3; ++k) box.sense[3 + k] = RowSense::le, box.sense[6 + k] = RowSense::ge;
    for (int i = 0; i < n; ++i) {
      box.A(kConstraintRows + 2 * i, i) = 1, box.A(kConstraintRows + 2 * i, n) = -lim.dq_max(i);
      box.A(kConstraintRows + 1 + 2 * i, i) = -1, box.A(kConstraintRows + 1 + 2 * i, n) = -lim.dq_max(i);
    }
    box.c.setZero();
    box.c(n) = -1;
    feasible.sense.assign(box.sense.begin(), box.sense.begin() + kConstraintRows);
    feasible.c.setZero();
  }

  // A point carried by the arm, after joint 1 turns by `angle` (everything after joint 1 turns
  // rigidly about its axis).
  Eigen::Vector3d turned_by_joint1(const Eigen::Vector3d& x, double angle) const {
    const Rigid& base = chain.links()[0];
    return base.t + Eigen::AngleAxisd(angle, base.R.col(2)) * (x - base.t);
  }

  // Fastest tip speed s* along unit u within |dq| <= bound, and a dq* reaching it: the
  // closed-form dual of the speed LP (speed_dual.hpp, as hedgehog-build computes vmax), the
  // simplex when the dual's primal step is degenerate.
  double fastest_along(const Eigen::Vector3d& u, Eigen::VectorXd& dq_star) {
    Eigen::Vector3d e1 = u.cross(Eigen::Vector3d::UnitZ());
    if (e1.squaredNorm() < 1e-12) e1 = u.cross(Eigen::Vector3d::UnitX());
    e1.normalize();
    const Eigen::Vector3d e2 = u.cross(e1);
    double c[RevoluteChain::kMaxDof], ax[RevoluteChain::kMaxDof], ay[RevoluteChain::kMaxDof];
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d col = J.block<3, 1>(0, i);
      c[i] = col.dot(u), ax[i] = col.dot(e1), ay[i] = col.dot(e2);
    }
    const SpeedDual sd = full_speed_dual(c, ax, ay, bound.data(), n);
    if (sd.s >= 0 && full_speed_primal(sd, c, ax, ay, bound.data(), n, dq_star.data())) {
      double s = 0;
      for (int i = 0; i < n; ++i) s += c[i] * dq_star[i];
      return s;
    }
    neg_bound = -bound;
    return speed_lp.solve(J.topRows<3>(), u, neg_bound, bound, std::numeric_limits<double>::infinity(), &dq_star);
  }

  // Joint velocity with the lowest peak ratio that moves the tip at `vel` with |w| <= cap
  // (each component within cap / sqrt(3), an inner box of the ball) and |dq| <= bound, into
  // dq. False when none. Most of these problems are infeasible: a small LP of the constraints
  // alone (9 rows, no peak variable) decides that first, and only a feasible one gets the
  // min-peak LP (9 + 2n rows).
  // With lowest_peak = false, the feasibility LP's point itself is dq (every limit holds).
  bool boxed_dq(const Eigen::Vector3d& vel, bool lowest_peak = true) {
    // The constraints (velocity rows, then the rotation box's upper and lower faces) go into
    // `feasible`; `box` copies them only for a feasible problem, most are not.
    const double b = lim.rotation_cap / std::sqrt(3.0);
    feasible.lower = -bound;  // sized n at construction: no allocation per call
    feasible.upper = bound;
    for (int k = 0; k < 3; ++k) {
      for (int i = 0; i < n; ++i) {
        feasible.A(k, i) = J(k, i);
        feasible.A(3 + k, i) = J(3 + k, i);
        feasible.A(6 + k, i) = J(3 + k, i);
      }
      feasible.b(k) = vel(k), feasible.b(3 + k) = b, feasible.b(6 + k) = -b;
    }
    for (const auto& y : proofs)
      if (y.size() && proves_infeasible(feasible, y)) return false;
    const LpResult f = feasible_lp.solve(feasible, true);  // same shape every call: warm start
    if (f.status == LpStatus::infeasible && proves_infeasible(feasible, feasible_lp.duals())) {
      proofs[next_proof] = feasible_lp.duals();
      next_proof = (next_proof + 1) % kProofs;
    }
    if (f.status != LpStatus::optimal) return false;
    if (!lowest_peak) {
      dq = feasible_lp.x().head(n);
      return true;
    }
    box.A.topLeftCorner(kConstraintRows, n) = feasible.A;
    box.b.head(kConstraintRows) = feasible.b;
    box.lower.head(n) = -bound;  // sized n + 1 at construction
    box.upper.head(n) = bound;
    box.lower(n) = 0, box.upper(n) = 1;
    // Start the min-peak LP at that feasible point with t = 1: the same basis plus the peak
    // rows' logicals (|dq_i| <= bound_i <= dq_max_i, so they are feasible), no phase 1.
    feasible_lp.get_basis(feasible_basis);
    box_basis.rows = box.rows(), box_basis.cols = box.cols();
    box_basis.status.assign(box.cols() + box.rows(), VarStatus::basic);
    for (int i = 0; i < n; ++i) box_basis.status[i] = feasible_basis.status[i];
    box_basis.status[n] = VarStatus::at_upper;
    for (int k = 0; k < kConstraintRows; ++k) box_basis.status[n + 1 + k] = feasible_basis.status[n + k];
    box_lp.set_basis(box_basis);
    const LpResult r = box_lp.solve(box, true);
    if (r.status != LpStatus::optimal) return false;
    dq = box_lp.x().head(n);
    return true;
  }
};

ThrowSolver::ThrowSolver(const RevoluteChain& chain, const ThrowLimits& limits, const flight::Model& flight,
                         const Eigen::Vector2d& axis_xy)
    : impl_(std::make_unique<Impl>(chain, limits, flight, axis_xy)) {}
ThrowSolver::~ThrowSolver() = default;

void ThrowSolver::forget() {
  Impl& m = *impl_;
  m.box_lp.reset();
  m.feasible_lp.reset();
  m.speed_lp.reset();
  for (auto& y : m.proofs) y.resize(0);
  m.next_proof = 0;
}
ThrowSolver::ThrowSolver(ThrowSolver&&) noexcept = default;

namespace {
// ThrowSolver::release_speed with c = cos(gamma), s = sin(gamma) given.
bool speed_to_land(const flight::Model& flight, double r, double h, double c, double s, double* v, double* t,
                   double* v_land, Drop* why) {
  const double g = flight.gravity;
  // Gravity: h + r tan(gamma) - g r^2 / (2 v^2 cos^2) = 0.
  const double lift = r * s / c + h;
  if (!(c > 0) || !(lift > 0) || !(r > 0)) {
    *why = Drop::geometry;
    return false;
  }
  double speed = r / c * std::sqrt(g / (2 * lift));
  if (flight.drag == 0) {
    const double time = r / (speed * c);
    if (!(speed * s - g * time < 0)) {
      *why = Drop::ascending;
      return false;
    }
    *v = speed, *t = time, *v_land = std::sqrt(speed * speed + 2 * g * h);
    return true;
  }
  // Drag: shoot on the speed (drag only shortens the range, so the gravity speed brackets from below).
  auto range = [&](double sp, flight::Landing* at) {
    flight::State x;
    x << 0.0, h, sp * c, sp * s;
    const flight::Landing l = flight::fly_to_ground(flight, x, 60.0);
    if (at) *at = l;
    return l.landed ? l.state[0] : -INFINITY;
  };
  double lo = speed, f_lo = range(lo, nullptr) - r;
  double hi = speed * 1.25, f_hi = range(hi, nullptr) - r;
  while (f_hi < 0 && hi < kMaxShootSpeed) {
    lo = hi, f_lo = f_hi;
    hi *= 1.5;
    f_hi = range(hi, nullptr) - r;
  }
  if (!(f_hi >= 0) || !std::isfinite(f_lo)) {
    *why = Drop::geometry;
    return false;
  }
  // Illinois regula falsi.
  int side = 0;
  double mid = hi;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; ++it) {
    mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double f = range(mid, nullptr) - r;
    if (std::fabs(f) < kShootTol) break;
    if (f < 0) {
      lo = mid, f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = mid, f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  flight::Landing at;
  range(mid, &at);
  if (!at.landed) {
    *why = Drop::geometry;
    return false;
  }
  // The range jumps where the flight stops reaching the box height (its top just grazes it):
  // the bracket then closes on that jump, not on the box. Such a throw would meet the box on
  // the way up, as the gravity case's `ascending`; it is refused here, not by the checker.
  if (!(std::fabs(at.state[0] - r) <= kShootAccept)) {
    *why = Drop::ascending;
    return false;
  }
  *v = mid, *t = at.time, *v_land = std::hypot(at.state[2], at.state[3]);
  return true;
}
}  // namespace

bool ThrowSolver::release_speed(double r, double h, double gamma, double* v, double* t, double* v_land,
                                Drop* why) const {
  return speed_to_land(impl_->flight, r, h, std::cos(gamma), std::sin(gamma), v, t, v_land, why);
}

bool ThrowSolver::solve(const double* q_in, const Eigen::Vector3d& target, double phi, double gamma, Aim aim,
                        double pitch_slack, Throw& out, Drop* why, const ConfigFacts* known, bool lowest_peak) {
  Impl& m = *impl_;
  const int n = m.n;
  Eigen::VectorXd& q = m.q;
  q = Eigen::Map<const Eigen::VectorXd>(q_in, n);
  // The checks that need only the tip position come first; forward kinematics (pose and
  // Jacobian in one pass) runs only for a candidate that passes them.
  const Eigen::Vector3d p0 = known ? known->tip : m.chain.position(q.data());
  Eigen::Vector3d p = p0;

  // Joint 1: aim the throw (report §2.2) or keep the configuration (§2.1).
  if (aim == Aim::turn_joint1) {
    const Eigen::Vector2d tip = p0.head<2>() - m.axis, box = target.head<2>() - m.axis;
    const double d = tip.norm(), r_B = box.norm();
    const double r = flight_distance(r_B, d, phi);
    if (!std::isfinite(r)) {
      *why = Drop::geometry;
      return false;
    }
    const double alpha = tip_azimuth(std::atan2(box.y(), box.x()), d, phi, r);
    double q1 = q(0) + wrap_angle(alpha - std::atan2(tip.y(), tip.x()));
    if (!within(q1, m.lim.q_min(0), m.lim.q_max(0))) {
      const double alt = q1 + (q1 > q(0) ? -2 * M_PI : 2 * M_PI);
      if (!within(alt, m.lim.q_min(0), m.lim.q_max(0))) {
        *why = Drop::joint1_limit;
        return false;
      }
      q1 = alt;
    }
    q1 = std::clamp(q1, m.lim.q_min(0), m.lim.q_max(0));
    if (q1 != q(0)) p = m.turned_by_joint1(p0, q1 - q(0));
    q(0) = q1;
  }
  Rigid pose;
  bool have_pose = false, tip_on_last_axis = false;
  const Eigen::Vector2d w = target.head<2>() - p.head<2>();
  const double r = w.norm(), h = p.z() - target.z();
  // Azimuth of the horizontal velocity (r = 0 fails below: the box is right under the tip).
  const double cos_theta = r > 0 ? w.x() / r : 1, sin_theta = r > 0 ? w.y() / r : 0;

  // Pitch: the grid value first; then, within the slack, the pitch of the slowest throw
  // (45 degrees above the line of sight to the box, clamped) and the two ends of the slack.
  const double sight = std::atan2(-h, r);
  const double slowest = std::clamp(0.5 * (M_PI / 2 + sight), gamma - pitch_slack, gamma + pitch_slack);
  const double tries[] = {gamma, slowest, gamma - pitch_slack, gamma + pitch_slack};
  Drop last = Drop::geometry;
  bool solved = false;
  for (int k = 0; k < 4; ++k) {
    if (k > 0 && !(pitch_slack > 0)) break;
    if (k > 0 && tries[k] == tries[0]) continue;
    const double gam = tries[k];
    double v = 0, t = 0, v_land = 0;
    Drop d;
    const double cg = std::cos(gam), sg = std::sin(gam);
    if (!speed_to_land(m.flight, r, h, cg, sg, &v, &t, &v_land, &d)) {
      last = d;
      continue;
    }
    const Eigen::Vector3d vel(v * cg * cos_theta, v * cg * sin_theta, v * sg);
    if (v > m.lim.speed_cap) {
      last = Drop::cartesian_speed;
      continue;
    }
    if (!have_pose) {
      if (known && known->cos_sin) {  // joint 1 may have turned; the others are as known
        double cs[2 * RevoluteChain::kMaxDof];
        std::copy(known->cos_sin, known->cos_sin + 2 * n, cs);
        if (q(0) != q_in[0]) cs[0] = std::cos(q(0)), cs[1] = std::sin(q(0));
        m.chain.jacobian_cs(cs, pose, m.J0);
      } else {
        m.chain.jacobian(q.data(), pose, m.J0);
      }
      // Turning joint 7 about its own axis moves nothing else when the tip lies on that axis
      // (the Panda's flange and hand): the Jacobian then stays J0.
      tip_on_last_axis = m.J0.block<3, 1>(0, n - 1).norm() <= 1e-12;
      have_pose = true;
    }
    // Palm and joint 7: the velocity in the hand frame must not point into the palm (-z), and
    // joint 7 turns the hand about z so the velocity lies in the opening's x-z plane.
    const Eigen::Vector3d vh = pose.R.transpose() * vel;
    if (vh.z() < 0) {
      last = Drop::palm;
      continue;
    }
    Eigen::VectorXd& qr = m.qr;
    qr = q;
    const double dot = m.J0.block<3, 1>(3, n - 1).dot(pose.R.col(2));
    if (std::fabs(dot) > kHandAxisAlignDot && std::hypot(vh.x(), vh.y()) > 1e-12) {
      qr(n - 1) += turn_to_hand_x(vh.x(), vh.y(), dot);
      if (!within(qr(n - 1), m.lim.q_min(n - 1), m.lim.q_max(n - 1))) {
        last = Drop::joint7_limit;
        continue;
      }
      qr(n - 1) = std::clamp(qr(n - 1), m.lim.q_min(n - 1), m.lim.q_max(n - 1));
    }
    // Joint velocity: the full speed LP along u gives the fastest s* and its dq*; v / s*
    // scales it to the lowest peak ratio that reaches v.
    if (tip_on_last_axis || qr(n - 1) == q(n - 1)) {
      m.J = m.J0;
    } else {
      Eigen::Vector3d ptmp;
      m.chain.jacobian(qr.data(), ptmp, m.J);
    }
    const Eigen::Vector3d u = vel / v;
    Eigen::VectorXd& dq = m.dq;
    speed_bound_into(m.lim, qr, m.bound);
    const double smax = m.fastest_along(u, dq);
    if (!(smax >= v)) {
      last = Drop::joint_speed;
      continue;
    }
    dq *= v / smax;
    bool peak_lowest = true;
    if (std::isfinite(m.lim.rotation_cap) && (m.J.bottomRows<3>() * dq).norm() > m.lim.rotation_cap) {
      if (!m.boxed_dq(vel, lowest_peak)) {
        last = Drop::rotation_speed;
        continue;
      }
      peak_lowest = lowest_peak;
    }
    out.q = qr;
    out.dq = dq;
    out.release = p;
    out.velocity = vel;
    out.flight_time = t;
    out.landing_speed = v_land;
    out.max_speed = smax;
    out.margin = std::min(smax, m.lim.speed_cap) - v;
    out.peak_dq_ratio = (dq.array().abs() / m.lim.dq_max.array()).maxCoeff();
    out.peak_lowest = peak_lowest;
    solved = true;
    break;
  }
  if (!solved) *why = last;
  return solved;
}

bool ThrowSolver::lower_peak(Throw& t) {
  if (t.peak_lowest) return true;
  Impl& m = *impl_;
  Eigen::Vector3d p;
  m.chain.jacobian(t.q.data(), p, m.J);
  speed_bound_into(m.lim, t.q, m.bound);
  if (!m.boxed_dq(t.velocity)) return false;
  t.dq = m.dq;
  t.peak_dq_ratio = (m.dq.array().abs() / m.lim.dq_max.array()).maxCoeff();
  t.peak_lowest = true;
  return true;
}

}  // namespace throwkit::query
