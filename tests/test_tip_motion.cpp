// The tip's motion from the joints' (TipMotionModel): twist, its derivative and second
// derivative checked against the revolute chain's Jacobian and against finite differences along
// cubic joint paths; the derivative bounds checked against the motion they bound, densely sampled.
#include "throwkit/robot/tip_motion.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "throwkit/robot/robot.hpp"

using namespace throwkit;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;

const RevoluteChain& panda() {
  static const RevoluteChain c = RevoluteChain::from_kdl(
      RobotModel::load(kShare + "/robots/panda.urdf", "panda_link0", "panda_grasptarget").chain());
  return c;
}

// q(t) = q0 + v t + a t^2/2 + j t^3/6 per joint
struct Cubic {
  double q0[7], v[7], a[7], j[7];
  void at(double t, double* q, double* dq, double* ddq) const {
    for (int i = 0; i < 7; ++i) {
      q[i] = q0[i] + v[i] * t + a[i] * t * t / 2 + j[i] * t * t * t / 6;
      dq[i] = v[i] + a[i] * t + j[i] * t * t / 2;
      ddq[i] = a[i] + j[i] * t;
    }
  }
};

Cubic random_cubic(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(-1, 1);
  Cubic c;
  for (int i = 0; i < 7; ++i) c.q0[i] = 2.5 * U(rng), c.v[i] = 2 * U(rng), c.a[i] = 10 * U(rng), c.j[i] = 5000 * U(rng);
  return c;
}

TEST(TipMotion, MatchesTheJacobianAndFiniteDifferences) {
  const TipMotionModel model(panda());
  std::mt19937_64 rng(11);
  for (int k = 0; k < 50; ++k) {
    const Cubic c = random_cubic(rng);
    double q[7], dq[7], ddq[7];
    c.at(0, q, dq, ddq);
    TipJacobian J;
    const TipMotion m = model.at(q, dq, ddq, c.j, &J);
    Eigen::Matrix<double, 6, Eigen::Dynamic> Jr(6, 7);
    Eigen::Vector3d p;
    panda().jacobian(q, p, Jr);
    EXPECT_LT((J - Jr).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::Matrix<double, 6, 1> tw = Jr * Eigen::Map<const Eigen::VectorXd>(dq, 7);
    EXPECT_LT((m.v - tw.head<3>()).norm(), 1e-12);
    EXPECT_LT((m.w - tw.tail<3>()).norm(), 1e-12);
    // derivatives along the path by central differences (h^2 error)
    const double h = 1e-5;
    double qp[7], dqp[7], ddqp[7], qm[7], dqm[7], ddqm[7];
    c.at(h, qp, dqp, ddqp);
    c.at(-h, qm, dqm, ddqm);
    const TipMotion mp = model.at(qp, dqp, ddqp, c.j), mm = model.at(qm, dqm, ddqm, c.j);
    const double sa = 1 + m.a.norm() + m.dw.norm(), sj = 1 + m.j.norm() + m.ddw.norm();
    EXPECT_LT(((mp.v - mm.v) / (2 * h) - m.a).norm(), 1e-6 * sa) << k;
    EXPECT_LT(((mp.w - mm.w) / (2 * h) - m.dw).norm(), 1e-6 * sa) << k;
    EXPECT_LT(((mp.a - mm.a) / (2 * h) - m.j).norm(), 1e-6 * sj) << k;
    EXPECT_LT(((mp.dw - mm.dw) / (2 * h) - m.ddw).norm(), 1e-6 * sj) << k;
    // the joint jerks enter the tip's jerk as J(q) x
    const TipMotion m0 = model.at(q, dq, ddq);
    const Eigen::Matrix<double, 6, 1> jx = Jr * Eigen::Map<const Eigen::VectorXd>(c.j, 7);
    EXPECT_LT((m0.j + jx.head<3>() - m.j).norm(), 1e-9 * sj);
    EXPECT_LT((m0.ddw + jx.tail<3>() - m.ddw).norm(), 1e-9 * sj);
  }
}

TEST(TipMotion, DerivativeBoundsHoldAlongCubicPaths) {
  const TipMotionModel model(panda());
  std::mt19937_64 rng(12);
  double tightest[5] = {}, tightest_w[5] = {};  // largest observed / bound, per order
  for (int k = 0; k < 40; ++k) {
    const Cubic c = random_cubic(rng);
    const double T = 0.02;
    // exact joint bounds over [0, T]: velocity at the ends and at its extremum, acceleration at the ends
    double d1[7], d2[7], d3[7];
    for (int i = 0; i < 7; ++i) {
      const auto vel = [&](double t) { return std::abs(c.v[i] + c.a[i] * t + c.j[i] * t * t / 2); };
      d1[i] = std::max(vel(0), vel(T));
      const double te = -c.a[i] / c.j[i];
      if (te > 0 && te < T) d1[i] = std::max(d1[i], vel(te));
      d2[i] = std::max(std::abs(c.a[i]), std::abs(c.a[i] + c.j[i] * T));
      d3[i] = std::abs(c.j[i]);
    }
    const TipDerivativeBounds b = model.derivative_bounds(d1, d2, d3);
    const double zero[7] = {};
    const TipDerivativeBounds rest = model.derivative_bounds(d1, d2, zero);  // the jerk without J x
    EXPECT_NEAR(b.linear_rest3, rest.linear[3], 1e-12 * rest.linear[3]);    // the same, in one pass
    EXPECT_NEAR(b.angular_rest3, rest.angular[3], 1e-12 * rest.angular[3]);
    const double h = 1e-5;
    for (double t = h; t <= T - h; t += T / 200) {
      double q[7], dq[7], ddq[7], qp[7], dqp[7], ddqp[7], qm[7], dqm[7], ddqm[7];
      c.at(t, q, dq, ddq);
      c.at(t + h, qp, dqp, ddqp);
      c.at(t - h, qm, dqm, ddqm);
      const TipMotion m = model.at(q, dq, ddq, c.j), mp = model.at(qp, dqp, ddqp, c.j),
                      mm = model.at(qm, dqm, ddqm, c.j);
      const double lin[5] = {0, m.v.norm(), m.a.norm(), m.j.norm(), ((mp.j - mm.j) / (2 * h)).norm()};
      const double ang[5] = {0, m.w.norm(), m.dw.norm(), m.ddw.norm(), ((mp.ddw - mm.ddw) / (2 * h)).norm()};
      const TipMotion m0 = model.at(q, dq, ddq);  // joint jerks left out
      ASSERT_LE(m0.j.norm(), rest.linear[3] * (1 + 1e-9)) << "path " << k;
      ASSERT_LE(m0.ddw.norm(), rest.angular[3] * (1 + 1e-9)) << "path " << k;
      for (int o = 1; o <= 4; ++o) {
        ASSERT_LE(lin[o], b.linear[o] * (1 + 1e-6)) << "order " << o << " path " << k;
        ASSERT_LE(ang[o], b.angular[o] * (1 + 1e-6)) << "order " << o << " path " << k;
        tightest[o] = std::max(tightest[o], lin[o] / b.linear[o]);
        tightest_w[o] = std::max(tightest_w[o], ang[o] / b.angular[o]);
      }
    }
  }
  // the bounds are of use: within a factor 10 of the motion somewhere, for every order
  for (int o = 1; o <= 4; ++o) {
    std::printf("order %d: largest value / bound %.3f (linear), %.3f (angular)\n", o, tightest[o], tightest_w[o]);
    EXPECT_GT(tightest[o], 0.1);
    EXPECT_GT(tightest_w[o], 0.1);
  }
}

// reach(i) bounds the linear part of the Jacobian's column i at any configuration, and the
// stretched arm comes close to it.
TEST(TipMotion, ReachBoundsTheJacobianColumns) {
  const RevoluteChain chain = panda();
  const TipMotionModel model(chain);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> U(-M_PI, M_PI);
  double closest[7] = {};
  TipJacobian J(6, 7);
  for (int k = 0; k < 2000; ++k) {
    double q[7], dq[7] = {}, ddq[7] = {};
    for (double& x : q) x = U(rng);
    model.at(q, dq, ddq, nullptr, &J);
    for (int i = 0; i < 7; ++i) {
      const double col = J.col(i).head<3>().norm();
      ASSERT_LE(col, model.reach(i) * (1 + 1e-12)) << "joint " << i + 1;
      closest[i] = std::max(closest[i], col / model.reach(i));
    }
  }
  // joint 7 aside: the tip lies on its axis, so its column's linear part stays near zero
  for (int i = 0; i < 6; ++i) EXPECT_GT(closest[i], 0.7) << "joint " << i + 1;
}

}  // namespace
