// Two-mass bottle: equations vs Newton for two particles, conservation laws, closed-form free
// flight and landing times, the Fig. 4.6 scenario vs angular-momentum estimates, impact model.
#include "throwkit/flip/bottle.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "throwkit/core/error.hpp"

using namespace throwkit;

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

BottleState fig46() {
  BottleState s;
  s.vx = 0.1; s.vy = 2.0; s.theta = -2.49; s.omega = -5.0;
  return s;
}

BottleState random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  BottleState s;
  s.x = u(rng); s.y = u(rng); s.theta = 2 * u(rng); s.vx = u(rng); s.vy = u(rng); s.omega = 3 * u(rng);
  return s;
}

BottleSimOptions until(double t_end, BottleIntegrator integ = BottleIntegrator::rk4, double dt = 1e-3) {
  BottleSimOptions o;
  o.integrator = integ;
  o.dt = dt;
  o.t_end = t_end;
  return o;
}

Eigen::Matrix<double, 6, 1> vec(const BottleState& s) {
  Eigen::Matrix<double, 6, 1> v;
  v << s.x, s.y, s.theta, s.vx, s.vy, s.omega;
  return v;
}

// Exact force-free flight: COM on the parabola, θ linear in t.
BottleState free_flight(const BottleParams& p, const BottleState& s0, double t) {
  const Eigen::Vector2d c0 = bottle_com(p, s0), v0 = bottle_com_velocity(p, s0);
  BottleState s;
  s.theta = s0.theta + s0.omega * t;
  s.omega = s0.omega;
  const Eigen::Vector2d e(std::cos(s.theta), std::sin(s.theta)), n(-e.y(), e.x());
  const Eigen::Vector2d c = c0 + v0 * t - Eigen::Vector2d(0, 0.5 * p.gravity * t * t);
  const Eigen::Vector2d vc = v0 - Eigen::Vector2d(0, p.gravity * t);
  s.x = c.x() - p.com_offset() * e.x();
  s.y = c.y() - p.com_offset() * e.y();
  s.vx = vc.x() - p.com_offset() * s.omega * n.x();
  s.vy = vc.y() - p.com_offset() * s.omega * n.y();
  return s;
}

// Reduced rotation during the push: d(μL²ω)/dt = (p_node − com) × F depends on θ only.
// Explicit midpoint with many steps: independent of the 3-DOF equations and of RK4.
double omega_after_push(const BottleParams& p, const BottleState& s0, const BottleForce& f) {
  const double arm = f.node == 1 ? -p.com_offset() : p.length - p.com_offset();
  auto alpha = [&](double th) {
    const Eigen::Vector2d r = arm * Eigen::Vector2d(std::cos(th), std::sin(th));
    return cross(r, Eigen::Vector2d(f.fx, f.fy)) / p.inertia_com();
  };
  const int n = 200000;
  const double h = f.duration / n;
  double th = s0.theta, w = s0.omega;
  for (int i = 0; i < n; ++i) {
    const double thm = th + 0.5 * h * w, wm = w + 0.5 * h * alpha(th);
    th += h * wm;
    w += h * alpha(thm);
  }
  return w;
}

}  // namespace

TEST(BottleModel, MassMatrixIsTheKineticEnergyHessian) {
  std::mt19937 rng(4);
  BottleParams p;
  p.gravity = 0;  // energy is then kinetic only
  for (int i = 0; i < 200; ++i) {
    const BottleState s = random_state(rng);
    const Eigen::Matrix3d M = bottle_mass_matrix(p, s.theta);
    const Eigen::Vector3d qd(s.vx, s.vy, s.omega);
    EXPECT_NEAR(0.5 * qd.dot(M * qd), bottle_energy(p, s), 1e-12);
    EXPECT_EQ((M - M.transpose()).norm(), 0.0);
  }
}

TEST(BottleModel, AccelerationSolvesTheMassMatrixSystem) {
  std::mt19937 rng(5);
  BottleParams p;
  BottleForce f{0.7, -1.3, 0.02, 1};
  for (int i = 0; i < 200; ++i) {
    const BottleState s = random_state(rng);
    f.node = 1 + i % 2;
    const Eigen::Vector3d a = bottle_accel(p, s, &f);
    const Eigen::Vector3d ref = bottle_mass_matrix(p, s.theta).fullPivLu().solve(bottle_rhs(p, s, &f));
    EXPECT_LT((a - ref).norm(), 1e-9 * (1 + ref.norm()));
  }
}

TEST(BottleModel, GeneralizedForceDoesTheVirtualWorkOfF) {
  std::mt19937 rng(6);
  BottleParams p;
  for (int i = 0; i < 100; ++i) {
    const BottleState s = random_state(rng);
    const int node = 1 + i % 2;
    const double fx = std::sin(i), fy = std::cos(3.0 * i);
    const Eigen::Vector3d Q = bottle_generalized_force(p, s.theta, fx, fy, node);
    // Q_j = F · ∂p_node/∂q_j by central differences of the node position.
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6;
      BottleState a = s, b = s;
      (j == 0 ? a.x : j == 1 ? a.y : a.theta) += h;
      (j == 0 ? b.x : j == 1 ? b.y : b.theta) -= h;
      const Eigen::Vector2d dp = (bottle_node_position(p, a, node) - bottle_node_position(p, b, node)) / (2 * h);
      EXPECT_NEAR(Q(j), dp.dot(Eigen::Vector2d(fx, fy)), 1e-8);
    }
  }
}

// Newton for the two particles joined by a rigid massless rod: the internal force is along
// the rod, so total force gives m1 a1 + m2 a2, and node 2's net non-rod force has no normal part.
TEST(BottleModel, LagrangeEquationsAgreeWithNewtonForTwoParticles) {
  std::mt19937 rng(7);
  BottleParams p;
  for (int i = 0; i < 200; ++i) {
    const BottleState s = random_state(rng);
    const BottleForce f{std::cos(i), std::sin(2.0 * i), 0.02, 1 + i % 2};
    const Eigen::Vector3d q = bottle_accel(p, s, &f);
    const Eigen::Vector2d e(std::cos(s.theta), std::sin(s.theta)), n(-e.y(), e.x());
    const Eigen::Vector2d a1(q(0), q(1));
    const Eigen::Vector2d a2 = a1 + p.length * q(2) * n - p.length * s.omega * s.omega * e;
    const Eigen::Vector2d F(f.fx, f.fy), g(0, -p.gravity);
    const Eigen::Vector2d F1 = f.node == 1 ? F : Eigen::Vector2d::Zero();
    const Eigen::Vector2d F2 = f.node == 2 ? F : Eigen::Vector2d::Zero();
    EXPECT_LT((p.m1 * a1 + p.m2 * a2 - (F + p.mass() * g)).norm(), 1e-10);
    EXPECT_NEAR((p.m2 * a2 - F2 - p.m2 * g).dot(n), 0.0, 1e-10);
    EXPECT_NEAR((p.m1 * a1 - F1 - p.m1 * g).dot(n), 0.0, 1e-10);
  }
}

TEST(BottleSim, FreeFlightKeepsOmegaAndTheComOnTheParabola) {
  BottleParams p;
  BottleSimOptions o = until(0.7, BottleIntegrator::rk4, 1e-4);
  o.record = true;
  const BottleState s0 = fig46();
  const auto r = bottle_simulate(p, s0, BottleForce{}, o);
  ASSERT_EQ(r.rows.size(), 7001u);
  EXPECT_EQ(r.final.t, 0.7);
  double worst = 0;
  for (const auto& row : r.rows) {
    const BottleState ref = free_flight(p, s0, row.t);
    EXPECT_NEAR(row.state.omega, -5.0, 1e-12);
    worst = std::max(worst, (bottle_com(p, row.state) - bottle_com(p, ref)).norm());
    EXPECT_NEAR(row.state.theta, ref.theta, 1e-9);
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(BottleSim, Rk4AndDormandPrinceAgree) {
  BottleParams p;
  for (int node = 1; node <= 2; ++node) {
    const BottleForce f{1.0, 0.4, 0.02, node};
    const auto a = bottle_simulate(p, fig46(), f, until(0.7));
    BottleSimOptions o = until(0.7, BottleIntegrator::dopri);
    o.rtol = 1e-11;
    const auto b = bottle_simulate(p, fig46(), f, o);
    EXPECT_EQ(b.final.t, 0.7);
    EXPECT_LT((vec(a.final.state) - vec(b.final.state)).norm(), 1e-8) << "node " << node;
    EXPECT_LT(b.steps, a.steps);  // adaptive steps are longer in the smooth free flight
  }
}

TEST(BottleSim, EnergyChangesByTheWorkOfTheForce) {
  BottleParams p;
  for (auto integ : {BottleIntegrator::rk4, BottleIntegrator::dopri}) {
    for (int node = 1; node <= 2; ++node) {
      // dt does not divide the duration: the step must still end on the switch-off.
      const BottleForce f{0.8, -0.5, 0.0205, node};
      BottleSimOptions o = until(0.3, integ, 3e-3);
      o.record = true;
      const BottleState s0 = fig46();
      const auto r = bottle_simulate(p, s0, f, o);
      const BottleSample* off = nullptr;
      for (const auto& row : r.rows)
        if (row.t == f.duration) off = &row;
      ASSERT_NE(off, nullptr) << "no step ends at the force switch-off";
      // Constant force: W = F · (p_node(τ) − p_node(0)).
      const Eigen::Vector2d dp = bottle_node_position(p, off->state, node) - bottle_node_position(p, s0, node);
      const double work = Eigen::Vector2d(f.fx, f.fy).dot(dp);
      const double dE = bottle_energy(p, r.final.state) - bottle_energy(p, s0);
      EXPECT_NEAR(dE, work, 1e-9);
      EXPECT_NEAR(r.final.work, work, 1e-9);
      EXPECT_GT(std::fabs(work), 1e-4);  // the check is not vacuous
    }
  }
}

TEST(BottleSim, MomentumChangesByTheImpulse) {
  BottleParams p;
  const BottleForce f{1.0, 2.0, 0.02, 2};
  const BottleState s0 = fig46();
  const double t = 0.5;
  const auto r = bottle_simulate(p, s0, f, until(t));
  const Eigen::Vector2d dP = bottle_momentum(p, r.final.state) - bottle_momentum(p, s0);
  const Eigen::Vector2d impulse = Eigen::Vector2d(f.fx, f.fy) * f.duration -
                                  Eigen::Vector2d(0, p.mass() * p.gravity * t);
  EXPECT_LT((dP - impulse).norm(), 1e-10);
}

TEST(BottleSim, Fig46OmegaWithoutAndWithThePush) {
  BottleParams p;
  const auto free = bottle_simulate(p, fig46(), BottleForce{}, until(0.7));
  EXPECT_NEAR(free.final.state.omega, -5.0, 1e-12);
  for (int node = 1; node <= 2; ++node) {
    const BottleForce f{1.0, 0.0, 0.02, node};
    const auto r = bottle_simulate(p, fig46(), f, until(0.7));
    // After the push ω is constant again, so ω(0.7) = ω(τ) of the reduced rotation equation.
    EXPECT_NEAR(r.final.state.omega, omega_after_push(p, fig46(), f), 1e-9) << "node " << node;
    // First-order estimate with θ ≈ θ0 + ω0 t: Δω ≈ (arm F / μL²) ∫ ±sin(θ0 + ω0 t) dt. Its
    // error is at most k ∫ |δθ| dt with k = arm F / μL² and |δθ| <= k t² / 2: k² τ³ / 6.
    const double arm = node == 1 ? p.com_offset() : p.length - p.com_offset();
    const double k = arm * f.fx / p.inertia_com(), th0 = -2.49, w0 = -5.0, tau = f.duration;
    const double integral = (std::cos(th0) - std::cos(th0 + w0 * tau)) / w0;  // ∫ sin
    const double sign = node == 1 ? 1.0 : -1.0;  // node 1 sits behind the COM (−e), node 2 ahead
    const double estimate = w0 + sign * k * integral;
    EXPECT_NEAR(r.final.state.omega, estimate, k * k * tau * tau * tau / 6) << "node " << node;
    EXPECT_GT(std::fabs(r.final.state.omega + 5.0), 0.3);  // the push matters
  }
}

TEST(BottleLandingTime, ClosedFormWithConstantAngle) {
  BottleParams p;
  for (auto integ : {BottleIntegrator::rk4, BottleIntegrator::dopri}) {
    for (double th : {-M_PI / 2, -M_PI / 2 + 0.3, 0.4, 2.0}) {
      BottleState s0;
      s0.x = 0.1; s0.y = 1.0; s0.vx = 0.3; s0.vy = 1.5; s0.theta = th;
      const double floor = -0.2;
      BottleSimOptions o;
      o.integrator = integ;
      o.floor = floor;
      const auto r = bottle_simulate(p, s0, BottleForce{}, o);
      ASSERT_EQ(r.event, BottleEvent::landed);
      // The lowest corner keeps its offset d from node 1; node 1 follows y0 + vy t − g t²/2.
      const double d = bottle_lowest_y(p, s0) - s0.y, g = p.gravity;
      const double t = (s0.vy + std::sqrt(s0.vy * s0.vy + 2 * g * (s0.y + d - floor))) / g;
      EXPECT_NEAR(r.final.t, t, 1e-12) << th;
      EXPECT_NEAR(bottle_lowest_y(p, r.final.state), floor, 1e-12);
    }
  }
}

TEST(BottleLandingTime, RotatingFreeFlightMatchesABruteForceScan) {
  BottleParams p;
  const BottleState s0 = fig46();
  const double floor = -0.5, scan = 1e-7;
  double t_scan = 0;
  while (bottle_lowest_y(p, free_flight(p, s0, t_scan + scan)) > floor) t_scan += scan;
  for (auto integ : {BottleIntegrator::rk4, BottleIntegrator::dopri}) {
    BottleSimOptions o;
    o.integrator = integ;
    o.floor = floor;
    const auto r = bottle_simulate(p, s0, BottleForce{}, o);
    ASSERT_EQ(r.event, BottleEvent::landed);
    EXPECT_GE(r.final.t, t_scan - 1e-12);
    EXPECT_LE(r.final.t, t_scan + scan + 1e-12);
  }
}

TEST(BottleLandingTime, PushedFlightMatchesAFineStepScan) {
  BottleParams p;
  const BottleForce f{1.0, 0.0, 0.02, 1};
  const double floor = -0.4, fine = 1e-6;
  BottleSimOptions o = until(1.0, BottleIntegrator::rk4, fine);
  o.record = true;
  const auto ref = bottle_simulate(p, fig46(), f, o);
  double t_hit = -1;
  for (size_t i = 1; i < ref.rows.size(); ++i)
    if (bottle_lowest_y(p, ref.rows[i].state) <= floor) {
      t_hit = ref.rows[i].t;
      break;
    }
  ASSERT_GT(t_hit, 0);
  BottleSimOptions g;
  g.floor = floor;
  const auto r = bottle_simulate(p, fig46(), f, g);
  ASSERT_EQ(r.event, BottleEvent::landed);
  EXPECT_GT(r.final.t, t_hit - fine - 1e-9);
  EXPECT_LE(r.final.t, t_hit + 1e-9);
}

TEST(BottleImpact, StraightDropLandsUpright) {
  BottleParams p;
  BottleState s0;
  s0.y = 1.0; s0.theta = -M_PI / 2;
  BottleSimOptions o;
  o.floor = 0.0;
  const auto r = bottle_simulate(p, s0, BottleForce{}, o);
  ASSERT_EQ(r.event, BottleEvent::landed);
  const BottleLanding l = bottle_landing(p, r.final.state);
  EXPECT_TRUE(l.base_contact);
  EXPECT_EQ(l.outcome, BottleOutcome::upright);
  EXPECT_EQ(bottle_tilt_outcome(r.final.state, p, 10 * M_PI / 180), BottleOutcome::upright);
}

TEST(BottleImpact, LandingAtSixtyDegreesTopples) {
  BottleParams p;
  for (double sign : {-1.0, 1.0}) {
    BottleState s;
    s.theta = -M_PI / 2 + sign * M_PI / 3;
    s.vy = -3.0;
    const BottleLanding l = bottle_landing(p, s);
    EXPECT_TRUE(l.base_contact);
    EXPECT_FALSE(l.com_inside);
    EXPECT_EQ(l.outcome, BottleOutcome::toppled);
    EXPECT_EQ(bottle_tilt_outcome(s, p, 10 * M_PI / 180), BottleOutcome::toppled);
  }
}

TEST(BottleImpact, StaticTippingAngleIsTheGeometricOne) {
  BottleParams p;
  // At rest on a base corner the COM is over the corner at tan(tilt) = radius / (COM height).
  const double critical = std::atan2(p.radius, p.height - p.com_offset());
  for (double sign : {-1.0, 1.0}) {
    BottleState s;
    s.theta = -M_PI / 2 + sign * (critical - 1e-6);
    EXPECT_EQ(bottle_landing(p, s).outcome, BottleOutcome::upright);
    s.theta = -M_PI / 2 + sign * (critical + 1e-6);
    EXPECT_EQ(bottle_landing(p, s).outcome, BottleOutcome::toppled);
  }
}

TEST(BottleImpact, ConservesAngularMomentumAboutTheCornerAndLosesEnergy) {
  std::mt19937 rng(9);
  int single = 0;
  BottleParams p;
  p.gravity = 0;  // kinetic energy only
  for (int i = 0; i < 200; ++i) {
    BottleState s = random_state(rng);
    const BottleLanding l = bottle_landing(p, s);
    if (l.impacts != 1) continue;  // a flat base landing: FlatBaseLanding below
    ++single;
    const Eigen::Vector2d P = bottle_corners(p, s)[l.corner];
    double before = 0, after = 0, ke_after = 0;
    for (int node = 1; node <= 2; ++node) {
      const double m = node == 1 ? p.m1 : p.m2;
      const Eigen::Vector2d r = bottle_node_position(p, s, node) - P;
      const Eigen::Vector2d v_after = l.omega_after * Eigen::Vector2d(-r.y(), r.x());
      before += m * cross(r, bottle_node_velocity(p, s, node));
      after += m * cross(r, v_after);
      ke_after += 0.5 * m * v_after.squaredNorm();
    }
    EXPECT_NEAR(after, before, 1e-12 * (1 + std::fabs(before)));
    EXPECT_NEAR(ke_after, l.kinetic_after, 1e-12 * (1 + ke_after));
    EXPECT_LE(ke_after, bottle_energy(p, s) * (1 + 1e-12));
  }
  EXPECT_GT(single, 100);
}

// A base landing flat on both corners: a straight drop stands, and so does a slow forward one;
// coming in fast with the bottle's forward spin it pivots on its leading edge (the one ahead of the motion) and, fast enough,
// tips over it; the impulses then never pull on the floor, and no energy is made.
TEST(BottleImpact, FlatBaseLanding) {
  BottleParams p;
  BottleState s;
  s.theta = -M_PI / 2 + 1e-6;  // upright to a micro-radian: both corners within 0.1 mm
  s.vy = -4;
  BottleLanding l = bottle_landing(p, s);
  EXPECT_EQ(l.impacts, 2);
  EXPECT_EQ(l.omega_after, 0);
  EXPECT_EQ(l.outcome, BottleOutcome::upright);
  s.vx = 1;
  s.omega = -6;  // clockwise: the top ahead, as a forward flip lands
  l = bottle_landing(p, s);
  EXPECT_EQ(l.omega_after, 0);  // slow: both corners stay loaded, it stands
  EXPECT_EQ(l.outcome, BottleOutcome::upright);
  for (double vx : {3.0, 5.0}) {
    s.vx = vx;
    l = bottle_landing(p, s);
    const auto c = bottle_corners(p, s);
    const int front = c[2].x() > c[3].x() ? 2 : 3;
    EXPECT_EQ(l.impacts, 2);
    EXPECT_EQ(l.corner, front) << vx;
    EXPECT_LT(l.omega_after, 0) << vx;  // turning forward over the leading edge
    EXPECT_LE(l.kinetic_after, bottle_energy(p, s) - p.mass() * p.gravity * bottle_com(p, s).y() + 1e-12);
    // the answer of an independent estimate: angular momentum about the leading edge, conserved
    const Eigen::Vector2d r = bottle_com(p, s) - c[front];
    const double h = p.inertia_com() * s.omega + p.mass() * cross(r, bottle_com_velocity(p, s));
    EXPECT_NEAR(l.omega_after, h / (p.inertia_com() + p.mass() * r.squaredNorm()), 1e-12);
  }
  EXPECT_EQ(bottle_landing(p, s).outcome, BottleOutcome::toppled);  // 5 m/s: over the edge
}

TEST(BottleImpact, UpsideDownLandsOnItsTopAndTopples) {
  BottleParams p;
  BottleState s;
  s.theta = M_PI / 2;
  s.vy = -1;
  const BottleLanding l = bottle_landing(p, s);
  EXPECT_FALSE(l.base_contact);
  EXPECT_EQ(l.outcome, BottleOutcome::toppled);
}

TEST(BottleImpact, FastRotationCarriesTheComOverTheCorner) {
  BottleParams p;
  BottleState s;
  s.theta = -M_PI / 2 + 0.05;  // slight tilt, COM inside the lower corner
  s.vy = -0.5;
  ASSERT_EQ(bottle_landing(p, s).outcome, BottleOutcome::upright);
  // Strong spin about the COM (COM velocity kept at (0, −0.5)), in the direction that rolls
  // it over the contact corner.
  s.omega = 30;
  const Eigen::Vector2d n(-std::sin(s.theta), std::cos(s.theta));
  s.vx = -p.com_offset() * s.omega * n.x();
  s.vy = -0.5 - p.com_offset() * s.omega * n.y();
  ASSERT_LT((bottle_com_velocity(p, s) - Eigen::Vector2d(0, -0.5)).norm(), 1e-12);
  const BottleLanding l = bottle_landing(p, s);
  EXPECT_TRUE(l.com_inside);
  EXPECT_GT(l.kinetic_after, l.barrier);
  EXPECT_EQ(l.outcome, BottleOutcome::toppled);
}

TEST(BottleErrors, InvalidValuesAreInputErrors) {
  auto code = [](BottleParams p, BottleSimOptions o, BottleState s = BottleState{}) {
    try {
      bottle_simulate(p, s, BottleForce{}, o);
    } catch (const Error& e) {
      return e.code();
    }
    return Exit::ok;
  };
  BottleParams p;
  EXPECT_EQ(code(p, until(0.1)), Exit::ok);
  BottleParams bad = p;
  bad.m1 = -1;
  EXPECT_EQ(code(bad, until(0.1)), Exit::usage);
  bad = p;
  bad.m2 = NAN;
  EXPECT_EQ(code(bad, until(0.1)), Exit::usage);
  bad = p;
  bad.height = 0.1;  // shorter than length
  EXPECT_EQ(code(bad, until(0.1)), Exit::usage);
  EXPECT_EQ(code(p, until(0.1, BottleIntegrator::rk4, -1e-3)), Exit::usage);
  BottleSimOptions none;
  EXPECT_EQ(code(p, none), Exit::usage);
  BottleSimOptions below;
  below.floor = 0.0;  // the default state has node 1 at y = 0, corners below it
  EXPECT_EQ(code(p, below), Exit::usage);
}
