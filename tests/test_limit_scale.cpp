// Derating (--limit-scale, throwkit/robot/limit_scale.hpp): the scale's text form, the limits it
// scales, and the planner on the scaled limits: every piece's extrema and the proved Cartesian
// peaks within scale x limit, and scale 1 giving the very trajectories of the unscaled limits.
#include "throwkit/robot/limit_scale.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "panda_ready.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/core/limit_slack.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

using namespace throwkit;
namespace tj = throwkit::trajectory;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;

const RobotSetup& panda() {
  static const RobotSetup rs =
      load_robot_with_profile(kShare + "/robots/panda.urdf", kShare + "/robots/panda.limits", "", "");
  return rs;
}

TEST(LimitScale, ParsesOneFactorOrKinds) {
  const LimitScale one = parse_limit_scale("0.8");
  EXPECT_TRUE(one == (LimitScale{0.8, 0.8, 0.8, 1}));
  EXPECT_EQ(one.text(), "0.8");
  const LimitScale k = parse_limit_scale("acceleration=0.5,jerk=0.25");
  EXPECT_TRUE(k == (LimitScale{1, 0.5, 0.25, 1}));
  EXPECT_EQ(k.text(), "velocity=1,acceleration=0.5,jerk=0.25,cartesian=1");
  EXPECT_TRUE(parse_limit_scale(k.text()) == k);
  EXPECT_EQ(parse_limit_scale("cartesian=0.5").cartesian, 0.5);
  EXPECT_TRUE(parse_limit_scale("1").unit());
  EXPECT_TRUE(LimitScale{}.unit());
  EXPECT_EQ(LimitScale{}.text(), "1");
}

TEST(LimitScale, RefusesBadValues) {
  for (const char* bad : {"0", "-0.5", "1.5", "nan", "inf", "", "x", "0.5x", "speed=0.5", "velocity=0",
                          "velocity=0.5,velocity=0.6", "velocity", "velocity=0.5,", "jerk=2"}) {
    try {
      parse_limit_scale(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ValueError& e) {
      EXPECT_EQ(e.field(), "limit_scale") << bad;
      EXPECT_EQ(e.code(), Exit::usage) << bad;
    }
  }
}

TEST(LimitScale, ScalesEveryKindAndCartesianOnTop) {
  const RobotSetup& rs = panda();
  const RobotSetup s = scale_limits(rs, parse_limit_scale("velocity=0.5,acceleration=0.25,jerk=0.125,cartesian=0.5"));
  for (int i = 0; i < rs.robot.dof(); ++i) {
    EXPECT_EQ(s.robot.limits().dq_max[i], 0.5 * rs.robot.limits().dq_max[i]);
    EXPECT_EQ(s.robot.limits().q_min[i], rs.robot.limits().q_min[i]);  // positions are not scaled
    EXPECT_EQ(s.robot.limits().q_max[i], rs.robot.limits().q_max[i]);
    EXPECT_EQ(s.profile.ddq_max[i], 0.25 * rs.profile.ddq_max[i]);
    EXPECT_EQ(s.profile.dddq_max[i], 0.125 * rs.profile.dddq_max[i]);
  }
  EXPECT_EQ(s.profile.cart_speed_max, 0.25 * rs.profile.cart_speed_max);
  EXPECT_EQ(s.profile.cart_rot_speed_max, 0.25 * rs.profile.cart_rot_speed_max);
  EXPECT_EQ(s.profile.cart_accel_max, 0.125 * rs.profile.cart_accel_max);
  EXPECT_EQ(s.profile.cart_rot_accel_max, 0.125 * rs.profile.cart_rot_accel_max);
  EXPECT_EQ(s.profile.cart_jerk_max, 0.0625 * rs.profile.cart_jerk_max);
  EXPECT_EQ(s.profile.cart_rot_jerk_max, 0.0625 * rs.profile.cart_rot_jerk_max);
  EXPECT_EQ(s.robot.urdf_sha256(), rs.robot.urdf_sha256());  // the same robot, derated
  const LimitScale m = smaller_limit_scale(parse_limit_scale("0.5"), parse_limit_scale("velocity=0.8,jerk=0.2"));
  EXPECT_TRUE(m == parse_limit_scale("velocity=0.5,acceleration=0.5,jerk=0.2"));
}

TEST(LimitScale, RecordedOnlyWhenNotOne) {
  std::vector<std::pair<std::string, std::string>> meta;
  add_limit_scale(meta, LimitScale{});
  EXPECT_TRUE(meta.empty());
  EXPECT_TRUE(limit_scale_of(meta, "f.tkb").unit());  // absent = 1
  add_limit_scale(meta, parse_limit_scale("jerk=0.5"));
  ASSERT_EQ(meta.size(), 1u);
  EXPECT_TRUE(limit_scale_of(meta, "f.tkb") == parse_limit_scale("jerk=0.5"));
  meta[0].second = "2";
  try {
    limit_scale_of(meta, "f.tkb");
    ADD_FAILURE() << "accepted limit_scale 2";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    EXPECT_NE(std::string(e.what()).find("f.tkb"), std::string::npos);
  }
}

struct Release {
  Eigen::VectorXd q, dq;
};
// Release states well inside the limits: 10 % margin in position, `speed` of the speed limit.
std::vector<Release> releases(int count, unsigned seed, double speed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  const JointLimits& L = panda().robot.limits();
  std::vector<Release> out;
  for (int k = 0; k < count; ++k) {
    Release r{Eigen::VectorXd(7), Eigen::VectorXd(7)};
    for (int i = 0; i < 7; ++i) {
      r.q[i] = L.q_min[i] + (L.q_max[i] - L.q_min[i]) * (0.1 + 0.8 * U(rng));
      r.dq[i] = L.dq_max[i] * speed * (2 * U(rng) - 1);
    }
    out.push_back(r);
  }
  return out;
}

tj::Planner planner_at(const LimitScale& s) {
  const RobotSetup rs = scale_limits(panda(), s);
  return tj::Planner(RevoluteChain::from_kdl(rs.robot.chain()), tj::ArmLimits::from(rs.robot, rs.profile), {});
}

TEST(LimitScale, ScaleOneGivesTodaysTrajectories) {
  const RobotSetup& rs = panda();
  const tj::Planner today(RevoluteChain::from_kdl(rs.robot.chain()), tj::ArmLimits::from(rs.robot, rs.profile), {});
  const tj::Planner one = planner_at(parse_limit_scale("1"));
  const tj::Planner kinds = planner_at(parse_limit_scale("velocity=1,acceleration=1,jerk=1,cartesian=1"));
  int planned = 0;
  for (const Release& r : releases(12, 29, 0.5)) {
    tj::ThrowTrajectory a;
    try {
      a = today.plan(panda_ready_pose(), r.q, r.dq);
    } catch (const Error&) {
      EXPECT_THROW(one.plan(panda_ready_pose(), r.q, r.dq), Error);
      continue;
    }
    ++planned;
    for (const tj::Planner* p : {&one, &kinds}) {
      const tj::ThrowTrajectory b = p->plan(panda_ready_pose(), r.q, r.dq);
      EXPECT_EQ(a.t_release, b.t_release);
      EXPECT_EQ(a.t_end, b.t_end);
      EXPECT_EQ(a.scale_approach, b.scale_approach);
      EXPECT_EQ(a.peaks.worst_ratio, b.peaks.worst_ratio);
      ASSERT_EQ(a.dof(), b.dof());
      for (int i = 0; i < a.dof(); ++i) {
        ASSERT_EQ(a.joints[i].size(), b.joints[i].size());
        for (size_t k = 0; k < a.joints[i].size(); ++k) {
          const tj::Piece &x = a.joints[i][k], &y = b.joints[i][k];
          EXPECT_TRUE(x.t0 == y.t0 && x.dt == y.dt && x.q == y.q && x.dq == y.dq && x.ddq == y.ddq && x.jerk == y.jerk)
              << "joint " << i + 1 << " piece " << k;
        }
      }
    }
  }
  EXPECT_GE(planned, 6);
}

TEST(LimitScale, ScaledPlannerHoldsTheScaledLimits) {
  const RobotSetup& rs = panda();
  const tj::ArmLimits full = tj::ArmLimits::from(rs.robot, rs.profile);
  const tj::Planner today(RevoluteChain::from_kdl(rs.robot.chain()), full, {});
  for (const char* text : {"0.5", "acceleration=0.5,jerk=0.5", "cartesian=0.5", "velocity=0.6,jerk=0.3"}) {
    const LimitScale s = parse_limit_scale(text);
    const tj::Planner derated = planner_at(s);
    const double slack = 1 + 1e-9;
    int planned = 0;
    double total = 0, total_full = 0, worst = 0;
    for (const Release& r : releases(30, 7, 0.45)) {  // within the derated speeds (0.45 < 0.5)
      tj::ThrowTrajectory tr, t1;
      try {
        tr = derated.plan(panda_ready_pose(), r.q, r.dq);
        t1 = today.plan(panda_ready_pose(), r.q, r.dq);
      } catch (const Error&) {
        continue;
      }
      ++planned;
      for (int i = 0; i < tr.dof(); ++i) {
        const tj::PieceExtrema e = tj::piece_extrema(tr.joints[i]);
        EXPECT_LE(e.dq_abs, s.velocity * full.dq_max[i] * slack) << text << " joint " << i + 1;
        EXPECT_LE(e.ddq_abs, s.acceleration * full.ddq_max[i] * slack) << text << " joint " << i + 1;
        EXPECT_LE(e.jerk_abs, s.jerk * full.dddq_max[i] * slack) << text << " joint " << i + 1;
      }
      // the proved Cartesian bounds (TRAJECTORY peak_v ... peak_ddw), within the relative slack
      const double c = 1 + kLimitRelSlack;
      EXPECT_LE(tr.peaks.v, s.cartesian_factor(1) * full.cart_v * c) << text;
      EXPECT_LE(tr.peaks.w, s.cartesian_factor(1) * full.rot_v * c) << text;
      EXPECT_LE(tr.peaks.a, s.cartesian_factor(2) * full.cart_a * c) << text;
      EXPECT_LE(tr.peaks.dw, s.cartesian_factor(2) * full.rot_a * c) << text;
      EXPECT_LE(tr.peaks.j, s.cartesian_factor(3) * full.cart_j * c) << text;
      EXPECT_LE(tr.peaks.ddw, s.cartesian_factor(3) * full.rot_j * c) << text;
      worst = std::max(worst, tr.peaks.worst_ratio);  // against the scaled limits
      total += tr.approach() + tr.braking();
      total_full += t1.approach() + t1.braking();
    }
    EXPECT_GE(planned, 10) << text;
    // lower limits make the motions longer (not each one: the Cartesian scale search keeps a
    // scale within about 1 % of the largest that passes, docs/trajectory.md "Slowing down")
    EXPECT_GT(total, total_full) << text;
    // and the scaled limits bind: the planner goes up to them, not below
    EXPECT_GT(worst, 0.98) << text;
  }
}

}  // namespace
