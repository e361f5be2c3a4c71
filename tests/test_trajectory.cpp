// The throw trajectory: seeded random release states on the shipped Panda. Every joint limit
// holds along the whole trajectory (analytic piece extrema and an independent dense sampling),
// the release state is hit, the arm ends at rest, q, dq, ddq are continuous; the tip's speed
// through KDL's FK stays under the Cartesian limit; the approach is never shorter than its lower
// bound and within 5 % of it where only joint limits bind; bad inputs are refused.
#include "throwkit/trajectory/throw_trajectory.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "panda_ready.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/core/limit_slack.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/tkb.hpp"
#include <Eigen/Geometry>

#include "throwkit/robot/kinematics.hpp"
#include "throwkit/robot/tip_motion.hpp"
#include "throwkit/trajectory/hand_roll.hpp"
#include "throwkit/trajectory/release_acceleration.hpp"
#include "throwkit/trajectory/trajectory_csv.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

using namespace throwkit;
using namespace throwkit::trajectory;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;

struct Arm {
  RobotModel robot = RobotModel::load(kShare + "/robots/panda.urdf", "panda_link0", "panda_grasptarget");
  LimitsProfile profile = LimitsProfile::load(kShare + "/robots/panda.limits");
  RevoluteChain chain = RevoluteChain::from_kdl(robot.chain());
  ArmLimits lim = ArmLimits::from(robot, profile);
};
const Arm& arm() {
  static const Arm a;
  return a;
}

Eigen::VectorXd ready() { return panda_ready_pose(); }

struct Release {
  Eigen::VectorXd q, dq;
  Eigen::VectorXd ddq = Eigen::VectorXd::Zero(7);  // the release acceleration
};
// Release states well inside the limits (10 % margin in position, 70 % of the speed limit).
std::vector<Release> random_releases(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const ArmLimits& L = arm().lim;
  std::vector<Release> out;
  for (int k = 0; k < count; ++k) {
    Release r{Eigen::VectorXd(7), Eigen::VectorXd(7), Eigen::VectorXd::Zero(7)};
    for (int i = 0; i < 7; ++i) {
      const double span = L.q_max[i] - L.q_min[i];
      r.q[i] = L.q_min[i] + span * (0.1 + 0.8 * U(rng));
      r.dq[i] = L.dq_max[i] * 0.7 * (2 * U(rng) - 1);
    }
    out.push_back(r);
  }
  return out;
}

constexpr double kRel = 1e-9;

// Every joint limit, analytically over the pieces and by dense independent sampling; continuity.
void check_joint_limits(const ThrowTrajectory& tr, const Eigen::VectorXd& start, const Release& r) {
  const ArmLimits& L = arm().lim;
  for (int i = 0; i < tr.dof(); ++i) {
    const auto& ps = tr.joints[i];
    ASSERT_FALSE(ps.empty());
    const PieceExtrema e = piece_extrema(ps);
    const double span = L.q_max[i] - L.q_min[i];
    EXPECT_GE(e.q_min, L.q_min[i] - kRel * span) << "joint " << i + 1;
    EXPECT_LE(e.q_max, L.q_max[i] + kRel * span) << "joint " << i + 1;
    EXPECT_LE(e.dq_abs, L.dq_max[i] * (1 + kRel)) << "joint " << i + 1;
    EXPECT_LE(e.ddq_abs, L.ddq_max[i] * (1 + kRel)) << "joint " << i + 1;
    EXPECT_LE(e.jerk_abs, L.dddq_max[i] * (1 + kRel)) << "joint " << i + 1;
    // starts at rest at the start configuration, pieces back to back and continuous
    EXPECT_EQ(ps.front().t0, 0);
    EXPECT_NEAR(ps.front().q, start[i], 1e-12);
    EXPECT_EQ(ps.front().dq, 0);
    EXPECT_EQ(ps.front().ddq, 0);
    for (std::size_t k = 0; k + 1 < ps.size(); ++k) {
      const JointState a = eval_piece(ps[k], ps[k].dt);
      EXPECT_NEAR(ps[k].t0 + ps[k].dt, ps[k + 1].t0, 1e-12);
      EXPECT_NEAR(a.q, ps[k + 1].q, 1e-9) << "joint " << i + 1 << " piece " << k;
      EXPECT_NEAR(a.dq, ps[k + 1].dq, 1e-9) << "joint " << i + 1 << " piece " << k;
      EXPECT_NEAR(a.ddq, ps[k + 1].ddq, 1e-9 * L.ddq_max[i]) << "joint " << i + 1 << " piece " << k;
    }
    const JointState end = eval_piece(ps.back(), ps.back().dt);
    EXPECT_NEAR(end.dq, 0, 1e-9) << "joint " << i + 1;
    EXPECT_NEAR(end.ddq, 0, 1e-9 * L.ddq_max[i]) << "joint " << i + 1;
    EXPECT_LE(ps.back().t0 + ps.back().dt, tr.t_end + 1e-12);
  }
  // the release state, exactly at t_release, and the arm at rest at the end
  const ArmState s = tr.at(tr.t_release);
  for (int i = 0; i < tr.dof(); ++i) {
    EXPECT_NEAR(s.q[i], r.q[i], 1e-9);
    EXPECT_NEAR(s.dq[i], r.dq[i], 1e-9);
    EXPECT_NEAR(s.ddq[i], r.ddq[i], 1e-9 * L.ddq_max[i]);
  }
  const ArmState just_before = tr.at(tr.t_release - 1e-9);
  EXPECT_LE((just_before.q - r.q).norm(), 1e-8);
  const ArmState e = tr.at(tr.t_end), later = tr.at(tr.t_end + 1);
  EXPECT_LE(e.dq.norm(), 1e-9);
  EXPECT_LE(e.ddq.norm(), 1e-9);
  EXPECT_LE((e.q - later.q).norm(), 1e-12);
  EXPECT_EQ(later.dq.norm(), 0);
  // independent dense sampling (0.1 ms): positions, velocities, accelerations and the jerk as
  // a finite difference of the acceleration
  ArmState prev = tr.at(0);
  const double h = 1e-4;
  for (double t = h; t <= tr.t_end + h; t += h) {
    const ArmState x = tr.at(t);
    for (int i = 0; i < tr.dof(); ++i) {
      const double span = L.q_max[i] - L.q_min[i];
      ASSERT_GE(x.q[i], L.q_min[i] - kRel * span) << t;
      ASSERT_LE(x.q[i], L.q_max[i] + kRel * span) << t;
      ASSERT_LE(std::abs(x.dq[i]), L.dq_max[i] * (1 + kRel)) << t;
      ASSERT_LE(std::abs(x.ddq[i]), L.ddq_max[i] * (1 + kRel)) << t;
      ASSERT_LE(std::abs(x.ddq[i] - prev.ddq[i]) / h, L.dddq_max[i] * (1 + 1e-6)) << t;
      // continuity in velocity: |dq(t) - dq(t - h)| <= h a_max
      ASSERT_LE(std::abs(x.dq[i] - prev.dq[i]), h * L.ddq_max[i] * (1 + 1e-6)) << t;
    }
    prev = x;
  }
}

}  // namespace

TEST(JerkProfile, RampIsFastestAndEndsExactly) {
  std::vector<Piece> ps;
  const double te = append_ramp(ps, 0.5, 0.1, -1.0, 2.0, 15, 7500);
  EXPECT_NEAR(te - 0.5, ramp_time(3.0, 15, 7500), 1e-15);
  EXPECT_NEAR(te - 0.5, 3.0 / 15 + 15.0 / 7500, 1e-15);
  const JointState e = eval_piece(ps.back(), ps.back().dt);
  EXPECT_NEAR(e.dq, 2.0, 1e-12);
  EXPECT_NEAR(e.ddq, 0, 1e-9);
  EXPECT_NEAR(e.q - 0.1, (2.0 - 1.0) / 2 * (te - 0.5), 1e-12);  // odd-symmetric acceleration
  ps.clear();
  append_ramp(ps, 0, 0, 0, 1e-3, 15, 7500);  // triangle
  EXPECT_EQ(ps.size(), 2u);
  EXPECT_NEAR(ramp_time(1e-3, 15, 7500), 2 * std::sqrt(1e-3 / 7500), 1e-15);
}

// The ramp between boundary accelerations: ends exactly at (v2, a2), within |a| <= A and
// |jerk| <= J, continuous; with both accelerations zero it is append_ramp's.
TEST(JerkProfile, AccelerationRampEndsExactlyWithinLimits) {
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> U(-1, 1);
  const double A = 15, J = 7500;
  int plateaus = 0;
  for (int k = 0; k < 2000; ++k) {
    const double v1 = 2 * U(rng), v2 = 2 * U(rng), a = 0.9 * A * U(rng);
    const bool at_end = k % 2 == 0;  // the nonzero acceleration at the end, else at the start
    const double a1 = at_end ? 0 : a, a2 = at_end ? a : 0;
    std::vector<Piece> ps;
    const double te = append_ramp_acc(ps, 0.25, 0.1, v1, a1, v2, a2, A, J);
    ASSERT_FALSE(ps.empty());
    EXPECT_NEAR(ps.front().t0, 0.25, 1e-15);
    EXPECT_NEAR(ps.front().dq, v1, 1e-12);
    EXPECT_NEAR(ps.front().ddq, a1, 1e-12);
    for (size_t i = 0; i + 1 < ps.size(); ++i) {
      const JointState e = eval_piece(ps[i], ps[i].dt);
      EXPECT_NEAR(e.q, ps[i + 1].q, 1e-12);
      EXPECT_NEAR(e.dq, ps[i + 1].dq, 1e-10);
      EXPECT_NEAR(e.ddq, ps[i + 1].ddq, 1e-8);
      if (ps[i + 1].jerk == 0) ++plateaus;
    }
    const JointState e = eval_piece(ps.back(), ps.back().dt);
    EXPECT_NEAR(e.dq, v2, 1e-12);
    EXPECT_NEAR(e.ddq, a2, 1e-9);
    EXPECT_NEAR(ps.back().t0 + ps.back().dt, te, 1e-15);
    const PieceExtrema x = piece_extrema(ps);
    EXPECT_LE(x.ddq_abs, A * (1 + 1e-12));
    EXPECT_LE(x.jerk_abs, J);
    const RampSpan span = ramp_span(v1, a1, v2, a2, A, J);
    EXPECT_NEAR(span.duration, te - 0.25, 1e-15);
    EXPECT_NEAR(span.displacement, e.q - 0.1, 1e-12);
    // never faster than changing the acceleration alone, or the velocity at the limit A
    EXPECT_GE(te - 0.25, std::abs(a2 - a1) / J - 1e-15);
    EXPECT_GE(te - 0.25, std::abs(v2 - v1) / A - 1e-12);
  }
  EXPECT_GT(plateaus, 100);
  for (const double dv : {1e-3, 0.5, 3.0}) {  // zero accelerations: append_ramp's pieces
    std::vector<Piece> a, b;
    append_ramp(a, 0, 0, 0.2, 0.2 + dv, A, J);
    append_ramp_acc(b, 0, 0, 0.2, 0, 0.2 + dv, 0, A, J);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].dt, b[i].dt);
  }
}

// The approach family ending at a release acceleration: every member lands exactly on
// (d, vr, ar) with the durations it states.
TEST(JerkProfile, ApproachEndsAtTheReleaseAcceleration) {
  std::mt19937_64 rng(1222);
  std::uniform_real_distribution<double> U(-1, 1);
  const JointDynLimits lim{2.175, 15, 7500};
  int members = 0;
  for (int k = 0; k < 500; ++k) {
    const double d = 2 * U(rng), vr = 0.9 * lim.v * U(rng), ar = 0.5 * lim.a * U(rng);
    const auto cands = approach_candidates(d, vr, lim, ar);
    ASSERT_FALSE(cands.empty()) << d << " " << vr << " " << ar;
    for (const ApproachShape& c : cands) {
      std::vector<Piece> ps;
      const double te = append_approach(ps, 0, 0.3, vr, c, lim, ar);
      const JointState e = eval_piece(ps.back(), ps.back().dt);
      EXPECT_NEAR(te, c.duration, 1e-12);
      EXPECT_NEAR(e.q, 0.3 + d, 1e-9) << d << " " << vr << " " << ar;
      EXPECT_NEAR(e.dq, vr, 1e-12);
      EXPECT_NEAR(e.ddq, ar, 1e-9);
      EXPECT_LE(piece_extrema(ps).jerk_abs, lim.j);
      ++members;
    }
  }
  EXPECT_GE(members, 500);
}

TEST(JerkProfile, LowerBoundIsBelowEveryCandidateAndReachesTarget) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int k = 0; k < 500; ++k) {
    const double d = 3 * U(rng), vr = 2 * U(rng);
    const JointDynLimits lim{2.175, 10, 5000};
    const auto c = approach_candidates(d, vr, lim);
    ASSERT_FALSE(c.empty());
    const double lb = approach_lower_bound(d, vr, lim.v, lim.a);
    EXPECT_GE(c.front().duration, lb - 1e-12);
    // the jerk phases cost a few A/J; short moves near a ramp's own displacement cost most
    EXPECT_LE(c.front().duration, lb + 10 * lim.a / lim.j) << d << " " << vr;
    std::vector<Piece> ps;
    const double te = append_approach(ps, 0, 0.2, vr, c.front(), lim);
    EXPECT_NEAR(te, c.front().duration, 1e-12);
    const JointState e = eval_piece(ps.back(), ps.back().dt);
    EXPECT_NEAR(e.q, 0.2 + d, 1e-9);
    EXPECT_NEAR(e.dq, vr, 1e-12);
  }
}

// The closed-form lower bound against the family's own root search with an infinite jerk
// limit (the same motions with instant ramps).
TEST(JerkProfile, LowerBoundIsTheFamilyWithInstantRamps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 20000; ++k) {
    const double s = 0.05 + U(rng), v = 2.175 * s, a = 15 * s * s;
    const double d = (2 * U(rng) - 1) * (k % 3 == 0 ? 0.05 : 5);
    double vr = (2 * U(rng) - 1) * v;
    if (k % 50 == 0) vr = 0;                                          // kinks at 0 and vr coincide
    const double dd = k % 37 == 0 ? vr * std::abs(vr) / (2 * a) : d;  // h flat and zero between them
    const auto c = approach_candidates(dd, vr, {v, a, inf});
    ASSERT_FALSE(c.empty());
    const double lb = approach_lower_bound(dd, vr, v, a);
    if (dd != d) {  // one ramp straight to vr covers d: |vr| / A exactly; the root search lands near it
      EXPECT_NEAR(lb, std::abs(vr) / a, 1e-12 * (1 + std::abs(vr) / a));
      EXPECT_NEAR(c.front().duration, lb, 1e-7 * lb);
    } else {
      EXPECT_NEAR(lb, c.front().duration, 1e-9 * c.front().duration) << dd << " " << vr << " " << v << " " << a;
    }
  }
}

// The fastest member of the approach family against a dense independent scan of the family's
// displacement equation (100,000 samples of the peak velocity, no-cruise members, plus the
// cruise members), on random limits scaled as the Cartesian slow-down scales them. Near
// vc = vr the equation has a cusp with a root on each side, a few thousandths apart: a plain
// 64-cell scan missed that pair in 0.2 % of such cases and chose an approach up to 24 % longer
// (the first case below).
TEST(JerkProfile, CandidatesHoldTheFastestMember) {
  struct Case {
    double d, vr;
    JointDynLimits lim;
  };
  std::vector<Case> cases{{4.27419155, 1.53878194, {1.68139, 0.308991, 0.981838}},
                          {0.0440788494, 0.783135723, {1.95106, 7.45896, 2176.29}},
                          {-0.0371512703, -0.219081181, {2.06717, 5.38912, 8.07576}}};
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(0, 1);
  for (int k = 0; k < 300; ++k) {
    const double s = 0.05 + U(rng);
    const JointDynLimits lim{2.175 * s, 15 * s * s, 7500 * s * s * s};
    cases.push_back({(2 * U(rng) - 1) * (k % 3 == 0 ? 0.05 : 5), (2 * U(rng) - 1) * lim.v, lim});
  }
  for (const Case& c : cases) {
    const auto disp = [&](double v1, double v2) { return (v1 + v2) / 2 * ramp_time(v2 - v1, c.lim.a, c.lim.j); };
    const auto h = [&](double vc) { return c.d - disp(0, vc) - disp(vc, c.vr); };
    const auto dur = [&](double vc, double tc) {
      return ramp_time(vc, c.lim.a, c.lim.j) + tc + ramp_time(c.vr - vc, c.lim.a, c.lim.j);
    };
    double best = std::numeric_limits<double>::infinity();
    for (const double vc : {c.lim.v, -c.lim.v})
      if (h(vc) / vc >= 0) best = std::min(best, dur(vc, h(vc) / vc));
    constexpr int kN = 100000;
    double v0 = -c.lim.v, h0 = h(v0);
    for (int i = 1; i <= kN; ++i) {
      const double v1 = -c.lim.v + 2 * c.lim.v * i / kN, h1 = h(v1);
      if ((h0 < 0) != (h1 < 0) || h1 == 0) {  // bisection to the root of this bracket
        double lo = v0, hi = v1;
        for (int it = 0; it < 100; ++it) {
          const double mid = (lo + hi) / 2;
          ((h(mid) < 0) == (h0 < 0) ? lo : hi) = mid;
        }
        best = std::min(best, dur((lo + hi) / 2, 0));
      }
      v0 = v1, h0 = h1;
    }
    const auto got = approach_candidates(c.d, c.vr, c.lim);
    ASSERT_FALSE(got.empty());
    EXPECT_NEAR(got.front().duration, best, 1e-9 * best) << c.d << " " << c.vr << " " << c.lim.v;
  }
}

TEST(Trajectory, RandomReleasesJointLimitsOnly) {
  PlanOptions o;
  o.cartesian = false;
  const Planner planner(arm().chain, arm().lim, o);
  int planned = 0, infeasible = 0, proportional = 0;
  double worst_gap = 0;
  PlanOptions fastest_stop = o;
  fastest_stop.proportional_brake = false;
  const Planner per_joint(arm().chain, arm().lim, fastest_stop);
  std::vector<double> brake_ratio;
  for (const Release& r : random_releases(60, 20261216)) {
    ThrowTrajectory tr;
    try {
      tr = planner.plan(ready(), r.q, r.dq);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Exit::no_solution) << e.what();
      ++infeasible;
      continue;
    }
    ++planned;
    check_joint_limits(tr, ready(), r);
    EXPECT_GE(tr.approach(), tr.approach_bound - 1e-12);
    EXPECT_LE(tr.approach(), 1.05 * tr.approach_bound);
    EXPECT_EQ(tr.scale_approach, 1);
    worst_gap = std::max(worst_gap, tr.approach() / tr.approach_bound - 1);
    if (tr.brake_proportional) {
      ++proportional;
      const ThrowTrajectory fast = per_joint.plan(ready(), r.q, r.dq);
      check_joint_limits(fast, ready(), r);
      EXPECT_FALSE(fast.brake_proportional);
      EXPECT_LE(fast.braking(), tr.braking() + 1e-12);
      brake_ratio.push_back(tr.braking() / fast.braking());
      EXPECT_LE(tr.braking(), 1.05 * fast.braking());
    }
  }
  EXPECT_GE(planned, 40) << infeasible << " infeasible";
  std::printf("joint-only: %d planned, %d infeasible, worst approach gap to the bound %.3f %%\n", planned,
              infeasible, 100 * worst_gap);
  std::sort(brake_ratio.begin(), brake_ratio.end());
  if (!brake_ratio.empty())
    std::printf("proportional braking in %d; its duration / the per-joint fastest stop: median %.3f, max %.3f\n",
                proportional, brake_ratio[brake_ratio.size() / 2], brake_ratio.back());
}

// Release states with a release acceleration (up to 40 % of each joint's limit): the trajectory
// passes through (q, dq, ddq) exactly at the release and holds every joint limit, with the
// proportional braking and with each joint's fastest stop.
TEST(Trajectory, RandomReleasesWithReleaseAcceleration) {
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> U(-1, 1);
  PlanOptions o;
  o.cartesian = false;
  PlanOptions per_joint_o = o;
  per_joint_o.proportional_brake = false;
  const Planner planner(arm().chain, arm().lim, o), per_joint(arm().chain, arm().lim, per_joint_o);
  int planned = 0, proportional = 0;
  for (Release r : random_releases(60, 777)) {
    for (int i = 0; i < 7; ++i) r.ddq[i] = 0.4 * arm().lim.ddq_max[i] * U(rng);
    for (const Planner* p : {&planner, &per_joint}) {
      ThrowTrajectory tr;
      try {
        tr = p->plan(ready(), r.q, r.dq, r.ddq);
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), Exit::no_solution) << e.what();
        continue;
      }
      ++planned;
      proportional += tr.brake_proportional;
      check_joint_limits(tr, ready(), r);
      EXPECT_GE(tr.approach(), tr.approach_bound - 1e-12);
    }
  }
  EXPECT_GE(planned, 60);
  EXPECT_GE(proportional, 20);
  std::printf("with a release acceleration: %d planned, %d with proportional braking\n", planned, proportional);
  // a release acceleration at the joint's limit is refused
  Release r = random_releases(1, 5).front();
  r.ddq[2] = arm().lim.ddq_max[2];
  EXPECT_THROW(planner.plan(ready(), r.q, r.dq, r.ddq), ValueError);
}

// The chosen release acceleration, checked by KDL (not the planner's chain): the tip's
// acceleration d/dt (J(q) dq) by central differences along q + dq t + ddq t^2 / 2 is within the
// Cartesian limit and does not point along the release velocity; each joint within its share of
// its limit; zero whenever q̈ = 0 already holds.
TEST(ReleaseAcceleration, MeetsTheLimitsAndTheReleaseCondition) {
  const TipMotionModel tip(arm().chain);
  Kinematics kin(arm().robot);
  const ArmLimits& L = arm().lim;
  int kept = 0, fixed = 0, limits_fixed = 0, failed = 0;
  std::vector<Release> states = random_releases(400, 31);
  for (Release& r : states)
    if (&r - states.data() >= 200) r.dq *= 1.4;  // up to 98 % of the speed limits: J̇ q̇ over the limit
  for (const Release& r : states) {
    const ReleaseAcceleration ra = choose_release_acceleration(tip, L, r.q, r.dq);
    if (!ra.ok()) {
      ++failed;
      EXPECT_NE(ra.failure.find("no release joint acceleration"), std::string::npos);
      EXPECT_EQ(ra.failure.find(','), std::string::npos);
      continue;
    }
    const auto twist = [&](double t) {
      const Eigen::VectorXd q = r.q + r.dq * t + ra.ddq * (t * t / 2), dq = r.dq + ra.ddq * t;
      Eigen::Isometry3d pose;
      Eigen::Matrix<double, 6, 1> tw;
      kin.pose_and_twist(q, dq, pose, tw);
      return tw;
    };
    const double h = 1e-5;
    const Eigen::Matrix<double, 6, 1> rate = (twist(h) - twist(-h)) / (2 * h);
    const Eigen::Vector3d v = twist(0).head<3>(), a = rate.head<3>();
    EXPECT_LE(a.norm(), L.cart_a * (1 + 1e-6));
    EXPECT_LE(rate.tail<3>().norm(), L.rot_a * (1 + 1e-6));
    EXPECT_LE(a.dot(v.normalized()), 1e-6);
    EXPECT_NEAR((a - ra.a).norm(), 0, 1e-5);
    for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(ra.ddq[i]), kReleaseJointShare * L.ddq_max[i] * (1 + 1e-12));
    if (ra.ddq.isZero()) {
      ++kept;
    } else {
      ++fixed;
      limits_fixed += ra.limits_fix;
    }
  }
  std::printf("release acceleration: %d kept zero, %d chosen (%d for a Cartesian limit), %d none\n", kept, fixed,
              limits_fixed, failed);
  EXPECT_GT(kept, 0);
  EXPECT_GT(fixed, 20);
  EXPECT_GT(limits_fixed, 0);
}

TEST(Trajectory, RandomReleasesCartesianLimits) {
  const Planner planner(arm().chain, arm().lim, PlanOptions{});
  Kinematics kin(arm().robot);
  const ArmLimits& L = arm().lim;
  int planned = 0, slowed = 0;
  std::vector<double> scales;
  double worst_a = 0, worst_dw = 0, worst_j = 0, worst_ddw = 0;  // controller view / limit
  int pushing = 0;  // release states whose centripetal term pushes along v at release (reported)
  double push_max = 0, push_time = 0;
  for (const Release& r0 : random_releases(40, 77)) {
    Release r = r0;
    r.dq *= 0.5;  // keep most release speeds under 1.7 m/s
    ThrowTrajectory tr;
    try {
      tr = planner.plan(ready(), r.q, r.dq);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), Exit::no_solution) << e.what();
      continue;
    }
    ++planned;
    if (tr.scale_approach < 1 || tr.scale_brake < 1) ++slowed;
    scales.push_back(tr.scale_approach);
    if (tr.release_push > 0) {
      ++pushing;
      push_max = std::max(push_max, tr.release_push);
      push_time = std::max(push_time, tr.release_push_time);
    }
    if (planned <= 3)
      std::printf("  scale %.3f/%.3f peaks v %.3f a %.3f j %.1f w %.3f dw %.3f ddw %.1f\n", tr.scale_approach,
                  tr.scale_brake, tr.peaks.v, tr.peaks.a, tr.peaks.j, tr.peaks.w, tr.peaks.dw, tr.peaks.ddw);
    check_joint_limits(tr, ready(), r);
    EXPECT_GE(tr.approach(), tr.approach_bound - 1e-12);
    EXPECT_LE(tr.peaks.worst_ratio, 1.0);
    // tip speed through KDL's FK, finite differences at 0.2 ms (the planner samples at 0.25 ms)
    const double h = 2e-4;
    Eigen::Vector3d prev = kin.position(tr.at(0).q);
    for (double t = h; t <= tr.t_end; t += h) {
      const Eigen::Vector3d x = kin.position(tr.at(t).q);
      ASSERT_LE((x - prev).norm() / h, L.cart_v * (1 + 1e-3)) << t;
      prev = x;
    }
    // the controller's view: poses at 1 kHz through KDL, velocity, acceleration and jerk as
    // backward differences (translation and rotation); 1 % tolerance for the sampled bound
    const double H = 1e-3;
    std::vector<Eigen::Matrix<double, 6, 1>> vel;
    Eigen::Isometry3d last = kin.pose(tr.at(0).q);
    for (double t = H; t <= tr.t_end + H; t += H) {
      const Eigen::Isometry3d x = kin.pose(tr.at(t).q);
      Eigen::Matrix<double, 6, 1> tw;
      tw.head<3>() = (x.translation() - last.translation()) / H;
      const Eigen::AngleAxisd d(last.linear().transpose() * x.linear());
      tw.tail<3>() = d.angle() / H * d.axis();
      vel.push_back(tw);
      last = x;
    }
    for (std::size_t k = 0; k < vel.size(); ++k) {
      ASSERT_LE(vel[k].head<3>().norm(), L.cart_v * 1.01) << k;
      ASSERT_LE(vel[k].tail<3>().norm(), L.rot_v * 1.01) << k;
      if (k >= 1) {
        const Eigen::Matrix<double, 6, 1> a = (vel[k] - vel[k - 1]) / H;
        worst_a = std::max(worst_a, a.head<3>().norm() / L.cart_a);
        worst_dw = std::max(worst_dw, a.tail<3>().norm() / L.rot_a);
      }
      if (k >= 2) {
        const Eigen::Matrix<double, 6, 1> j = (vel[k] - 2 * vel[k - 1] + vel[k - 2]) / (H * H);
        worst_j = std::max(worst_j, j.head<3>().norm() / L.cart_j);
        worst_ddw = std::max(worst_ddw, j.tail<3>().norm() / L.rot_j);
      }
    }
  }
  EXPECT_GE(planned, 20);
  std::printf("controller view (1 kHz FK differences) / limit: acceleration %.4f, rotation %.4f, jerk %.4f, "
              "rotation jerk %.4f\n", worst_a, worst_dw, worst_j, worst_ddw);
  EXPECT_LE(worst_j, 1.01);
  EXPECT_LE(worst_ddw, 1.01);
  EXPECT_LE(worst_a, 1.01);
  EXPECT_LE(worst_dw, 1.01);
  std::printf("release push > 0: %d of %d, at most %.3g m/s^2, for at most %.3g ms\n", pushing, planned, push_max,
              1e3 * push_time);
  std::printf("Cartesian: %d planned, %d time-scaled (median approach scale %.3f)\n", planned, slowed,
              scales.empty() ? 1.0 : (std::sort(scales.begin(), scales.end()), scales[scales.size() / 2]));
}

// motion_bounds against the pieces sampled densely: never below, and reached (exact maxima).
TEST(JerkProfile, MotionBoundsAreTheMaximaOverAnyInterval) {
  const Planner planner(arm().chain, arm().lim, PlanOptions{});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  int checked = 0;
  for (const Release& r : random_releases(10, 21)) {
    ThrowTrajectory tr;
    try {
      tr = planner.plan(ready(), r.q, r.dq * 0.5);
    } catch (const Error&) {
      continue;
    }
    for (int k = 0; k < 50; ++k) {
      const double ta = tr.t_end * U(rng), tb = std::min(tr.t_end + 0.01, ta + 0.2 * U(rng));
      for (int i = 0; i < tr.dof(); ++i) {
        std::size_t cur = static_cast<std::size_t>(k) % 3;  // any start of the cursor is valid
        const MotionBounds b = motion_bounds(tr.joints[i], ta, tb, cur);
        double v = 0, a = 0, tv[2] = {0, 0}, a_prev = 0;  // tv: the acceleration's variation on each half
        for (int m = 0; m <= 400; ++m) {
          const ArmState x = tr.at(ta + (tb - ta) * m / 400.0);
          v = std::max(v, std::abs(x.dq[i]));
          a = std::max(a, std::abs(x.ddq[i]));
          if (m > 0) tv[m <= 200 ? 0 : 1] += std::abs(x.ddq[i] - a_prev);
          a_prev = x.ddq[i];
        }
        ASSERT_LE(v, b.dq * (1 + 1e-12) + 1e-12);
        ASSERT_LE(a, b.ddq * (1 + 1e-12) + 1e-12);
        EXPECT_GE(v, b.dq * (1 - 1e-3) - 1e-9);  // dense sampling comes within 0.1 % of an exact maximum
        EXPECT_GE(a, b.ddq * (1 - 2e-2) - 1e-9);
        // a sampled variation is at most the exact one, and misses only the corners between samples
        const double corner = 2 * b.jerk * (tb - ta) / 400;
        for (int h = 0; h < 2; ++h) {
          ASSERT_LE(tv[h], b.ddq_variation[h] * (1 + 1e-9) + 1e-9);
          EXPECT_GE(tv[h], b.ddq_variation[h] - 4 * corner - 1e-9);
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

// The Cartesian proof: the exact tip motion sampled every 20 us (speed, acceleration; jerk by a
// central difference of the exact acceleration) never exceeds the proved bounds (tr.peaks) nor
// the limits, along whole trajectories planned with every limit.
TEST(Trajectory, ProvedCartesianBoundsHoldBetweenNodes) {
  const Planner planner(arm().chain, arm().lim, PlanOptions{});
  const TipMotionModel tip(arm().chain);
  const ArmLimits& L = arm().lim;
  int planned = 0;
  double closest = 0;  // largest sampled value / its limit: the proof is not far from the motion
  for (const Release& r0 : random_releases(12, 31)) {
    ThrowTrajectory tr;
    try {
      tr = planner.plan(ready(), r0.q, r0.dq * 0.5);
    } catch (const Error&) {
      continue;
    }
    ++planned;
    const auto motion = [&](double t) {
      const ArmState x = tr.at(t);
      return tip.at(x.q.data(), x.dq.data(), x.ddq.data());
    };
    const double h = 1e-7;
    for (double t = h; t < tr.t_end - h; t += 2e-5) {
      const TipMotion m = motion(t), mp = motion(t + h), mm = motion(t - h);
      const double v = m.v.norm(), w = m.w.norm(), a = m.a.norm(), dw = m.dw.norm();
      const double j = ((mp.a - mm.a) / (2 * h)).norm(), ddw = ((mp.dw - mm.dw) / (2 * h)).norm();
      const double tol = 1 + 1e-9;
      ASSERT_LE(v, tr.peaks.v * tol) << t;
      ASSERT_LE(w, tr.peaks.w * tol) << t;
      ASSERT_LE(a, tr.peaks.a * tol) << t;
      ASSERT_LE(dw, tr.peaks.dw * tol) << t;
      ASSERT_LE(j, tr.peaks.j * 1.001) << t;  // finite-difference error near jerk jumps
      ASSERT_LE(ddw, tr.peaks.ddw * 1.001) << t;
      ASSERT_LE(v, L.cart_v * tol);
      ASSERT_LE(w, L.rot_v * tol);
      ASSERT_LE(a, L.cart_a * tol);
      ASSERT_LE(dw, L.rot_a * tol);
      ASSERT_LE(j, L.cart_j * 1.001);
      ASSERT_LE(ddw, L.rot_j * 1.001);
      closest = std::max({closest, v / L.cart_v, w / L.rot_v, a / L.cart_a, dw / L.rot_a});
    }
  }
  EXPECT_GE(planned, 6);
  std::printf("largest sampled speed or acceleration / limit: %.4f over %d trajectories\n", closest, planned);
  EXPECT_GT(closest, 0.98);  // the time-scaling stops near a binding limit, not far below it
}

// The scale search steers on peak_near: every value it returns is attained (the exact motion at
// its instant gives it back; on a trajectory that passes the proof it never exceeds the proved
// bound) and is a local maximum to the search's 2 ms (an end of the phase aside). It need not be
// the phase's worst (a narrow peak between the first grid's points, or one of several peaks near
// the limit once scaled): the proof that ends the search then fails there and the steering goes
// on from the proof's worst instant.
TEST(Trajectory, PeakNearIsAnAttainedLocalPeak) {
  PlanOptions joint_only;
  joint_only.cartesian = false;
  const Planner scaled(arm().chain, arm().lim, PlanOptions{}), unscaled(arm().chain, arm().lim, joint_only);
  const TipMotionModel tip(arm().chain);
  const ArmLimits& L = arm().lim;
  int checked = 0;
  for (const Release& r0 : random_releases(24, 47)) {
    for (const Planner* planner : {&scaled, &unscaled}) {
      ThrowTrajectory tr;
      try {
        tr = planner->plan(ready(), r0.q, r0.dq * 0.5);
      } catch (const Error&) {
        continue;
      }
      ++checked;
      const auto ratio_at = [&](double t) {
        const ArmState x = tr.at(t);
        const TipMotion m = tip.twist_rate(x.q.data(), x.dq.data(), x.ddq.data());
        return std::max({m.v.norm() / L.cart_v, m.w.norm() / L.rot_v, m.a.norm() / L.cart_a, m.dw.norm() / L.rot_a});
      };
      const CartesianPeaks p = planner->peak_near(tr, 0, tr.t_release, -1, 0.03 * tr.t_release, false);
      EXPECT_NEAR(p.worst_ratio, ratio_at(p.t_worst), 1e-12 * p.worst_ratio);
      for (const double dt : {-2e-3, -1e-3, 1e-3, 2e-3}) {
        const double t = p.t_worst + dt;
        if (t >= 0 && t <= tr.t_release) {
          EXPECT_LE(ratio_at(t), p.worst_ratio * (1 + 1e-4)) << t;
        }
      }
      if (planner == &scaled) {
        const CartesianPeaks proved = planner->certified_peaks(tr, 0, tr.t_release);  // passes: upper bounds
        ASSERT_LE(proved.worst_ratio, kLimitRatioMax);
        EXPECT_LE(p.worst_ratio, proved.worst_ratio * (1 + 1e-12));
      }
    }
  }
  EXPECT_GE(checked, 24);
}

TEST(Trajectory, ReleaseDelayAndTimeGrid) {
  PlanOptions o;
  o.cartesian = false;
  o.release_delay = 0.03;
  o.time_grid = 1e-3;
  const Planner planner(arm().chain, arm().lim, o);
  const Release r = random_releases(1, 5).front();
  const ThrowTrajectory tr = planner.plan(ready(), r.q, r.dq * 0.3);
  EXPECT_NEAR(tr.t_release - tr.t_gripper, 0.03, 1e-12);
  const double k = tr.t_release / 1e-3;
  EXPECT_NEAR(k, std::round(k), 1e-9);
  EXPECT_GE(tr.t_start_pad, 0);
  EXPECT_LT(tr.t_start_pad, 1e-3 + 1e-12);
  // a delay longer than the approach: the arm waits at rest
  o.release_delay = 5;
  const ThrowTrajectory late = Planner(arm().chain, arm().lim, o).plan(ready(), r.q, r.dq * 0.3);
  EXPECT_NEAR(late.t_gripper, 0, 1e-9);
  EXPECT_NEAR(late.t_release, 5, 1e-9);
}

TEST(Trajectory, BadInputs) {
  PlanOptions o;
  o.cartesian = false;
  const Planner planner(arm().chain, arm().lim, o);
  const Release r = random_releases(1, 9).front();
  const auto expect = [&](Exit code, const std::string& part, const Eigen::VectorXd& s, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& dq) {
    try {
      planner.plan(s, q, dq);
      ADD_FAILURE() << "no error, want " << part;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  Eigen::VectorXd s = ready();
  s[3] = 0.1;
  expect(Exit::usage, "start joint position q4 = 0.1 rad is outside its limits", s, r.q, r.dq * 0.3);
  Eigen::VectorXd q = r.q;
  q[1] = 2.0;
  expect(Exit::usage, "release joint position q2 = 2 rad is outside", ready(), q, r.dq * 0.3);
  Eigen::VectorXd dq = r.dq * 0.3;
  dq[2] = 3.1;
  expect(Exit::usage, "release joint velocity dq3 = 3.1 rad/s exceeds its limit 2.175 rad/s", ready(), r.q, dq);
  // joint 1 close to its upper limit, moving up fast: braking needs ~0.135 rad
  q = r.q;
  q[0] = 2.85;
  dq = Eigen::VectorXd::Zero(7);
  dq[0] = 2.0;
  expect(Exit::no_solution, "no feasible stop: braking joint 1", ready(), q, dq);
  // too fast at the tip with the Cartesian limits on
  const Planner cart(arm().chain, arm().lim, PlanOptions{});
  dq = Eigen::VectorXd::Zero(7);
  dq[0] = 2.1;
  dq[1] = 2.1;
  q = ready();
  q[1] = 0.3;
  try {
    cart.plan(ready(), q, dq);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::no_solution);
    EXPECT_NE(std::string(e.what()).find("release tip "), std::string::npos) << e.what();
  }
}

TEST(TrajectoryFile, RoundTrip) {
  PlanOptions o;
  o.cartesian = false;
  const Planner planner(arm().chain, arm().lim, o);
  std::vector<TrajectoryRecord> recs;
  long row = 0;
  for (const Release& r : random_releases(6, 11)) {
    ++row;
    try {
      TrajectoryRecord rec;
      rec.row = row;
      rec.start = ready();
      rec.q_r = r.q;
      rec.dq_r = r.dq * 0.4;
      if (row % 2 == 0) rec.ddq_r = 0.2 * arm().lim.ddq_max.cwiseProduct(Eigen::VectorXd::LinSpaced(7, -1, 1));
      rec.tr = rec.ddq_r.size() ? planner.plan(rec.start, rec.q_r, rec.dq_r, rec.ddq_r)
                                : planner.plan(rec.start, rec.q_r, rec.dq_r);
      recs.push_back(rec);
    } catch (const Error&) {
    }
  }
  ASSERT_GE(recs.size(), 3u);
  TrajectoryMeta m;
  m.robot = "panda.urdf";
  m.robot_sha256 = std::string(64, 'a');  // the schema checks the form of a SHA-256 digest
  m.limits = "panda.limits";
  m.limits_sha256 = std::string(64, 'c');
  m.base = "panda_link0";
  m.tip = "panda_grasptarget";
  m.command = "test";
  const std::string path = testing::TempDir() + "traj_roundtrip.tkb";
  make_trajectory_writer(recs, m).write(path);
  const TrajectoryFile f = read_trajectory_file(path);
  ASSERT_EQ(f.records.size(), recs.size());
  EXPECT_EQ(f.meta.robot_sha256, std::string(64, 'a'));
  EXPECT_EQ(f.meta.tip, "panda_grasptarget");
  for (std::size_t k = 0; k < recs.size(); ++k) {
    EXPECT_EQ(f.records[k].row, recs[k].row);
    EXPECT_EQ(f.records[k].tr.t_release, recs[k].tr.t_release);
    EXPECT_EQ((f.records[k].dq_r - recs[k].dq_r).norm(), 0);
    // the release acceleration: as written, zero where none was given
    const Eigen::VectorXd want = recs[k].ddq_r.size() ? recs[k].ddq_r : Eigen::VectorXd::Zero(7);
    EXPECT_EQ((f.records[k].ddq_r - want).norm(), 0);
    EXPECT_NEAR((f.records[k].tr.at(f.records[k].tr.t_release).ddq - want).norm(), 0, 1e-9);
    for (double t = 0; t < recs[k].tr.t_end; t += 0.01)
      EXPECT_EQ((f.records[k].tr.at(t).q - recs[k].tr.at(t).q).norm(), 0);
  }
  std::remove(path.c_str());
  // a file of another kind is refused
  tkb::Writer w("BRT");
  w.write(path);
  EXPECT_THROW(read_trajectory_file(path), Error);
  std::remove(path.c_str());
}

// End to end: the release state read back from the sampled CSV (the `release` sample), through
// KDL's FK and Jacobian, flown ballistically (gravity only) to a floor at z = -2 m (below every
// reachable tip point), lands within 1 mm
// of where the planned release state lands.
TEST(Trajectory, CsvReleaseSampleLandsOnTarget) {
  const Planner planner(arm().chain, arm().lim, [] {
    PlanOptions o;
    o.time_grid = 1e-3;
    o.release_delay = 0.02;
    return o;
  }());
  Kinematics kin(arm().robot);
  const auto land = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& dq) {
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
    kin.jacobian(q, J);
    const Eigen::Vector3d p = kin.position(q), v = J.topRows<3>() * dq;
    const double g = 9.81, h = p.z() + 2, t = (v.z() + std::sqrt(v.z() * v.z() + 2 * g * h)) / g;  // z(t) = -2
    return Eigen::Vector3d(p.x() + v.x() * t, p.y() + v.y() * t, -2);
  };
  std::vector<TrajectoryRecord> recs;
  long row = 0;
  for (const Release& r0 : random_releases(12, 31)) {
    TrajectoryRecord rec;
    rec.row = row++;
    rec.start = ready();
    rec.q_r = r0.q;
    rec.dq_r = r0.dq * 0.5;
    try {
      rec.tr = planner.plan(rec.start, rec.q_r, rec.dq_r);
    } catch (const Error&) {
      continue;
    }
    rec.target = land(rec.q_r, rec.dq_r);
    recs.push_back(rec);
  }
  ASSERT_GE(recs.size(), 4u);
  const std::string path = testing::TempDir() + "traj_e2e.csv";
  write_trajectory_csv(path, recs, 1000);
  std::FILE* f = std::fopen(path.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[4096];
  ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);  // header
  std::size_t found = 0;
  while (std::fgets(line, sizeof line, f)) {
    const std::string s(line);
    if (s.find(",release") == std::string::npos) continue;
    std::vector<double> v;
    const char* p = line;
    for (int k = 0; k < 23; ++k) {
      char* end = nullptr;
      v.push_back(std::strtod(p, &end));
      p = end + 1;
    }
    const long throw_row = static_cast<long>(v[0]);
    const TrajectoryRecord* rec = nullptr;
    for (const auto& r : recs)
      if (r.row == throw_row) rec = &r;
    ASSERT_NE(rec, nullptr);
    EXPECT_NEAR(v[1], rec->tr.t_release, 1e-6);
    EXPECT_NEAR(v[1] * 1000, std::round(v[1] * 1000), 1e-6);  // on the 1 kHz grid
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(&v[2], 7), dq = Eigen::Map<const Eigen::VectorXd>(&v[9], 7);
    EXPECT_LE((q - rec->q_r).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((dq - rec->dq_r).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((land(q, dq) - rec->target).norm(), 1e-3);
    ++found;
  }
  std::fclose(f);
  std::remove(path.c_str());
  EXPECT_EQ(found, recs.size());
}

// Five verified throws of the shipped Panda (hedgehog-query's
// release states, q1..q7 and dq1..dq7): once refused (an approach ending at rest exactly on a
// position limit failed on rounding; a joint whose Cartesian slow-down left too little room to
// turn around or to stop made the whole plan fail). Every one is planned, with and without the
// Cartesian limits, within every joint limit.
TEST(Trajectory, ReproducerReleaseStatesArePlanned) {
  const double Q[5][7] = {
      {2.4313681563446572, -1.4628, -1.6973, -1.2718000000000003, -0.19730000000000025, 3.2825, -1.0070678130659287},
      {0.8136363967583532, 0.6372, -0.19730000000000025, -1.2718000000000003, -1.6973, 1.7825, -0.56345127570978404},
      {2.131346419435459, -0.8628, -2.8973, -1.2718000000000003, -0.19730000000000025, 3.2825, -0.073540088661624925},
      {2.8049543117727165, -1.4628, -1.6973, -1.2718000000000003, -0.19730000000000025, 3.2825, -0.92980246060528016},
      {-0.68499188371385067, -1.7628, -1.3973, -1.2718000000000003, 1.9027, 2.0825, 1.5292205031740767}};
  const double DQ[5][7] = {
      {1.9367121729789232, 0.37146355166526746, 1.9367121729789232, 1.9230838444800207, 2.3240546075747086,
       -1.4129705454994252, -1.7537595287714351},
      {-2.1540424595119938, 0.80326322910817738, -0.50943815767843814, 2.1540424595119938, -2.5848509514143925,
       2.5848509514143925, 0},
      {1.5072635540211563, -0.51317341273380346, -0.0, 1.6503754264820416, 1.9804505117784501, 0.92605557710653108,
       -1.8936344401041214},
      {1.6283917508247834, 0.57743971676423933, 1.6283917508247834, 1.6283917508247834, 1.9540701009897405,
       -1.1524230411930192, -1.9540701009897405},
      {0.059287488920739373, -0.0, 2.1181141667872185, 2.1181141667872181, 0.56093664745510885, 1.3764996400445102,
       0.19704861392532447}};
  PlanOptions joint_only;
  joint_only.cartesian = false;
  const Planner cart(arm().chain, arm().lim, PlanOptions{}), joints(arm().chain, arm().lim, joint_only);
  for (int k = 0; k < 5; ++k) {
    const Release r{Eigen::Map<const Eigen::VectorXd>(Q[k], 7), Eigen::Map<const Eigen::VectorXd>(DQ[k], 7)};
    for (const Planner* p : {&joints, &cart}) {
      ThrowTrajectory tr;
      try {
        tr = p->plan(ready(), r.q, r.dq);
      } catch (const Error& e) {
        ADD_FAILURE() << "row " << k << ": " << e.what();
        continue;
      }
      SCOPED_TRACE("row " + std::to_string(k));
      check_joint_limits(tr, ready(), r);
      EXPECT_GE(tr.approach(), tr.approach_bound - 1e-12);
      if (p == &cart) {
        EXPECT_LE(tr.peaks.worst_ratio, 1.0);
      }
      std::printf("  row %d %s: approach %.4f s (bound %.4f s, gap %.1f %%), braking %.4f s, scale %.3f/%.3f\n", k,
                  p == &cart ? "cartesian " : "joint-only", tr.approach(), tr.approach_bound,
                  100 * (tr.approach() / tr.approach_bound - 1), tr.braking(), tr.scale_approach, tr.scale_brake);
    }
  }
}

// Seeded release states within 0.05 rad of a position limit (one or more joints, velocities
// pointing both ways): what is planned keeps every joint limit; what is refused is no_solution.
TEST(Trajectory, ReleasesNearPositionLimits) {
  const ArmLimits& L = arm().lim;
  std::mt19937_64 rng(424242);
  std::uniform_real_distribution<double> U(0, 1);
  PlanOptions joint_only;
  joint_only.cartesian = false;
  const Planner cart(arm().chain, arm().lim, PlanOptions{}), joints(arm().chain, arm().lim, joint_only);
  int planned[2] = {0, 0}, refused[2] = {0, 0};
  for (int k = 0; k < 40; ++k) {
    Release r = random_releases(1, 1000 + k).front();
    r.dq *= 0.5;
    for (int i = 0; i < 7; ++i) {
      if (U(rng) < 0.4) {
        const bool upper = U(rng) < 0.5;
        r.q[i] = upper ? L.q_max[i] - 0.05 * U(rng) : L.q_min[i] + 0.05 * U(rng);
        if (U(rng) < 0.2) r.q[i] = upper ? L.q_max[i] : L.q_min[i];  // exactly on it
        // pointing away from the limit at up to 80 % of the speed limit, or towards it no faster
        // than a stop in the room left allows (else the throw is infeasible, not a test of shapes)
        const double room = upper ? L.q_max[i] - r.q[i] : r.q[i] - L.q_min[i];
        const double towards = std::min(L.dq_max[i], 0.9 * std::sqrt(2 * L.ddq_max[i] * 0.25 * 0.25 * room));
        const double v = U(rng) < 0.5 ? L.dq_max[i] * 0.8 * U(rng) : -towards * U(rng);  // + = away
        r.dq[i] = upper ? -v : v;
        if (U(rng) < 0.25) r.dq[i] = 0;
      }
    }
    for (int m = 0; m < 2; ++m) {
      const Planner& p = m ? cart : joints;
      try {
        const ThrowTrajectory tr = p.plan(ready(), r.q, r.dq);
        ++planned[m];
        SCOPED_TRACE("release " + std::to_string(k));
        check_joint_limits(tr, ready(), r);
        EXPECT_GE(tr.approach(), tr.approach_bound - 1e-12);
        if (m) {
          EXPECT_LE(tr.peaks.worst_ratio, 1.0);
        }
      } catch (const Error& e) {
        EXPECT_EQ(e.code(), Exit::no_solution) << e.what();
        // a joint-only refusal must be a true one: some joint has less room behind its release
        // (to reach dq from rest) or ahead of it (to stop) than v^2/(2A) + |v|A/(2J), 10 % slack
        bool necessary = false;
        for (int i = 0; i < 7; ++i) {
          const double v = r.dq[i], need = v * v / (2 * L.ddq_max[i]) + std::abs(v) * L.ddq_max[i] / (2 * L.dddq_max[i]);
          const double behind = v > 0 ? r.q[i] - L.q_min[i] : L.q_max[i] - r.q[i];
          const double ahead = v > 0 ? L.q_max[i] - r.q[i] : r.q[i] - L.q_min[i];
          if (v != 0 && std::min(behind, ahead) < 1.1 * need) necessary = true;
        }
        if (!m) {
          EXPECT_TRUE(necessary) << e.what();
        }
        if (refused[0] + refused[1] < 6) std::printf("  refused (%s): %s\n", m ? "Cartesian" : "joint-only", e.what());
        ++refused[m];
      }
    }
  }
  std::printf("near the position limits: joint-only %d planned / %d refused, Cartesian %d / %d\n", planned[0],
              refused[0], planned[1], refused[1]);
  EXPECT_GE(planned[0], 10);
}

TEST(HandRoll, TurnsOnlyTheLastJointAndPutsTheDriftBetweenTheFingers) {
  const Planner planner(arm().chain, arm().lim, [] {
    PlanOptions o;
    o.time_grid = 1e-3;
    return o;
  }());
  Kinematics kin(arm().robot);  // KDL: a path independent of RevoluteChain
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  int turned = 0;
  for (const Release& r0 : random_releases(24, 77)) {
    const Eigen::VectorXd dq = r0.dq * 0.5;
    RolledPlan p;
    try {
      p = plan_rolled(planner, arm().chain, ready(), r0.q, dq, kStandardGravity);
    } catch (const Error&) {
      continue;  // infeasible release state
    }
    ASSERT_NE(p.roll, Roll::not_applicable) << "the Panda's tip lies on joint 7's axis";
    if (p.roll != Roll::turned) continue;
    ++turned;
    // only joint 7 moved, within its limits; the tip's release position and velocity unchanged
    for (int i = 0; i < 6; ++i) EXPECT_EQ(p.q_r(i), r0.q(i));
    EXPECT_NEAR(p.q_r(6) - r0.q(6), p.turn, 1e-15);
    EXPECT_LE(std::fabs(p.turn), M_PI);
    EXPECT_GE(p.q_r(6), arm().lim.q_min(6));
    EXPECT_LE(p.q_r(6), arm().lim.q_max(6));
    kin.jacobian(r0.q, J);
    const Eigen::Vector3d p0 = kin.position(r0.q), v0 = J.topRows<3>() * dq;
    kin.jacobian(p.q_r, J);
    EXPECT_LT((kin.position(p.q_r) - p0).norm(), 1e-12);
    EXPECT_LT((J.topRows<3>() * dq - v0).norm(), 1e-12);
    // the trajectory reaches the turned release state
    const ArmState at = p.tr.at(p.tr.t_release);
    EXPECT_LT((at.q - p.q_r).norm(), 1e-9);
    EXPECT_LT((at.dq - dq).norm(), 1e-9);
    // where the freed ball has drifted 2 cm from the braking tip, the drift has no component
    // along the fingers' axis (the tip frame's y), measured on the rolled trajectory
    bool found = false;
    for (double s = 1e-3; s <= kRollHorizon + 1e-12 && !found; s += 1e-3) {
      const Eigen::Isometry3d hand = kin.pose(p.tr.at(p.tr.t_release + s).q);
      const Eigen::Vector3d drift = p0 + v0 * s + 0.5 * Eigen::Vector3d(0, 0, -kStandardGravity) * s * s - hand.translation();
      if (drift.norm() < kRollClearance) continue;
      found = true;
      EXPECT_LT(std::fabs((hand.linear().transpose() * drift).y()), 1e-9) << "drift " << drift.transpose();
    }
    EXPECT_TRUE(found);
  }
  EXPECT_GE(turned, 5) << "too few rolled throws to test";
}

TEST(HandRoll, TurnWithinLimitsPrefersTheSmallest) {
  EXPECT_DOUBLE_EQ(*roll_within(0, 0.3, -2.9, 2.9), 0.3);
  EXPECT_DOUBLE_EQ(*roll_within(2.8, 0.3, -2.9, 2.9), 0.3 - M_PI);  // +0.3 leaves the range
  EXPECT_DOUBLE_EQ(*roll_within(-2.8, -1.4, -2.9, 2.9), -1.4 + M_PI);
  EXPECT_FALSE(roll_within(0, 1.0, -0.5, 0.5).has_value());
}
