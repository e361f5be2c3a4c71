// RevoluteChain (fast FK + Jacobian) against KDL's own solvers on hand-built chains, and the
// incremental MeshPositions against plain FK.
#include "throwkit/robot/revolute_chain.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "throwkit/core/error.hpp"
#include "throwkit/robot/joint_mesh.hpp"

using namespace throwkit;

namespace {

// A Panda-like chain from Craig DH parameters (RotZ joints) with a fixed flange and tip, plus
// a second chain with RotAxis joints about skewed axes and fixed segments in between.
KDL::Chain panda_dh_chain() {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  KDL::Chain c;
  for (int i = 0; i < 7; ++i) {
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame::DH_Craig1989(a[i], alpha[i], d[i], 0)));
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ)));
  }
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                            KDL::Frame(KDL::Rotation::RPY(0, 0, -M_PI / 4), KDL::Vector(0, 0, 0.107 + 0.105))));
  return c;
}

KDL::Chain skewed_chain() {
  KDL::Chain c;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 6; ++i) {
    const KDL::Vector axis(U(rng), U(rng), U(rng) + 0.1);
    const KDL::Vector origin(U(rng) * 0.2, U(rng) * 0.2, U(rng) * 0.2);
    const KDL::Frame tip(KDL::Rotation::RPY(U(rng), U(rng), U(rng)), KDL::Vector(U(rng) * 0.3, U(rng) * 0.3, 0.2));
    c.addSegment(KDL::Segment(KDL::Joint("j" + std::to_string(i), origin, axis, KDL::Joint::RotAxis), tip));
    if (i % 2) c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame(KDL::Vector(0.05, 0, 0.1))));
  }
  return c;
}

void compare_with_kdl(const KDL::Chain& kc) {
  const RevoluteChain rc = RevoluteChain::from_kdl(kc);
  const int n = static_cast<int>(kc.getNrOfJoints());
  ASSERT_EQ(rc.dof(), n);
  KDL::ChainFkSolverPos_recursive fk(kc);
  KDL::ChainJntToJacSolver jac(kc);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(-3, 3);
  KDL::JntArray q(n);
  KDL::Frame F;
  KDL::Jacobian J(n);
  Eigen::Matrix<double, 6, Eigen::Dynamic> mine;
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jv(3, n);
  double worst = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    for (int i = 0; i < n; ++i) q(i) = U(rng);
    ASSERT_GE(fk.JntToCart(q, F), 0);
    ASSERT_GE(jac.JntToJac(q, J), 0);
    Eigen::Vector3d p, p2;
    rc.jacobian(q.data.data(), p, mine);
    rc.linear_jacobian(q.data.data(), p2, Jv);
    const Rigid T = rc.pose(q.data.data());
    Rigid tip;
    Eigen::Matrix<double, 6, Eigen::Dynamic> mine2;
    rc.jacobian(q.data.data(), tip, mine2);  // pose and Jacobian in one pass: the same numbers
    worst = std::max(worst, (tip.R - T.R).cwiseAbs().maxCoeff());
    worst = std::max(worst, (tip.t - p).cwiseAbs().maxCoeff());
    worst = std::max(worst, (mine2 - mine).cwiseAbs().maxCoeff());
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::abs(p(r) - F.p(r)));
      worst = std::max(worst, std::abs(p2(r) - F.p(r)));
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(T.R(r, k) - F.M(r, k)));
    }
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(mine(r, k) - J(r, k)));
    worst = std::max(worst, (Jv - mine.topRows<3>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace

TEST(RevoluteChain, MatchesKdlOnDhChain) { compare_with_kdl(panda_dh_chain()); }
TEST(RevoluteChain, MatchesKdlOnSkewedAxesAndFixedSegments) { compare_with_kdl(skewed_chain()); }

TEST(RevoluteChain, RefusesPrismaticJoints) {
  KDL::Chain c;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::TransZ)));
  EXPECT_THROW(RevoluteChain::from_kdl(c), throwkit::Error);
}

TEST(RevoluteChain, HoldFoldsFixedJoints) {
  const RevoluteChain rc = RevoluteChain::from_kdl(skewed_chain());
  std::vector<bool> moving = {false, true, true, false, true, false};
  double q[6] = {0.3, -0.2, 1.1, 2.0, -0.7, 0.4};
  const RevoluteChain held = rc.hold(moving, q);
  ASSERT_EQ(held.dof(), 3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int t = 0; t < 100; ++t) {
    q[1] = U(rng), q[2] = U(rng), q[4] = U(rng);
    const double qh[3] = {q[1], q[2], q[4]};
    EXPECT_LT((held.position(qh) - rc.position(q)).norm(), 1e-12);
  }
}

TEST(MeshPositions, IncrementalFkEqualsDirectFkOverAnyRange) {
  const RevoluteChain rc = RevoluteChain::from_kdl(panda_dh_chain());
  JointSelection sel;
  sel.meshed = {1, 3, 4};
  sel.q_hold = Eigen::VectorXd::Constant(7, 0.25);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(7, -1.0), hi = Eigen::VectorXd::Constant(7, 1.3);
  const JointMesh mesh = JointMesh::make(sel, lo, hi, 0.45, 0.0, {});
  ASSERT_EQ(mesh.size(), 6 * 6 * 6);
  const MeshPositions walker(rc, mesh);
  for (auto range : {std::pair<int64_t, int64_t>{0, 216}, {5, 6}, {35, 150}, {215, 216}}) {
    int64_t expect = range.first;
    walker.for_range(range.first, range.second, [&](int64_t index, const Eigen::Vector3d& p) {
      EXPECT_EQ(index, expect++);
      double q[7];
      mesh.config(index, q);
      EXPECT_LT((p - rc.position(q)).norm(), 1e-12) << index;
    });
    EXPECT_EQ(expect, range.second);
  }
}
