#include "throwkit/flip/flip_solve.hpp"

#include "throwkit/core/progress.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/QR>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/thread_pool.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/kinematics.hpp"
#include "throwkit/lp/lp_simplex.hpp"

namespace throwkit {

namespace {

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The free flight that the bottle follows after release, extrapolated back to the release
// instant ("virtual release"), for node 1 released at the origin at rest in translation with
// pitch theta and rate omega_r. Robot linear velocity v_R adds v_R to the COM velocity and
// nothing else (the equations do not depend on it), so one state serves every v_R.
struct VirtualRelease {
  Eigen::Vector2d v_c = Eigen::Vector2d::Zero();  //!< COM velocity minus v_R [m/s]
  Eigen::Vector2d dc = Eigen::Vector2d::Zero();   //!< COM position minus the actual COM [m]
  double omega = 0;                               //!< θ̇ of the flight [rad/s]
  double dtheta = 0;                              //!< pitch minus the release pitch [rad]
};

VirtualRelease free_release(double d, double theta, double omega_r) {
  VirtualRelease v;
  v.v_c = d * omega_r * Eigen::Vector2d(-std::sin(theta), std::cos(theta));
  v.omega = omega_r;
  return v;
}

// With a release force: integrate the force window with bottle-sim's model, then fly the
// end state back over the window as if it had been free all along.
VirtualRelease forced_release(const BottleParams& p, const BottleForce& f, double theta, double omega_r) {
  if (f.duration <= 0) return free_release(p.com_offset(), theta, omega_r);
  BottleState s0;
  s0.theta = theta;
  s0.omega = omega_r;
  BottleSimOptions so;
  so.dt = f.duration / 20.0;  // 20 RK4 steps over the window: far below other model errors
  so.t_end = f.duration;
  const BottleState s1 = bottle_simulate(p, s0, f, so).final.state;
  const double tau = f.duration, g = p.gravity;
  VirtualRelease v;
  v.omega = s1.omega;
  v.dtheta = s1.theta - s1.omega * tau - theta;
  v.v_c = bottle_com_velocity(p, s1) + Eigen::Vector2d(0, g * tau);
  const Eigen::Vector2d c_virtual = bottle_com(p, s1) - v.v_c * tau + Eigen::Vector2d(0, 0.5 * g * tau * tau);
  v.dc = c_virtual - bottle_com(p, s0);
  return v;
}

}  // namespace

BottleState release_state(const FlipSolution& s) {
  BottleState b;
  b.x = s.plane.r;
  b.y = s.plane.z;
  b.theta = s.plane.theta;
  b.vx = s.v_r;
  b.vy = s.v_z;
  b.omega = s.omega;
  return b;
}

void FlipOptions::validate() const {
  if (vz_grid < 2) throw ValueError("vz_grid", "outer v_z search needs at least 2 grid points, got " + std::to_string(vz_grid));
  // a bracket narrower than a few rounding steps of v_z never shrinks below the tolerance
  if (!(vz_tol >= 1e-9) || !std::isfinite(vz_tol))
    throw ValueError("vz_tol", "v_z search tolerance must be >= 1e-9 [m/s], got " + fmt(vz_tol));
  if (!(cart_speed_max > 0))
    throw ValueError("cart_speed_max", "Cartesian speed limit must be > 0 [m/s], got " + fmt(cart_speed_max));
  if (!(cart_rot_speed_max > 0))
    throw ValueError("cart_rot_speed_max",
                     "Cartesian rotation speed limit must be > 0 [rad/s], got " + fmt(cart_rot_speed_max));
  if (!(max_axis_tilt >= 0))
    throw ValueError("max_axis_tilt", "largest bottle axis tilt must be >= 0 [rad], got " + fmt(max_axis_tilt));
  if (!std::isfinite(land_z)) throw ValueError("land_z", "landing height must be finite [m]");
  if (!std::isfinite(land_pitch)) throw ValueError("land_pitch", "landing pitch must be finite [rad]");
  if (land_x && !std::isfinite(*land_x)) throw ValueError("land_x", "landing distance must be finite [m]");
  if (!(bottle_axis.norm() > 0.5)) throw ValueError("bottle_axis", "bottle axis must be a unit axis of the tip frame");
  if (!(bottle.gravity > 0)) throw ValueError("gravity", "gravity must be > 0 [m/s^2], got " + fmt(bottle.gravity));
  bottle.validate();
  if (release_force) release_force->validate();
}

double FlipOptions::grip_height() const {
  BottleState s;
  s.theta = land_pitch;
  return -bottle_lowest_y(bottle, s);
}

struct FlipSolver::Impl {
  const RobotModel& robot;
  FlipOptions o;
  int n;
  Kinematics kin;
  LpSimplex lp;
  LpProblem prob;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  double grip_h;
  double d;  // node 1 to COM along the axis [m]; 0 with point_mass

  // Per-configuration state from prepare().
  Eigen::VectorXd q;
  ThrowPlane plane;
  std::string reason;  // non-empty: configuration infeasible before any LP
  double dh = 0, dtheta = 0;  // COM drop to its landing height [m], rotation [rad]
  double c0_r = 0, c0_z = 0;   // COM at release in the plane [m]
  double cos_e = 1, sin_e = 0; // of the release pitch
  Eigen::VectorXd a, bz, bw;  // pinv: dq = a v_r + bz v_z + bw ω
  Eigen::VectorXd dq;         // scratch

  Impl(const RobotModel& r, const FlipOptions& opt)
      : robot(r), o(opt), n(r.dof()), kin(r), lp(std::max(6, r.dof()), 1 + 2 * r.dof()),
        J(6, r.dof()), grip_h(opt.grip_height()), d(opt.point_mass ? 0.0 : opt.bottle.com_offset()) {
    o.validate();
    o.bottle_axis.normalize();
    const int rows = o.lp == FlipLp::full ? 6 : n;
    prob = LpProblem(rows, 1 + 2 * n);
    const auto& lim = robot.limits();
    prob.c.setZero();
    prob.c.tail(2 * n).setConstant(-1.0);  // maximise −Σ(p + m) = minimise ‖dq‖₁
    for (int i = 0; i < n; ++i) {
      prob.lower(1 + i) = 0;
      prob.upper(1 + i) = lim.dq_max(i);
      prob.lower(1 + n + i) = 0;
      prob.upper(1 + n + i) = lim.dq_max(i);
    }
    dq.resize(n);
  }

  void prepare(const Eigen::VectorXd& q_in) {
    const auto& lim = robot.limits();
    if (q_in.size() != n)
      throw ValueError("q", "configuration has " + std::to_string(q_in.size()) + " joints, robot has " +
                                std::to_string(n));
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(q_in(i))) throw ValueError("q", "joint position q" + std::to_string(i + 1) + " is not finite");
      if (q_in(i) < lim.q_min(i) - 1e-12 || q_in(i) > lim.q_max(i) + 1e-12)
        throw ValueError("q", "joint position q" + std::to_string(i + 1) + " = " + fmt(q_in(i)) + " rad is outside [" +
                                  fmt(lim.q_min(i)) + ", " + fmt(lim.q_max(i)) + "]");
    }
    q = q_in;
    reason.clear();
    plane = throw_plane(kin.pose(q), o.bottle_axis);
    // The COM flies the parabola; node 1 sits d behind it along the axis (docs/flip.md).
    cos_e = std::cos(plane.theta);
    sin_e = std::sin(plane.theta);
    c0_r = plane.r + d * cos_e;
    c0_z = plane.z + d * sin_e;
    dh = c0_z - (o.land_z + grip_h + d * std::sin(o.land_pitch));
    dtheta = flip_delta_theta(plane.theta, o.land_pitch, o.turn);
    if (plane.r < 1e-6) {
      reason = "tip is on the base z axis: no throwing plane";
      return;
    }
    {
      BottleState b;
      b.x = plane.r;
      b.y = plane.z;
      b.theta = plane.theta;
      const double low = bottle_lowest_y(o.bottle, b);
      if (low <= o.land_z) {
        reason = "bottle at release reaches down to z = " + fmt(low) + " m, at or below the landing height land_z";
        return;
      }
    }
    if (plane.axis_tilt > o.max_axis_tilt) {
      reason = "bottle axis is " + fmt(plane.axis_tilt) + " rad out of the throwing plane (largest tilt max_axis_tilt " +
               fmt(o.max_axis_tilt) + ")";
      return;
    }
    kin.jacobian(q, J);
    Eigen::Matrix<double, 6, 1> ur, uz, uw;
    ur << plane.e_r, Eigen::Vector3d::Zero();
    uz << Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero();
    uw << Eigen::Vector3d::Zero(), plane.n;
    if (o.lp == FlipLp::pinv) {
      Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(J);
      a = cod.solve(ur);
      bz = cod.solve(uz);
      bw = cod.solve(uw);
      // J⁺ only reproduces the twist when the plane's three directions are in J's range.
      const double res = std::max({(J * a - ur).norm(), (J * bz - uz).norm(), (J * bw - uw).norm()});
      if (!(res < 1e-9)) {
        reason = "Jacobian is singular for the planar twist (pinv residual " + fmt(res) + ")";
        return;
      }
      if (o.pinv_solver == FlipPinvSolver::simplex) {
        prob.A.setZero();
        for (int i = 0; i < n; ++i) {
          prob.A(i, 0) = -a(i);
          prob.A(i, 1 + i) = 1.0;
          prob.A(i, 1 + n + i) = -1.0;
        }
      }
    } else {
      prob.A.col(0) = -ur;
      prob.A.middleCols(1, n) = J;
      prob.A.middleCols(1 + n, n) = -J;
    }
  }

  // The v_z search range for the flight (reason set when empty).
  bool vz_range(double& lo, double& hi) {
    const auto& lim = robot.limits();
    const double g = o.bottle.gravity;
    lo = flip_min_vz(dh, g);
    // Any dq in the box gives |v_z| <= Σ|J_zi| dq_max_i and |ω| <= Σ|nᵀJ_wi| dq_max_i.
    double vz_cap = 0, w_cap = 0;
    for (int i = 0; i < n; ++i) {
      vz_cap += std::abs(J(2, i)) * lim.dq_max(i);
      w_cap += std::abs(plane.n.dot(J.col(i).tail<3>())) * lim.dq_max(i);
    }
    if (o.cart_speed_limit) vz_cap = std::min(vz_cap, o.cart_speed_max);
    if (o.cart_rot_limit) w_cap = std::min(w_cap, o.cart_rot_speed_max);
    hi = vz_cap + d * w_cap * std::abs(cos_e);  // v_cz = v_z + d ω cos θ_E
    if (o.release_force) {
      // The force adds to the flight velocity; widen the range (infeasible points cost +inf).
      const auto& f = *o.release_force;
      hi += std::hypot(f.fx, f.fy) * f.duration / o.bottle.m1;
      // Flight rate ω_R + Δω(ω_R): Δω sampled at ω_R = 0, ±w_cap (it is nearly affine in ω_R
      // over a 20 ms window), with a 20 % + 0.1 rad/s margin; this only narrows the search range.
      double dw = 0;
      for (double w : {-w_cap, 0.0, w_cap})
        dw = std::max(dw, std::abs(forced_release(o.bottle, f, plane.theta, w).omega - w));
      const double wf_cap = w_cap + 1.2 * dw + 0.1;
      const double t_min = std::abs(dtheta) / wf_cap;
      if (t_min > flip_flight_time(lo, dh, g)) lo = std::max(lo, flip_vz_for_time(t_min, dh, g) - 0.05);
    } else if (w_cap > 0) {
      const double t_min = std::abs(dtheta) / w_cap;  // needs |ω| = |Δθ|/t <= w_cap
      if (t_min > flip_flight_time(lo, dh, g)) lo = std::max(lo, flip_vz_for_time(t_min, dh, g));
    } else {
      lo = INFINITY;
    }
    if (lo > hi) {
      const double t_need = std::abs(dtheta) / std::max(w_cap, 1e-300);
      reason = "turning " + fmt(dtheta) + " rad needs a flight of " + fmt(t_need) + " s (|omega| <= " +
               fmt(w_cap) + " rad/s), i.e. v_z >= " + fmt(lo) + " m/s, but at most " + fmt(hi) +
               " m/s is reachable";
      return false;
    }
    return true;
  }

  // Inner problem at vc, the vertical COM speed of the (virtual) free flight: optimal ‖dq‖₁ or
  // +inf; fills out when given.
  double eval(double vc, FlipSolution* out) {
    const auto& lim = robot.limits();
    const double g = o.bottle.gravity;
    // Without a release force one round is exact; with one, ω_R = ω − Δω(ω_R) is a fixed point
    // that three rounds settle far below the model's other errors (Δω depends weakly on ω_R).
    VirtualRelease vr;
    double t = 0, w_r = 0;
    for (int round = 0; round < (o.release_force ? 3 : 1); ++round) {
      t = flip_flight_time(vc, dh + vr.dc.y(), g);
      if (!(t > 0)) return INFINITY;
      w_r = (dtheta - vr.dtheta) / t - (vr.omega - w_r);
      vr = o.release_force ? forced_release(o.bottle, *o.release_force, plane.theta, w_r)
                           : free_release(d, plane.theta, w_r);
    }
    const double vz_r = vc - vr.v_c.y();  // release (robot) vertical speed
    if (vz_r < 0) return INFINITY;        // report: v_z >= 0
    if (o.cart_rot_limit && std::abs(w_r) > o.cart_rot_speed_max) return INFINITY;
    double v_lo = 0.0, v_hi = INFINITY;  // robot v_r >= 0 (report)
    if (o.cart_speed_limit) {
      if (vz_r > o.cart_speed_max) return INFINITY;
      v_hi = std::sqrt(o.cart_speed_max * o.cart_speed_max - vz_r * vz_r);
    }
    const double land_theta = plane.theta + dtheta;  // ≡ land_pitch
    if (o.land_x) {
      // Node 1 lands at c_r + v_cr t − d cos θ_B with v_cr = v_r + v_c,r.
      const double v_cr = (*o.land_x + d * std::cos(land_theta) - (c0_r + vr.dc.x())) / t;
      const double vr_r = v_cr - vr.v_c.x();
      if (vr_r < v_lo || vr_r > v_hi) return INFINITY;
      v_lo = v_hi = vr_r;
    }
    if (v_lo > v_hi) return INFINITY;

    double v_r = 0, cost = INFINITY;
    if (o.lp == FlipLp::pinv && o.pinv_solver == FlipPinvSolver::closed) {
      const Eigen::VectorXd b = vz_r * bz + w_r * bw;
      // Box rows lo_i <= a_i v + b_i <= hi_i cut [v_lo, v_hi] to an interval.
      double lo = v_lo, hi = v_hi;
      for (int i = 0; i < n; ++i) {
        const double m = lim.dq_max(i);
        if (std::abs(a(i)) < 1e-14) {
          if (std::abs(b(i)) > m) return INFINITY;
          continue;
        }
        double e1 = (-m - b(i)) / a(i), e2 = (m - b(i)) / a(i);
        if (e1 > e2) std::swap(e1, e2);
        lo = std::max(lo, e1);
        hi = std::min(hi, e2);
      }
      if (!(lo <= hi)) return INFINITY;
      // Σ|a_i v + b_i| is convex piecewise linear: its minimum is at an end or a kink.
      auto consider = [&](double v) {
        if (!(v >= lo && v <= hi)) return;
        const double c = (a * v + b).lpNorm<1>();
        if (c < cost || (c == cost && v < v_r)) {
          cost = c;
          v_r = v;
        }
      };
      consider(lo);
      if (std::isfinite(hi)) consider(hi);
      for (int i = 0; i < n; ++i)
        if (std::abs(a(i)) >= 1e-14) consider(-b(i) / a(i));
      if (!std::isfinite(cost)) return INFINITY;
      if (out) dq = a * v_r + b;
    } else {
      prob.lower(0) = v_lo;
      prob.upper(0) = v_hi;
      if (o.lp == FlipLp::pinv) {
        prob.b = vz_r * bz + w_r * bw;
      } else {
        prob.b << vz_r * Eigen::Vector3d::UnitZ(), w_r * plane.n;
      }
      const LpResult r = lp.solve(prob, true);
      if (r.status != LpStatus::optimal) return INFINITY;
      const auto x = lp.x();
      v_r = x(0);
      cost = -r.objective;
      // Clip to the bounds: the simplex may overshoot them by its primal tolerance (~1e-9).
      if (out) dq = x.segment(1, n).cwiseMax(0.0).cwiseMin(lim.dq_max) - x.segment(1 + n, n).cwiseMax(0.0).cwiseMin(lim.dq_max);
    }
    if (out) {
      out->feasible = true;
      out->reason.clear();
      out->q = q;
      out->dq = dq;
      out->v_r = v_r;
      out->v_z = vz_r;
      out->omega = w_r;
      out->flight_v_r = v_r + vr.v_c.x();  // COM velocity of the flight
      out->flight_v_z = vc;
      out->flight_omega = vr.omega;
      out->flight_time = t;
      out->land_x = c0_r + vr.dc.x() + out->flight_v_r * t - d * std::cos(land_theta);
      out->land_z = c0_z + vr.dc.y() + vc * t - 0.5 * g * t * t - d * std::sin(land_theta) - grip_h;
      out->peak_dq_ratio = dq.cwiseAbs().cwiseQuotient(lim.dq_max).maxCoeff();
      out->cart_speed = std::hypot(v_r, vz_r);
      out->cost = dq.lpNorm<1>();
      out->plane = plane;
      out->delta_theta = dtheta;
      out->dh = dh;
    }
    return cost;
  }

  // Earliest time the bottle's outline reaches land_z in the planned free flight, sampled
  // every ~1 ms and refined by bisection; flight_time when nothing touches earlier.
  double first_touch(const FlipSolution& s) const {
    const double g = o.bottle.gravity, t_end = s.flight_time;
    const double cr = s.land_x + d * std::cos(plane.theta + dtheta) - s.flight_v_r * t_end;  // COM at t = 0
    const double cz = s.land_z + grip_h + d * std::sin(plane.theta + dtheta) - s.flight_v_z * t_end +
                      0.5 * g * t_end * t_end;
    const double th0 = plane.theta + dtheta - s.flight_omega * t_end;
    auto gap = [&](double t) {
      BottleState b;
      b.theta = th0 + s.flight_omega * t;
      b.x = cr + s.flight_v_r * t - d * std::cos(b.theta);
      b.y = cz + s.flight_v_z * t - 0.5 * g * t * t - d * std::sin(b.theta);
      return bottle_lowest_y(o.bottle, b) - o.land_z;
    };
    const int steps = std::max(8, static_cast<int>(t_end / 1e-3));
    double prev = 0;
    for (int k = 1; k < steps; ++k) {
      const double t = t_end * k / steps;
      if (gap(t) < -1e-9) {
        double lo = prev, hi = t;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (gap(mid) < 0 ? hi : lo) = mid;
        }
        return hi;
      }
      prev = t;
    }
    return t_end;
  }

  void fill_infeasible(FlipSolution& s) const {
    s.feasible = false;
    s.q = q;
    s.plane = plane;
    s.delta_theta = dtheta;
    s.dh = dh;
    s.reason = reason;
  }
};

FlipSolver::FlipSolver(const RobotModel& robot, const FlipOptions& options)
    : impl_(std::make_unique<Impl>(robot, options)) {}
FlipSolver::~FlipSolver() = default;
FlipSolver::FlipSolver(FlipSolver&&) noexcept = default;
const FlipOptions& FlipSolver::options() const { return impl_->o; }

FlipSolution FlipSolver::solve(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  FlipSolution s;
  m.prepare(q);
  double lo = 0, hi = 0;
  if (m.reason.empty() && m.vz_range(lo, hi)) {
    const VzSearch r = search_vz([&](double v) { return m.eval(v, nullptr); }, lo, hi, m.o.vz_grid, m.o.vz_tol);
    if (r.feasible) {
      m.eval(r.v_z, &s);
      s.evaluations = r.evaluations + 1;
      const double t_touch = m.first_touch(s);
      if (t_touch < s.flight_time - 1e-9) {
        m.reason = "bottle would touch the landing surface at t = " + fmt(t_touch) + " s, before touchdown at " +
                   fmt(s.flight_time) + " s";
        FlipSolution bad;
        m.fill_infeasible(bad);
        bad.evaluations = s.evaluations;
        return bad;
      }
      return s;
    }
    std::string what = "the joint velocity box";
    if (m.o.cart_speed_limit || m.o.cart_rot_limit) what += " and the Cartesian limit";
    m.reason = "no COM vertical speed in [" + fmt(lo) + ", " + fmt(hi) + "] m/s satisfies " + what;
    if (m.o.land_x) m.reason += " with landing distance land_x " + fmt(*m.o.land_x) + " m";
    s.evaluations = r.evaluations;
  }
  m.fill_infeasible(s);
  return s;
}

double FlipSolver::cost_at(const Eigen::VectorXd& q, double v_z, FlipSolution* out) {
  impl_->prepare(q);
  if (!impl_->reason.empty()) return INFINITY;
  return impl_->eval(v_z, out);
}

std::vector<std::string> flip_columns(int dof) {
  std::vector<std::string> c;
  for (int i = 1; i <= dof; ++i) c.push_back("q" + std::to_string(i));
  for (int i = 1; i <= dof; ++i) c.push_back("dq" + std::to_string(i));
  for (const char* s : {"v_r", "v_z", "omega", "flight_time", "land_x", "land_z", "peak_dq_ratio", "cart_speed"})
    c.emplace_back(s);
  return c;
}

std::vector<double> flip_row(const FlipSolution& s) {
  std::vector<double> r(s.q.data(), s.q.data() + s.q.size());
  r.insert(r.end(), s.dq.data(), s.dq.data() + s.dq.size());
  for (double v : {s.v_r, s.v_z, s.omega, s.flight_time, s.land_x, s.land_z, s.peak_dq_ratio, s.cart_speed})
    r.push_back(v);
  return r;
}

double flip_bytes_per_configuration(int dof) {
  // The configuration, its solution (q, dq, scalars, reason) and its CSV row, with heap overhead.
  return static_cast<double>(sizeof(Eigen::VectorXd) + sizeof(FlipSolution)) + 3.0 * (8.0 * dof + 32.0) + 64.0 +
         25.0 * (2.0 * dof + 8.0);
}

std::vector<Eigen::VectorXd> flip_grid(const RobotModel& robot, const Eigen::VectorXd& base_q,
                                       const std::vector<int>& joints, double step, uint64_t max_memory) {
  const int n = robot.dof();
  const auto& lim = robot.limits();
  if (!(step > 0) || !std::isfinite(step))
    throw ValueError("grid_step", "configuration grid step must be > 0 [rad], got " + fmt(step));
  if (base_q.size() != n)
    throw ValueError("base_q", "base configuration has " + std::to_string(base_q.size()) + " values, robot has " +
                                   std::to_string(n) + " joints");
  // Sizes in double first: a tiny step must be refused with an estimate, not overflow a long.
  std::vector<double> counts;
  std::vector<bool> seen(n, false);
  double total_d = 1;
  for (int j : joints) {
    if (j < 1 || j > n) throw ValueError("grid", "swept joint " + std::to_string(j) + " is not in 1.." + std::to_string(n));
    if (seen[j - 1]) throw ValueError("grid", "swept joint " + std::to_string(j) + " is listed twice");
    seen[j - 1] = true;
    const double c = std::floor((lim.q_max(j - 1) - lim.q_min(j - 1)) / step + 1e-9) + 1;
    counts.push_back(c);
    total_d *= c;
  }
  const double need = total_d * flip_bytes_per_configuration(n);
  if (!(need <= static_cast<double>(max_memory)))
    throw ValueError("max_memory", "the grid has " + format_count(total_d) + " configurations and needs about " +
                                       human_bytes(need) + " of memory, above the memory limit " +
                                       human_bytes(static_cast<double>(max_memory)));
  std::vector<std::vector<double>> axes;
  for (size_t a = 0; a < counts.size(); ++a) {
    const int j = joints[a];
    std::vector<double> v;
    const long count = static_cast<long>(counts[a]);
    for (long k = 0; k < count; ++k) v.push_back(lim.q_min(j - 1) + k * step);
    axes.push_back(std::move(v));
  }
  size_t total = 1;
  for (const auto& ax : axes) total *= ax.size();
  std::vector<Eigen::VectorXd> qs;
  qs.reserve(total);
  std::vector<size_t> idx(axes.size(), 0);
  for (size_t c = 0; c < total; ++c) {
    Eigen::VectorXd q = base_q;
    for (size_t k = 0; k < axes.size(); ++k) q(joints[k] - 1) = axes[k][idx[k]];
    qs.push_back(q);
    for (size_t k = axes.size(); k-- > 0;) {  // odometer, last joint fastest
      if (++idx[k] < axes[k].size()) break;
      idx[k] = 0;
    }
  }
  return qs;
}

std::vector<FlipSolution> flip_solve_all(const RobotModel& robot, const FlipOptions& options,
                                         const std::vector<Eigen::VectorXd>& qs, int threads,
                                         Progress* progress) {
  std::vector<FlipSolution> out(qs.size());
  if (qs.empty()) {
    FlipSolver check(robot, options);  // still refuse bad options
    return out;
  }
  // Chunks of 64 configurations keep the LP's warm starts useful. Each chunk gets a fresh
  // solver, so a result depends only on its chunk, never on which thread ran what before:
  // the output is bit-identical for any thread count.
  constexpr size_t kChunk = 64;
  const size_t chunks = (qs.size() + kChunk - 1) / kChunk;
  parallel_for(static_cast<int64_t>(chunks), thread_count(threads), [&](int64_t chunk, int) {
    FlipSolver solver(robot, options);
    const size_t i = static_cast<size_t>(chunk) * kChunk;
    const size_t end = std::min(qs.size(), i + kChunk);
    for (size_t k = i; k < end; ++k) out[k] = solver.solve(qs[k]);
    if (progress) progress->add(end - i);
  });
  return out;
}

const char* flip_lp_name(FlipLp lp) { return lp == FlipLp::pinv ? "pinv" : "full"; }

const char* pinv_solver_name(FlipPinvSolver s) { return s == FlipPinvSolver::closed ? "closed" : "simplex"; }

Eigen::VectorXd flip_default_base_q(int dof) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(dof);
  if (dof > 0) q(dof - 1) = M_PI / 4;  // report: q7 = π/4
  return q;
}

BottleForce default_release_force() {
  BottleForce f;
  f.fx = 1.0;
  f.fy = 0.0;
  f.duration = 0.02;
  f.node = 1;
  return f;
}

}  // namespace throwkit
