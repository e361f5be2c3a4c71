// hedgehog-query's library: the four matchers agree; every returned throw, re-flown by this
// test's own path (KDL's solvers called directly, its own ballistic and drag flight), lands
// within 1 mm; far targets are unreachable; direct finds a subset of expanded's targets; the
// mobile method's base position is consistent with its throw; mismatched files are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "throwkit/brt/brt.hpp"
#include "throwkit/brt/brt_file.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/hedgehog/hedgehog_build.hpp"
#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/query/match_bounds.hpp"
#include "throwkit/query/throw_query.hpp"
#include "throwkit/query/throw_solver.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"

namespace {

using namespace throwkit;
using query::Matcher;
using query::Method;

const std::string kDir = "/tmp/tk_test_query_" + std::to_string(::getpid());

RobotSetup& panda() {
  static RobotSetup r = load_robot_with_profile(std::string(THROWKIT_SHARE_DIR) + "/robots/panda.urdf",
                                                std::string(THROWKIT_SHARE_DIR) + "/robots/panda.limits", "", "");
  return r;
}

// A coarse hedgehog of the shipped Panda, without the Cartesian cap (written and read back).
MappedHedgehog hedgehog(HedgehogKind kind) {
  HedgehogOptions o;
  o.grid.kind = kind;
  o.grid.d = GridAxis{0, 0.1, 13};
  o.grid.z = GridAxis{0, 0.1, 13};
  o.grid.phi = GridAxis{-M_PI / 2, M_PI / 6, 7};
  o.grid.gamma = GridAxis{20 * M_PI / 180, 10 * M_PI / 180, 6};
  o.dq = 0.4;
  o.cartesian_limit = false;
  o.threads = 2;
  const HedgehogSetup setup = prepare_hedgehog(panda().robot, panda().profile.cart_speed_max, o);
  const Hedgehog h = build_hedgehog(setup, o);
  ::mkdir(kDir.c_str(), 0755);
  const std::string path = kDir + "/hh_" + kind_name(kind) + ".tkb";
  write_hedgehog(path, h, hedgehog_metadata(o, setup, panda().robot, panda().limits_path), panda().robot.joint_names());
  return map_hedgehog(path);
}

brt::BrtFile brt_file(double drag, const std::string& name, double vr_max = 4.0) {
  brt::Params p;
  p.land_vr = {0.1, 0.1, vr_max};
  p.land_vz = {-8.0, 0.1, -0.5};
  p.drag = drag;
  const brt::Result r = brt::generate(p);
  ::mkdir(kDir.c_str(), 0755);
  const std::string path = kDir + "/" + name;
  brt::make_writer(p, r, "test").write(path);
  return brt::read_brt(path);
}

query::ThrowLimits limits() {
  query::ThrowLimits l;
  l.q_min = panda().robot.limits().q_min;
  l.q_max = panda().robot.limits().q_max;
  l.dq_max = panda().robot.limits().dq_max;
  return l;
}

// The same with the default build's caps (1.7 m/s, 2.5 rad/s).
query::ThrowLimits capped_limits() {
  query::ThrowLimits l = limits();
  l.speed_cap = 1.7;
  l.rotation_cap = 2.5;
  return l;
}

query::ThrowSolver gravity_solver(const RevoluteChain& chain, const query::ThrowLimits& lim) {
  return query::ThrowSolver(chain, lim, flight::Model{9.81, 0, flight::kDefaultTolerance}, chain.links()[0].t.head<2>());
}

std::vector<Eigen::Vector3d> random_targets(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-2, 2), z(-1.5, 0.8);
  std::vector<Eigen::Vector3d> t;
  for (int i = 0; i < n; ++i) t.emplace_back(xy(rng), xy(rng), z(rng));
  return t;
}

// The test's own re-flight: KDL's solvers directly for the tip and its velocity, then the
// flight in closed form (drag 0) or by its own fixed-step RK4 (drag > 0) to the box height.
double own_landing_error(const query::QueryThrow& t, const Eigen::Vector3d& target, double g, double drag,
                         Eigen::Vector3d* tip = nullptr) {
  const KDL::Chain& chain = panda().robot.chain();
  KDL::JntArray q(chain.getNrOfJoints());
  for (unsigned i = 0; i < q.rows(); ++i) q(i) = t.q(i);
  KDL::Frame f;
  KDL::ChainFkSolverPos_recursive(chain).JntToCart(q, f);
  KDL::Jacobian J(chain.getNrOfJoints());
  KDL::ChainJntToJacSolver(chain).JntToJac(q, J);
  Eigen::Vector3d p(f.p.x(), f.p.y(), f.p.z()), v = Eigen::Vector3d::Zero();
  for (unsigned i = 0; i < q.rows(); ++i) v += Eigen::Vector3d(J(0, i), J(1, i), J(2, i)) * t.dq(i);
  p.head<2>() += t.base;  // mobile: the base stands there
  if (tip) *tip = p;
  const double h = p.z() - target.z();
  Eigen::Vector2d land;
  if (drag == 0) {
    const double T = (v.z() + std::sqrt(v.z() * v.z() + 2 * g * h)) / g;
    land = p.head<2>() + v.head<2>() * T;
  } else {
    Eigen::Matrix<double, 6, 1> x;
    x << p, v;
    auto f6 = [&](const Eigen::Matrix<double, 6, 1>& s) {
      Eigen::Matrix<double, 6, 1> d;
      const double sp = s.tail<3>().norm();
      d << s.tail<3>(), -drag * sp * s.tail<3>();
      d(5) -= g;
      return d;
    };
    const double dt = 1e-4;
    Eigen::Matrix<double, 6, 1> prev = x;
    for (int k = 0; k < 200000 && !(x(2) < target.z() && x(5) < 0); ++k) {
      prev = x;
      const auto k1 = f6(x), k2 = f6(x + dt / 2 * k1), k3 = f6(x + dt / 2 * k2), k4 = f6(x + dt * k3);
      x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const double a = (prev(2) - target.z()) / (prev(2) - x(2));  // linear in the last 0.1 ms
    land = prev.head<2>() + a * (x.head<2>() - prev.head<2>());
  }
  return (land - target.head<2>()).norm();
}

query::ThrowQuery make_query(const MappedHedgehog& hh, const brt::BrtFile& b, Method m, Matcher match = Matcher::indexed,
                             bool all = false) {
  query::QueryOptions o;
  o.method = m;
  o.matcher = match;
  o.all = all;
  return query::ThrowQuery(hh.view, b, panda().robot, limits(), o);
}

class QueryTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fixed_ = new MappedHedgehog(hedgehog(HedgehogKind::fixed));
    mobile_ = new MappedHedgehog(hedgehog(HedgehogKind::mobile));
    brt_ = new brt::BrtFile(brt_file(0, "brt.tkb"));
  }
  static void TearDownTestSuite() {
    delete fixed_;
    delete mobile_;
    delete brt_;
    std::system(("rm -rf " + kDir).c_str());
  }
  // A drag 0.1 BRT, made the first time a test needs it.
  static const brt::BrtFile& drag_brt() {
    static const brt::BrtFile drag = brt_file(0.1, "brt_drag.tkb");
    return drag;
  }
  static MappedHedgehog* fixed_;
  static MappedHedgehog* mobile_;
  static brt::BrtFile* brt_;
};
MappedHedgehog* QueryTest::fixed_ = nullptr;
MappedHedgehog* QueryTest::mobile_ = nullptr;
brt::BrtFile* QueryTest::brt_ = nullptr;

TEST_F(QueryTest, FourMatchersReturnTheSameCandidates) {
  for (Method m : {Method::expanded, Method::direct, Method::mobile}) {
    const MappedHedgehog& hh = m == Method::expanded ? *fixed_ : *mobile_;
    std::vector<query::ThrowQuery> qs;
    for (Matcher k : {Matcher::iterative, Matcher::sorted, Matcher::vectorized, Matcher::indexed})
      qs.push_back(make_query(hh, *brt_, m, k));
    int64_t total = 0;
    for (const auto& t : random_targets(m == Method::mobile ? 4 : 25, 11)) {
      const auto ref = qs[0].match_all(t);
      total += static_cast<int64_t>(ref.size());
      for (size_t k = 1; k < qs.size(); ++k) {
        const auto got = qs[k].match_all(t);
        ASSERT_EQ(got.size(), ref.size()) << "matcher " << k << " method " << static_cast<int>(m);
        for (size_t i = 0; i < ref.size(); ++i) {
          EXPECT_EQ(got[i].slot, ref[i].slot);
          EXPECT_EQ(got[i].row, ref[i].row);
          EXPECT_EQ(got[i].v, ref[i].v);
          EXPECT_EQ(got[i].pairs, ref[i].pairs);
        }
      }
    }
    EXPECT_GT(total, 0) << "no candidate at all: the comparison would be empty";
  }
}

TEST_F(QueryTest, BestOnlyMatchFindsTheSameBestStates) {
  const HedgehogView& h = fixed_->view;
  const query::BrtIndex index(brt_->states, brt_->rows, h.grid.z, h.grid.gamma, query::BrtBinning{});
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  int64_t matched = 0;
  for (int round = 0; round < 40; ++round) {
    const double z_B = -1.5 + 2 * u(rng);
    std::vector<query::SlotQuery> qs;
    for (int k = 0; k < 200; ++k) {
      query::SlotQuery q;
      q.slot = k;
      q.iz = static_cast<int64_t>(u(rng) * h.grid.z.count) % h.grid.z.count;
      q.ig = static_cast<int64_t>(u(rng) * h.grid.gamma.count) % h.grid.gamma.count;
      const double r = 3 * u(rng);
      q.dist_lo = r - 0.05, q.dist_hi = r + 0.05;
      q.v_below = 1 + 3 * u(rng);
      qs.push_back(q);
    }
    const auto all = query::match(Matcher::indexed, index, z_B, qs);
    const auto best = query::match_best(index, z_B, qs);
    ASSERT_EQ(best.size(), all.size());
    for (size_t i = 0; i < all.size(); ++i) {
      EXPECT_EQ(best[i].slot, all[i].slot);
      EXPECT_EQ(best[i].row, all[i].row);
      EXPECT_EQ(best[i].v, all[i].v);
      EXPECT_EQ(best[i].dist, all[i].dist);
      EXPECT_LE(best[i].pairs, all[i].pairs);
    }
    matched += static_cast<int64_t>(all.size());
  }
  EXPECT_GT(matched, 100) << "too few matches for the comparison to mean anything";
}

// The slot prefilter's speed bound (match_bounds.hpp) against the BRT states it speaks for:
// never above the slowest state of a (pitch cell, distance window, drop) box, for a gravity
// and a drag BRT, and (gravity) close enough to it to prune.
TEST_F(QueryTest, SlotSpeedBoundNeverPrunesAMatchingState) {
  const HedgehogView& h = fixed_->view;
  for (const brt::BrtFile* b : {static_cast<const brt::BrtFile*>(brt_), &drag_brt()}) {
    const query::BrtIndex index(b->states, b->rows, h.grid.z, h.grid.gamma, query::BrtBinning{});
    std::mt19937 rng(23);
    std::uniform_real_distribution<double> u(0, 1);
    int checked = 0, pruned = 0;
    for (int round = 0; round < 400; ++round) {
      const int64_t ig = static_cast<int64_t>(u(rng) * h.grid.gamma.count) % h.grid.gamma.count;
      const auto [lo, hi] = index.pitch_range(ig);
      const query::PitchBand band = query::PitchBand::of(lo, hi);
      const double r = 0.2 + 2.8 * u(rng), r_lo = r - 0.05, r_hi = r + 0.05, dz = -1 + 2.5 * u(rng);
      double slowest = INFINITY;
      for (const auto& e : index.states(ig))
        if (e.dist > r_lo && e.dist < r_hi && e.dz <= dz) slowest = std::min(slowest, e.v);
      if (!std::isfinite(slowest)) continue;
      ++checked;
      EXPECT_TRUE(query::may_be_slower(band, slowest * (1 + 1e-12), b->gravity, r_lo, r_hi, dz))
          << "pitch cell " << ig << " r " << r << " dz " << dz << " slowest " << slowest;
      if (!query::may_be_slower(band, 0.9 * slowest, b->gravity, r_lo, r_hi, dz)) ++pruned;
    }
    EXPECT_GT(checked, 150) << b->dynamics;
    // Drag raises the states' speeds above the gravity bound: it stays valid but prunes less.
    if (b->drag == 0) {
      EXPECT_GT(pruned, checked / 2) << "the bound should be within 10% of the slowest state";
    }
  }
}

// The palm prefilter (match_bounds.hpp's into_palm, with the hand's z axis from this test's
// own KDL forward kinematics): a direction it rules out never gives a throw, and it rules out
// some of those the solver drops.
TEST_F(QueryTest, PalmPrefilterOnlyRulesOutThrowsTheSolverDrops) {
  const RevoluteChain chain = RevoluteChain::from_kdl(panda().robot.chain());
  query::ThrowSolver solver = gravity_solver(chain, limits());
  const HedgehogView& v = fixed_->view;
  const int n = v.dof;
  const Eigen::Vector2d axis = chain.links()[0].t.head<2>();
  const double slack = 0.5 * v.grid.gamma.step;
  KDL::ChainFkSolverPos_recursive fk(panda().robot.chain());
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(0, 1);
  int ruled_out = 0, solved = 0;
  for (int64_t row = 0; row < v.configs_count; row += 5) {
    KDL::JntArray q(n);
    for (int i = 0; i < n; ++i) q(i) = v.configs[row * n + i];
    KDL::Frame f;
    fk.JntToCart(q, f);
    const Eigen::Vector2d er = (Eigen::Vector2d(f.p.x(), f.p.y()) - axis).normalized();
    const KDL::Vector hz = f.M.UnitZ();
    const double z[3] = {hz.x() * er.x() + hz.y() * er.y(), -hz.x() * er.y() + hz.y() * er.x(), hz.z()};
    for (int k = 0; k < 6; ++k) {
      const double phi = v.grid.phi.value(static_cast<int64_t>(u(rng) * v.grid.phi.count) % v.grid.phi.count);
      const double gam = v.grid.gamma.value(static_cast<int64_t>(u(rng) * v.grid.gamma.count) % v.grid.gamma.count);
      const bool palm = query::into_palm(z, std::cos(phi), std::sin(phi), std::cos(gam - slack), std::sin(gam - slack),
                                         std::cos(gam + slack), std::sin(gam + slack));
      const Eigen::Vector3d target(-2 + 4 * u(rng), -2 + 4 * u(rng), -1 + 1.5 * u(rng));
      query::Throw t;
      query::Drop why = query::Drop::geometry;
      const bool ok = solver.solve(&v.configs[row * n], target, phi, gam, query::Aim::turn_joint1, slack, t, &why);
      solved += ok;
      if (palm) {
        ++ruled_out;
        EXPECT_FALSE(ok) << "row " << row << " phi " << phi << " gamma " << gam;
      }
    }
  }
  EXPECT_GT(solved, 20);
  EXPECT_GT(ruled_out, 20) << "too few directions into the palm for the check to mean anything";
}

// With lowest_peak = false the solver hands back a throw within every limit, and lower_peak
// then gives the joint velocity the default solve gives (the same lowest peak ratio).
TEST_F(QueryTest, DeferredLowestPeakMatchesTheDefaultSolve) {
  const RevoluteChain chain = RevoluteChain::from_kdl(panda().robot.chain());
  const query::ThrowLimits lim = capped_limits();
  query::ThrowSolver a = gravity_solver(chain, lim), b = gravity_solver(chain, lim);
  const HedgehogView& v = fixed_->view;
  const int n = v.dof;
  const auto targets = random_targets(20, 43);
  int deferred = 0;
  for (int64_t row = 0; row < v.configs_count; row += 3) {
    for (const auto& t : targets) {
      query::Throw ta, tb;
      query::Drop wa = query::Drop::geometry, wb = query::Drop::geometry;
      const bool oa = a.solve(&v.configs[row * n], t, 0.0, 0.6, query::Aim::turn_joint1, 0.04, ta, &wa);
      const bool ob = b.solve(&v.configs[row * n], t, 0.0, 0.6, query::Aim::turn_joint1, 0.04, tb, &wb, nullptr, false);
      ASSERT_EQ(oa, ob) << "row " << row;
      if (!oa) continue;
      EXPECT_EQ(ta.margin, tb.margin);
      EXPECT_TRUE(ta.peak_lowest);
      if (tb.peak_lowest) {
        EXPECT_LT((ta.dq - tb.dq).cwiseAbs().maxCoeff(), 1e-12);
        continue;
      }
      ++deferred;
      Eigen::Matrix<double, 6, Eigen::Dynamic> J6(6, n);
      Eigen::Vector3d p;
      chain.jacobian(tb.q.data(), p, J6);
      // Before lower_peak: every limit holds already.
      EXPECT_LT((J6.topRows<3>() * tb.dq - tb.velocity).norm(), 1e-9);
      EXPECT_LE((J6.bottomRows<3>() * tb.dq).norm(), lim.rotation_cap * (1 + 1e-9));
      EXPECT_LE(tb.peak_dq_ratio, 1 + 1e-9);
      ASSERT_TRUE(b.lower_peak(tb));
      EXPECT_TRUE(tb.peak_lowest);
      EXPECT_NEAR(tb.peak_dq_ratio, ta.peak_dq_ratio, 1e-9) << "row " << row;
      EXPECT_LT((J6.topRows<3>() * tb.dq - tb.velocity).norm(), 1e-9);
      EXPECT_LE((J6.bottomRows<3>() * tb.dq).norm(), lim.rotation_cap * (1 + 1e-9));
    }
  }
  EXPECT_GT(deferred, 5) << "too few rotation-capped throws for the comparison to mean anything";
}

// A target's throws depend on it alone: planned after other targets (the rotation-capped LP's
// warm starts and proofs left behind) or first, they are the same numbers.
TEST_F(QueryTest, ThrowsDoNotDependOnTheTargetsPlannedBefore) {
  const query::ThrowLimits lim = capped_limits();  // exercises the boxed LP and its history
  query::QueryOptions o;
  auto a = query::ThrowQuery(fixed_->view, *brt_, panda().robot, lim, o);
  auto b = query::ThrowQuery(fixed_->view, *brt_, panda().robot, lim, o);
  const auto ts = random_targets(40, 23);
  std::vector<query::TargetResult> forward;
  for (const auto& t : ts) forward.push_back(a.plan(t));
  int compared = 0;
  for (size_t i = ts.size(); i-- > 0;) {
    const auto r = b.plan(ts[i]);
    ASSERT_EQ(r.status, forward[i].status) << "target " << i;
    ASSERT_EQ(r.throws.size(), forward[i].throws.size());
    for (size_t k = 0; k < r.throws.size(); ++k) {
      EXPECT_EQ(r.throws[k].q, forward[i].throws[k].q) << "target " << i;
      EXPECT_EQ(r.throws[k].dq, forward[i].throws[k].dq) << "target " << i;
      ++compared;
    }
  }
  EXPECT_GE(compared, 5);
}

TEST_F(QueryTest, PlansAgreeAcrossMatchers) {
  auto a = make_query(*fixed_, *brt_, Method::expanded, Matcher::iterative);
  auto b = make_query(*fixed_, *brt_, Method::expanded, Matcher::indexed);
  for (const auto& t : random_targets(30, 5)) {
    const auto ra = a.plan(t), rb = b.plan(t);
    ASSERT_EQ(ra.status, rb.status);
    if (ra.throws.empty()) continue;
    // The indexed matcher searches cells best-first, the others see every cell: the best throw
    // may come from a different slot, but both must be verified throws of this target.
    EXPECT_LE(ra.throws[0].land_err, 1e-3);
    EXPECT_LE(rb.throws[0].land_err, 1e-3);
  }
}

TEST_F(QueryTest, EveryThrowLandsWithin1mmByAnIndependentPath) {
  auto q = make_query(*fixed_, *brt_, Method::expanded, Matcher::indexed, true);
  const auto& lim = limits();
  int reached = 0, throws = 0;
  for (const auto& t : random_targets(60, 3)) {
    const auto r = q.plan(t);
    if (r.status != query::Status::ok) continue;
    ++reached;
    for (const auto& th : r.throws) {
      ++throws;
      EXPECT_LE(own_landing_error(th, t, 9.81, 0), 1e-3) << t.transpose();
      for (int i = 0; i < 7; ++i) {
        EXPECT_GE(th.q(i), lim.q_min(i) - 1e-12);
        EXPECT_LE(th.q(i), lim.q_max(i) + 1e-12);
        EXPECT_LE(std::fabs(th.dq(i)), lim.dq_max(i) * (1 + 1e-9));
      }
      EXPECT_GE(th.margin, -1e-12);
      EXPECT_LE(th.peak_dq_ratio, 1 + 1e-9);
    }
  }
  EXPECT_GT(reached, 20) << "too few targets reached for the check to mean anything";
  EXPECT_GT(throws, reached);
}

// With the Cartesian caps: every throw keeps the tip speed and rotation rate within them, by
// KDL's Jacobian, and lands within 1 mm; some need the rotation-boxed LP (a component of the
// angular velocity on the box's face cap/sqrt(3)) and some candidates are refused by it.
TEST_F(QueryTest, CappedThrowsKeepBothCapsByAnIndependentPath) {
  auto q = query::ThrowQuery(fixed_->view, *brt_, panda().robot, capped_limits(), query::QueryOptions());
  const KDL::Chain& chain = panda().robot.chain();
  int reached = 0, on_box_face = 0, refused = 0;
  for (const auto& t : random_targets(150, 31)) {
    const auto r = q.plan(t);
    refused += r.drops[static_cast<int>(query::Drop::rotation_speed)];
    if (r.status != query::Status::ok) continue;
    ++reached;
    const auto& th = r.throws[0];
    EXPECT_LE(own_landing_error(th, t, 9.81, 0), 1e-3) << t.transpose();
    KDL::JntArray qk(chain.getNrOfJoints());
    for (unsigned i = 0; i < qk.rows(); ++i) qk(i) = th.q(i);
    KDL::Jacobian J(chain.getNrOfJoints());
    KDL::ChainJntToJacSolver(chain).JntToJac(qk, J);
    Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
    for (unsigned i = 0; i < qk.rows(); ++i)
      for (int k = 0; k < 6; ++k) twist(k) += J(k, i) * th.dq(i);
    EXPECT_LE(twist.head<3>().norm(), 1.7 * (1 + 1e-9)) << t.transpose();
    EXPECT_LE(twist.tail<3>().norm(), 2.5 * (1 + 1e-9)) << t.transpose();
    if (std::fabs(twist.tail<3>().cwiseAbs().maxCoeff() - 2.5 / std::sqrt(3.0)) < 1e-9) ++on_box_face;
  }
  EXPECT_GT(reached, 10);
  EXPECT_GT(on_box_face, 0) << "no throw needed the rotation-boxed LP: the test does not exercise it";
  EXPECT_GT(refused, 0) << "no candidate was refused by the rotation cap";
}

// The solver given what the hedgehog already knows of a configuration (its stored tip, its cos
// and sin) finds the throws it finds computing them itself.
TEST_F(QueryTest, SolverGivenKnownFactsFindsTheSameThrows) {
  const RevoluteChain chain = RevoluteChain::from_kdl(panda().robot.chain());
  query::ThrowSolver a = gravity_solver(chain, capped_limits()), b = gravity_solver(chain, capped_limits());
  const HedgehogView& v = fixed_->view;
  const int n = v.dof;
  const auto targets = random_targets(20, 41);
  int solved = 0, compared = 0;
  for (int64_t row = 0; row < v.configs_count; row += 7) {
    const double* q = &v.configs[row * n];
    query::ConfigFacts known;
    known.tip = Eigen::Vector3d(v.tip_pos[row * 3], v.tip_pos[row * 3 + 1], v.tip_pos[row * 3 + 2]);
    std::vector<double> cs(2 * n);
    for (int i = 0; i < n; ++i) cs[2 * i] = std::cos(q[i]), cs[2 * i + 1] = std::sin(q[i]);
    known.cos_sin = cs.data();
    for (const auto& t : targets) {
      query::Throw ta, tb;
      query::Drop wa = query::Drop::geometry, wb = query::Drop::geometry;
      const bool oa = a.solve(q, t, 0.0, 0.6, query::Aim::turn_joint1, 0.04, ta, &wa);
      const bool ob = b.solve(q, t, 0.0, 0.6, query::Aim::turn_joint1, 0.04, tb, &wb, &known);
      ++compared;
      ASSERT_EQ(oa, ob) << "row " << row;
      if (!oa) {
        EXPECT_EQ(wa, wb);
        continue;
      }
      ++solved;
      EXPECT_LT((ta.q - tb.q).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT((ta.dq - tb.dq).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((ta.velocity - tb.velocity).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(solved, 5) << "too few throws for the comparison to mean anything";
}

TEST_F(QueryTest, DragThrowsLandWithin1mm) {
  auto q = make_query(*fixed_, drag_brt(), Method::expanded);
  int reached = 0;
  for (const auto& t : random_targets(15, 8)) {
    const auto r = q.plan(t);
    if (r.status != query::Status::ok) continue;
    ++reached;
    EXPECT_LE(own_landing_error(r.throws[0], t, 9.81, 0.1), 1e-3) << t.transpose();
    EXPECT_GT(own_landing_error(r.throws[0], t, 9.81, 0), 1e-4) << "drag made no difference";
  }
  EXPECT_GT(reached, 3);
}

// Boxes at 0.8-1.2 m, above most releases, where a flight's top may only just reach the box
// height: the drag solver never hands the checker a throw that misses (its shooting once
// closed on the range's jump where the flight stops reaching that height and returned it).
TEST_F(QueryTest, DragSolverNeverHandsTheCheckerAMiss) {
  auto q = make_query(*fixed_, drag_brt(), Method::expanded);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> xy(-1.5, 1.5), z(0.8, 1.2);
  int reached = 0;
  for (int i = 0; i < 80; ++i) {
    const Eigen::Vector3d t(xy(rng), xy(rng), z(rng));
    const auto r = q.plan(t);
    EXPECT_EQ(r.drops[static_cast<int>(query::Drop::verification)], 0) << t.transpose();
    reached += r.status == query::Status::ok;
  }
  EXPECT_GT(reached, 10);
}

// A slot with a speed but no configuration (a file the reader accepts: -1 is "empty") is never
// thrown from: planning reads no configuration row -1 (ASan in CI would see it) and every throw
// comes from a slot that has one.
TEST_F(QueryTest, SlotsWithoutAConfigurationAreNeverUsed) {
  HedgehogView v = fixed_->view;
  std::vector<int32_t> rows(v.config_row, v.config_row + v.slots);
  int64_t emptied = 0;
  for (int64_t s = 0; s < v.slots; s += 2)
    if (v.vmax[s] > 0 && rows[s] >= 0) rows[s] = -1, ++emptied;
  v.config_row = rows.data();
  query::ThrowQuery q(v, *brt_, panda().robot, capped_limits(), query::QueryOptions());
  int reached = 0;
  for (const auto& t : random_targets(40, 37)) {
    const auto r = q.plan(t);
    if (r.status != query::Status::ok) continue;
    ++reached;
    for (const auto& th : r.throws) {
      EXPECT_GE(rows[th.slot], 0) << "slot " << th.slot;
      EXPECT_LE(own_landing_error(th, t, 9.81, 0), 1e-3);
    }
  }
  EXPECT_GT(emptied, 100);
  EXPECT_GT(reached, 5);
}

TEST_F(QueryTest, FarTargetsAreUnreachableAndBadTargetsInvalid) {
  auto q = make_query(*fixed_, *brt_, Method::expanded);
  for (const Eigen::Vector3d& t : {Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(0, -10, 0.2), Eigen::Vector3d(7, 7, -1)}) {
    const auto r = q.plan(t);
    EXPECT_EQ(r.status, query::Status::unreachable);
    EXPECT_FALSE(r.reason.empty());
    EXPECT_TRUE(r.throws.empty());
  }
  EXPECT_EQ(q.plan(Eigen::Vector3d(NAN, 0, 0)).status, query::Status::invalid);
  EXPECT_EQ(q.plan(Eigen::Vector3d(1e6, 0, 0)).status, query::Status::invalid);
}

TEST_F(QueryTest, DirectReachesASubsetOfExpanded) {
  auto e = make_query(*fixed_, *brt_, Method::expanded);
  auto d = make_query(*mobile_, *brt_, Method::direct);
  int n_e = 0, n_d = 0, d_only = 0;
  for (const auto& t : random_targets(150, 21)) {
    const bool re = e.plan(t).status == query::Status::ok;
    const auto rd = d.plan(t);
    n_e += re;
    n_d += rd.status == query::Status::ok;
    d_only += rd.status == query::Status::ok && !re;
    if (rd.status == query::Status::ok) {
      EXPECT_LE(own_landing_error(rd.throws[0], t, 9.81, 0), 1e-3);
    }
  }
  std::printf("direct vs expanded on 150 random targets: direct %d, expanded %d, direct only %d\n", n_d, n_e, d_only);
  EXPECT_GT(n_e, n_d);
  EXPECT_EQ(d_only, 0);
}

TEST_F(QueryTest, MobileBasePositionIsConsistentWithItsThrow) {
  auto q = make_query(*mobile_, *brt_, Method::mobile);
  int reached = 0;
  for (const auto& t : random_targets(6, 4)) {
    const auto r = q.plan(t);
    if (r.status != query::Status::ok) continue;
    ++reached;
    const auto& th = r.throws[0];
    Eigen::Vector3d tip;
    EXPECT_LE(own_landing_error(th, t, 9.81, 0, &tip), 1e-3);
    EXPECT_LE((tip - th.release).norm(), 1e-9) << "release is reported in the world frame";
    EXPECT_NEAR(th.travel, th.base.norm(), 1e-12);
  }
  EXPECT_GT(reached, 2);
}

TEST_F(QueryTest, MismatchedFilesAreRefused) {
  EXPECT_THROW(make_query(*mobile_, *brt_, Method::expanded), Error);
  EXPECT_THROW(make_query(*fixed_, *brt_, Method::direct), Error);
  try {
    make_query(*fixed_, *brt_, Method::mobile);
    FAIL() << "mobile method on a fixed hedgehog";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    EXPECT_NE(std::string(e.what()).find("fixed"), std::string::npos) << e.what();
  }
  // A BRT of states all faster than any slot cannot match.
  brt::Params p;
  p.land_vr = {9, 0.5, 10};
  p.land_vz = {-12, 0.5, -10};
  p.horizon = 0.2;
  const std::string path = kDir + "/fast.tkb";
  brt::make_writer(p, brt::generate(p), "test").write(path);
  const brt::BrtFile fast = brt::read_brt(path);
  try {
    make_query(*fixed_, fast, Method::expanded);
    FAIL() << "a BRT that cannot match was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    EXPECT_NE(std::string(e.what()).find("cannot match"), std::string::npos) << e.what();
  }
}

}  // namespace
