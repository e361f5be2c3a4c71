// The scene area: shape distances against brute-force point sampling, the arm's shapes (Franka's
// capsules on the shipped Panda, link capsules for a URDF without names Franka uses), the scene's
// boxes, and clearance along a motion (a planted violation between two 1 ms samples is found).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "panda_ready.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/motion_clearance.hpp"
#include "throwkit/scene/scene.hpp"
#include "throwkit/scene/shapes.hpp"

using namespace throwkit;
using namespace throwkit::scene;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;

Eigen::Vector3d random_point(std::mt19937& rng, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  return {u(rng), u(rng), u(rng)};
}

// Distance between two segments by sampling both densely (an upper bound within the step).
double brute_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                      const Eigen::Vector3d& q1, int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const Eigen::Vector3d a = p0 + (p1 - p0) * (double(i) / n), b = q0 + (q1 - q0) * (double(j) / n);
      best = std::min(best, (a - b).norm());
    }
  return best;
}

double brute_segment_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Aabb& box, int n) {
  double best = INFINITY;
  for (int i = 0; i <= n; ++i) best = std::min(best, point_box_distance(a + (b - a) * (double(i) / n), box));
  return best;
}

RobotModel panda() { return RobotModel::load(kShare + "/robots/panda.urdf", "panda_link0", "panda_grasptarget"); }

}  // namespace

TEST(Shapes, SegmentDistanceMatchesSampling) {
  std::mt19937 rng(7);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d p0 = random_point(rng, 1), p1 = k % 10 == 0 ? p0 : random_point(rng, 1);
    const Eigen::Vector3d q0 = random_point(rng, 1), q1 = k % 7 == 0 ? q0 : random_point(rng, 1);
    const double exact = segment_segment_distance(p0, p1, q0, q1);
    const double sampled = brute_segments(p0, p1, q0, q1, 400);
    // sampling can only overestimate, by at most half a step of each segment
    const double step = ((p1 - p0).norm() + (q1 - q0).norm()) / 400;
    EXPECT_LE(exact, sampled + 1e-12) << k;
    EXPECT_GE(exact, sampled - step) << k;
  }
}

TEST(Shapes, ParallelAndCrossingSegments) {
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}), 1, 1e-15);
  EXPECT_NEAR(segment_segment_distance({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0}), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(segment_segment_distance({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.5}, {0, 1, 0.5}), 0.5, 1e-15);
}

TEST(Shapes, SegmentBoxDistanceMatchesSampling) {
  std::mt19937 rng(11);
  Aabb box;
  box.lo = Eigen::Vector3d(-0.2, -0.1, -0.3);
  box.hi = Eigen::Vector3d(0.3, 0.25, 0.1);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector3d a = random_point(rng, 1), b = k % 9 == 0 ? a : random_point(rng, 1);
    const double exact = segment_box_distance(a, b, box);
    const double sampled = brute_segment_box(a, b, box, 20000);
    EXPECT_LE(exact, sampled + 1e-9) << k;
    EXPECT_GE(exact, sampled - (b - a).norm() / 20000 - 1e-9) << k;
  }
  // through the box: zero
  EXPECT_EQ(segment_box_distance({-1, 0, 0}, {1, 0, 0}, box), 0);
}

TEST(Shapes, BoundedGapNeverExceedsExact) {
  std::mt19937 rng(3);
  Aabb box;
  box.lo = Eigen::Vector3d(0.5, 0.5, 0.5);
  box.hi = Eigen::Vector3d(0.6, 0.7, 0.9);
  for (int k = 0; k < 200; ++k) {
    Capsule c;
    c.a = random_point(rng, 1);
    c.b = random_point(rng, 1);
    c.r = 0.05;
    const double exact = gap(c, box, INFINITY), cheap = gap(c, box, 0.0);
    EXPECT_LE(cheap, exact + 1e-12);
  }
}

TEST(ArmShapes, PandaUsesFrankasCapsulesAndIsClearAtTheReadyPose) {
  const RobotModel robot = panda();
  ArmShapes shapes = ArmShapes::from_robot(robot, kDefaultLinkRadius, 0.03);
  EXPECT_EQ(shapes.source(), ShapeSource::franka);
  // 12 capsules of the table (link0 .. hand) and the ball
  EXPECT_EQ(shapes.shapes().size(), 13u);
  const size_t pairs = shapes.self_pairs().size();
  shapes.set_reference(panda_ready_pose(), kDefaultClearance);
  EXPECT_EQ(shapes.self_pairs().size(), pairs) << "a self pair is closer than the clearance at the ready pose";
  EXPECT_GT(pairs, 10u);
  // placed at the ready pose, the hand's capsules are above the base plane and the ball at the TCP
  std::vector<Capsule> w;
  shapes.place(panda_ready_pose().data(), w);
  const Capsule& ball = w.back();
  const Eigen::Vector3d tcp = RevoluteChain::from_kdl(robot.chain()).position(panda_ready_pose().data());
  EXPECT_LT((ball.a - tcp).norm(), 1e-12);
  for (size_t i = 0; i < w.size(); ++i)
    if (!shapes.on_mount(static_cast<int>(i))) {
      EXPECT_GT(std::min(w[i].a.z(), w[i].b.z()) - w[i].r, 0.1) << i;
    }
}

TEST(ArmShapes, ReachBoundsEveryPointSpeed) {
  // |v| <= sum |dq_i| reach_i for every shape endpoint, by finite differences of placed shapes
  const RobotModel robot = panda();
  const ArmShapes shapes = ArmShapes::from_robot(robot, kDefaultLinkRadius, 0.03);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(7), dq(7);
    for (int i = 0; i < 7; ++i) {
      q(i) = robot.limits().q_min(i) + u(rng) * (robot.limits().q_max(i) - robot.limits().q_min(i));
      dq(i) = (2 * u(rng) - 1) * robot.limits().dq_max(i);
    }
    const double h = 1e-7;
    const Eigen::VectorXd q2 = q + h * dq;
    std::vector<Capsule> w1, w2;
    shapes.place(q.data(), w1);
    shapes.place(q2.data(), w2);
    const double bound = dq.cwiseAbs().dot(shapes.reach());
    for (size_t i = 0; i < w1.size(); ++i) {
      EXPECT_LE((w2[i].a - w1[i].a).norm() / h, bound * (1 + 1e-6) + 1e-9);
      EXPECT_LE((w2[i].b - w1[i].b).norm() / h, bound * (1 + 1e-6) + 1e-9);
    }
  }
}

TEST(ArmShapes, LinkCapsulesForAnUnnamedUrdf) {
  // the test URDF of a planar 3-link arm without collision elements or Franka names
  const std::string path = std::string(THROWKIT_TEST_DIR) + "/data/three_link.ok.urdf";
  const RobotModel robot = RobotModel::load(path, "base", "tip");
  const ArmShapes shapes = ArmShapes::from_robot(robot, 0.05, 0);
  EXPECT_EQ(shapes.source(), ShapeSource::link_segments);
  std::vector<Capsule> w;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(robot.dof());
  shapes.place(q.data(), w);
  for (size_t i = 0; i < w.size(); ++i)
    if (shapes.shapes()[i].name.find('#') != std::string::npos) {
      EXPECT_DOUBLE_EQ(w[i].r, 0.05);
    }
}

TEST(SceneBoxes, PlacementRefusesBoxesOnThePedestalAndBase) {
  Scene s;
  const double ground = default_ground_z(-0.5, s.box);
  EXPECT_THROW(check_box_placement({0.2, 0, -0.1}, s, ground), ValueError);  // on the pedestal's side
  EXPECT_THROW(check_box_placement({0.05, 0, 0.3}, s, ground), ValueError);  // on the base
  EXPECT_NO_THROW(check_box_placement({0.8, 0, -0.1}, s, ground));
  EXPECT_NO_THROW(check_box_placement({0.35, 0.35, 0.5}, s, ground));         // above the pedestal, off the base
  EXPECT_THROW(check_box_placement({0.8, 0, -0.5}, s, -0.3), ValueError);    // below the ground
  // on a table, boxes stand on its top: one below z = 0 is refused even beyond the table
  Scene table = s;
  table.mount.kind = MountKind::table;
  table.mount.size = kDefaultTableSize;
  EXPECT_THROW(check_box_placement({2.0, 0, -0.1}, table, ground), ValueError);
  EXPECT_NO_THROW(check_box_placement({0.9, 0, 0.25}, table, ground));
  // the world holds the pedestal, the ground and five box parts
  EXPECT_EQ(world_for(s, {1, 0, 0}, ground).size(), 7u);
}

TEST(Clearance, StepWithinSolvesTheQuadratic) {
  const double h = step_within(0.01, 2, 30);
  EXPECT_NEAR((2 + 30 * h) * h, 0.01, 1e-15);
  EXPECT_EQ(step_within(0, 1, 1), 0);
}

TEST(Clearance, AViolationBetweenTwoSamplesIsFound) {
  // joint 1 turns at a constant 120 rad/s (a synthetic motion: the hand passes at ~60 m/s) past a
  // thin vertical post placed so that the closest approach, between the 1 kHz samples at 10 and
  // 11 ms, is 1 mm inside the clearance while both samples keep the clearance
  const RobotModel robot = panda();
  ArmShapes shapes = ArmShapes::from_robot(robot, kDefaultLinkRadius, 0);
  shapes.set_reference(panda_ready_pose(), kDefaultClearance);
  const double c = kDefaultClearance, w = 120, t_pass = 0.0105;
  ClearanceChecker checker(shapes, Eigen::VectorXd::Constant(7, 20), c);
  Eigen::VectorXd q0 = panda_ready_pose();
  q0(6) += M_PI / 2;  // the hand's capsules across the motion: their ends pass the post like spheres
  const MotionFn motion = [&](double t, double* q, double* dq) {
    for (int i = 0; i < 7; ++i) {
      q[i] = q0(i);
      dq[i] = 0;
    }
    q[0] = w * (t - t_pass);
    dq[0] = w;
  };
  // the post stands on the x axis (where the arm points at t_pass), at a distance R from the base
  const auto post_at = [](double R) {
    Aabb p;
    p.lo = Eigen::Vector3d(R, -0.0005, -1);
    p.hi = Eigen::Vector3d(R + 0.001, 0.0005, 2);
    p.name = "post";
    return p;
  };
  const auto min_gap = [&](const Aabb& post, double step) {
    double m = INFINITY;
    std::vector<Capsule> caps;
    double q[7], dq[7];
    for (long k = 0; static_cast<double>(k) * step <= 0.021 + 1e-12; ++k) {
      motion(static_cast<double>(k) * step, q, dq);
      shapes.place(q, caps);
      for (const Capsule& cap : caps) m = std::min(m, gap(cap, post, INFINITY));
    }
    return m;
  };
  double lo = 0.3, hi = 1.5;  // gap grows with R
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (min_gap(post_at(mid), 1e-5) < c - 0.001 ? lo : hi) = mid;
  }
  const Aabb post = post_at(hi);
  ASSERT_NEAR(min_gap(post, 1e-6), c - 0.001, 2e-5);
  ASSERT_GE(min_gap(post, 1e-3), c) << "the 1 kHz samples must keep the clearance";
  const ClearanceResult r = checker.check_arm(motion, 0, 0.021, {post}, INFINITY);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.b, "post");
  EXPECT_NEAR(r.t, t_pass, 0.002);
  // 2 mm farther out it passes
  EXPECT_TRUE(checker.check_arm(motion, 0, 0.021, {post_at(hi + 0.003)}, INFINITY).ok);
}

TEST(ArmShapes, CollisionFileReplacesTheDefaults) {
  const std::string path = ::testing::TempDir() + "/arm.collision";
  {
    std::ofstream f(path);
    f << "# two shapes\npanda_link3 capsule 0 0 -0.2 0 0 -0.05 0.07\npanda_hand sphere 0 0 0.05 0.05 # the hand\n";
  }
  const std::vector<NamedCapsule> given = read_collision_file(path);
  ASSERT_EQ(given.size(), 2u);
  EXPECT_EQ(given[1].link, "panda_hand");
  EXPECT_EQ(given[1].a, given[1].b);
  const ArmShapes shapes = ArmShapes::from_robot(panda(), kDefaultLinkRadius, 0, given);
  EXPECT_EQ(shapes.source(), ShapeSource::file);
  EXPECT_EQ(shapes.shapes().front().name, "panda_link3#0");
  EXPECT_DOUBLE_EQ(shapes.shapes().front().r, 0.07);
  // a link off the chain, a malformed line: errors naming them
  const std::string bad = ::testing::TempDir() + "/bad.collision";
  {
    std::ofstream f(bad);
    f << "panda_link3 capsule 0 0 0 0 0 1 0.05\npanda_link4 cylinder 0 0 0 1\n";
  }
  try {
    read_collision_file(bad);
    ADD_FAILURE() << "a malformed line was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ArmShapes::from_robot(panda(), kDefaultLinkRadius, 0, {{"nowhere", {0, 0, 0}, {0, 0, 0}, 0.1}}), Error);
}
