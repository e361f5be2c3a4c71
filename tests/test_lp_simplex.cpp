// LpSimplex against GLPK on random problems of the hedgehog's sizes, plus warm start, basis
// transfer, anti-cycling, allocation-free solve and input checks.
#include "throwkit/lp/lp_simplex.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include "alloc_counter.hpp"
#include "lp_glpk_reference.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/lp/farkas.hpp"

using namespace throwkit;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxRows = 8, kMaxCols = 10;

// Case count: THROWKIT_LP_CASES overrides the default.
int case_count(int fallback) {
  const char* s = std::getenv("THROWKIT_LP_CASES");
  return s ? std::max(1, std::atoi(s)) : fallback;
}

enum class Kind { bounded, infinite_bounds, infeasible, degenerate, count };

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(unsigned long long seed) : rng(seed) {}
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); }
  bool chance(double p) { return uni(0.0, 1.0) < p; }
  double gauss() { return std::normal_distribution<double>(0.0, 1.0)(rng); }
};

// A random problem with 3-6 equality rows, sometimes 1-2 inequality rows, 7-10 columns.
LpProblem random_problem(Gen& g, Kind kind) {
  const int m_eq = g.integer(3, 6);
  const int m_in = g.chance(0.35) ? g.integer(1, 2) : 0;
  const int m = m_eq + m_in, n = g.integer(7, 10);
  const bool integral = kind == Kind::degenerate;
  LpProblem p(m, n);
  for (int i = 0; i < m; ++i) {
    p.sense[static_cast<std::size_t>(i)] = i < m_eq ? RowSense::eq : (g.chance(0.5) ? RowSense::le : RowSense::ge);
    for (int j = 0; j < n; ++j)
      p.A(i, j) = integral ? g.integer(-2, 2) : (g.chance(0.15) ? 0.0 : g.gauss());
  }
  Eigen::VectorXd x0(n);
  for (int j = 0; j < n; ++j) {
    double l, u;
    if (kind == Kind::infinite_bounds) {
      const int t = g.integer(0, 3);
      l = (t == 0 || t == 2) ? -kInf : -g.uni(0.0, 2.0);
      u = (t == 0 || t == 1) ? kInf : g.uni(0.0, 2.0);
    } else if (kind == Kind::degenerate) {
      l = -g.integer(0, 2);
      u = g.chance(0.1) ? l : g.integer(0, 2);
    } else if (kind == Kind::infeasible) {
      l = -1.0;
      u = 1.0;
    } else {
      l = -g.uni(0.0, 2.0);
      u = g.uni(0.0, 2.0);
      if (g.chance(0.1)) l = u;  // fixed column
    }
    p.lower[j] = l;
    p.upper[j] = u;
    const double lo = std::isinf(l) ? (std::isinf(u) ? -3.0 : u - 3.0) : l;
    const double hi = std::isinf(u) ? lo + 3.0 : u;
    if (kind == Kind::degenerate)  // vertices and zeros: many basics sit at bounds
      x0[j] = g.chance(0.5) ? std::min(std::max(0.0, l), u) : (g.chance(0.5) ? l : u);
    else
      x0[j] = g.uni(lo, hi);
    p.c[j] = integral ? g.integer(-1, 1) : g.gauss();
  }
  p.b = p.A * x0;
  for (int i = m_eq; i < m; ++i) {
    const double slack = kind == Kind::degenerate ? 0.0 : g.uni(0.0, 1.0);
    p.b[i] += p.sense[static_cast<std::size_t>(i)] == RowSense::le ? slack : -slack;
  }
  if (kind == Kind::degenerate && g.chance(0.5)) {  // duplicate a row (consistent) to make A rank-deficient
    const int i = g.integer(0, m_eq - 1), k = (i + 1) % m_eq;
    p.A.row(k) = p.A.row(i);
    p.b[k] = p.b[i];
  }
  if (kind == Kind::infeasible) {
    const int i = g.integer(0, m_eq - 1);
    const int how = g.integer(0, 2);
    if (how == 0) {  // out of reach of the box |x| <= 1
      p.b[i] = (p.A.row(i).cwiseAbs().sum() + g.uni(0.1, 1.0)) * (g.chance(0.5) ? 1.0 : -1.0);
    } else if (how == 1) {  // two copies of a row with different right-hand sides
      const int k = (i + 1) % m_eq;
      p.A.row(k) = p.A.row(i);
      p.b[k] = p.b[i] + g.uni(0.1, 1.0);
    } else {  // a random right-hand side: GLPK decides
      for (int r = 0; r < m_eq; ++r) p.b[r] = 3.0 * g.gauss();
    }
  }
  return p;
}

// Rows and bounds hold at x (independent of GLPK).
void expect_feasible(const LpProblem& p, const Eigen::VectorXd& x, const std::string& what) {
  const Eigen::VectorXd ax = p.A * x;
  for (int i = 0; i < p.rows(); ++i) {
    const RowSense s = p.sense.empty() ? RowSense::eq : p.sense[static_cast<std::size_t>(i)];
    const double r = ax[i] - p.b[i];
    const double tol = 1e-9 * (1.0 + std::abs(p.b[i]));
    if (s == RowSense::eq) {
      EXPECT_LE(std::abs(r), tol) << what << " row " << i;
    } else if (s == RowSense::le) {
      EXPECT_LE(r, tol) << what << " row " << i;
    } else {
      EXPECT_GE(r, -tol) << what << " row " << i;
    }
  }
  for (int j = 0; j < p.cols(); ++j) {
    EXPECT_GE(x[j], p.lower[j] - 1e-9 * (1.0 + std::abs(p.lower[j]))) << what << " x" << j;
    EXPECT_LE(x[j], p.upper[j] + 1e-9 * (1.0 + std::abs(p.upper[j]))) << what << " x" << j;
  }
}

bool same_objective(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

// Run with the default rule (Dantzig, Bland after stalls) and with Bland's rule throughout, so
// the anti-cycling path is itself checked against GLPK.
class RandomVsGlpk : public ::testing::TestWithParam<int> {};

TEST_P(RandomVsGlpk, SameStatusAndObjective) {
  const int cases = case_count(12000);
  Gen g(20240611);
  LpOptions opt;
  opt.bland_after = GetParam();
  LpSimplex solver(kMaxRows, kMaxCols, opt);
  int by_status[4] = {0, 0, 0, 0};
  int degenerate_steps_seen = 0, failures = 0;
  for (int t = 0; t < cases && failures < 20; ++t) {
    const Kind kind = static_cast<Kind>(t % static_cast<int>(Kind::count));
    const LpProblem p = random_problem(g, kind);
    const auto ref = lp_test::glpk_solve(p);
    ASSERT_TRUE(ref.ok) << "GLPK failed on case " << t;
    const LpResult r = solver.solve(p, false);
    ++by_status[static_cast<int>(ref.status)];
    const std::string what = "case " + std::to_string(t) + " kind " + std::to_string(static_cast<int>(kind));
    const bool ok_status = r.status == ref.status;
    EXPECT_EQ(to_string(r.status), std::string(to_string(ref.status))) << what;
    if (ok_status && r.status == LpStatus::optimal) {
      EXPECT_TRUE(same_objective(r.objective, ref.objective)) << what << ": " << r.objective << " vs GLPK " << ref.objective;
      failures += !same_objective(r.objective, ref.objective);
      expect_feasible(p, solver.x(), what);
      EXPECT_NEAR(p.c.dot(solver.x()), r.objective, 1e-12 * (1.0 + std::abs(r.objective))) << what;
    }
    if (r.status == LpStatus::unbounded) expect_feasible(p, solver.x(), what);
    failures += !ok_status;
    if (kind == Kind::degenerate) degenerate_steps_seen += r.iterations;
  }
  // The generator must actually cover every status.
  EXPECT_GE(by_status[static_cast<int>(LpStatus::optimal)], cases / 5);
  EXPECT_GE(by_status[static_cast<int>(LpStatus::infeasible)], cases / 10);
  EXPECT_GE(by_status[static_cast<int>(LpStatus::unbounded)], cases / 20);
  EXPECT_GT(degenerate_steps_seen, 0);
}
INSTANTIATE_TEST_SUITE_P(LpSimplex, RandomVsGlpk, ::testing::Values(10, 0));

// The phase-1 duals of an infeasible end prove it (farkas.hpp), and no multiplier at all, the
// last proof or random ones, ever "proves" a problem the simplex solved feasibly.
TEST(Farkas, PhaseOneDualsProveInfeasibilityAndNothingProvesAFeasibleProblem) {
  const int cases = case_count(3000);
  Gen g(77);
  LpSimplex solver(kMaxRows, kMaxCols);
  int infeasible = 0, proved = 0, feasible = 0;
  Eigen::VectorXd last_proof;
  for (int t = 0; t < cases; ++t) {
    const LpProblem p = random_problem(g, static_cast<Kind>(t % static_cast<int>(Kind::count)));
    const LpResult r = solver.solve(p, false);
    if (r.status == LpStatus::infeasible) {
      ++infeasible;
      const Eigen::VectorXd y = solver.duals();
      if (proves_infeasible(p, y)) {
        ++proved;
        last_proof = y;
      }
    } else if (r.status == LpStatus::optimal || r.status == LpStatus::unbounded) {
      ++feasible;
      if (last_proof.size() == p.rows()) {
        EXPECT_FALSE(proves_infeasible(p, last_proof)) << "case " << t;
      }
      EXPECT_FALSE(proves_infeasible(p, solver.duals())) << "case " << t;
      for (int k = 0; k < 10; ++k) {
        Eigen::VectorXd y(p.rows());
        for (int i = 0; i < p.rows(); ++i) y[i] = g.gauss();
        EXPECT_FALSE(proves_infeasible(p, y)) << "case " << t << " random multiplier " << k;
      }
    }
  }
  EXPECT_GE(infeasible, cases / 10);
  EXPECT_GE(feasible, cases / 5);
  EXPECT_GE(proved, infeasible * 9 / 10) << proved << " of " << infeasible << " infeasible ends proved";
}

// Beale's example cycles under the textbook Dantzig rule; Bland's fallback must end it.
TEST(LpSimplex, BealeCyclingExampleTerminates) {
  LpProblem p(3, 4);
  p.A << 0.25, -8.0, -1.0, 9.0,  //
      0.5, -12.0, -0.5, 3.0,     //
      0.0, 0.0, 1.0, 0.0;
  p.b << 0.0, 0.0, 1.0;
  p.sense = {RowSense::le, RowSense::le, RowSense::le};
  p.c << 0.75, -20.0, 0.5, -6.0;  // max of -(Beale's minimisation objective)
  const auto ref = lp_test::glpk_solve(p);
  ASSERT_TRUE(ref.ok);
  for (int bland_after : {10, 0, 1}) {
    LpOptions opt;
    opt.bland_after = bland_after;
    LpSimplex solver(3, 4, opt);
    const LpResult r = solver.solve(p);
    ASSERT_EQ(r.status, LpStatus::optimal) << bland_after;
    EXPECT_TRUE(same_objective(r.objective, ref.objective)) << r.objective << " vs " << ref.objective;
    EXPECT_LT(r.iterations, 50);
    expect_feasible(p, solver.x(), "beale");
  }
}

// All-zero right-hand sides with integer data: every vertex is the origin (maximal degeneracy).
TEST(LpSimplex, HighlyDegenerateProblemsTerminate) {
  Gen g(7);
  LpOptions always_bland;
  always_bland.bland_after = 0;
  LpSimplex solver(kMaxRows, kMaxCols), bland(kMaxRows, kMaxCols, always_bland);
  for (int t = 0; t < case_count(12000) / 10; ++t) {
    const int m = g.integer(3, 6), n = g.integer(7, 10);
    LpProblem p(m, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) p.A(i, j) = g.integer(-1, 1);
    for (int j = 0; j < n; ++j) {
      p.lower[j] = g.chance(0.3) ? -kInf : 0.0;
      p.upper[j] = g.chance(0.5) ? kInf : 1.0;
      p.c[j] = g.integer(-1, 1);
    }
    const LpResult r = solver.solve(p, false);
    const LpResult rb = bland.solve(p, false);
    const auto ref = lp_test::glpk_solve(p);
    ASSERT_TRUE(ref.ok);
    ASSERT_NE(r.status, LpStatus::iteration_limit) << "case " << t;
    ASSERT_EQ(rb.status, r.status) << "case " << t;
    if (r.status == LpStatus::optimal) {
      EXPECT_TRUE(same_objective(rb.objective, r.objective)) << "case " << t;
    }
    EXPECT_LE(r.iterations, 50 * (m + n) + 100);
    EXPECT_EQ(to_string(r.status), std::string(to_string(ref.status))) << "case " << t;
    if (r.status == LpStatus::optimal && ref.status == LpStatus::optimal) {
      EXPECT_TRUE(same_objective(r.objective, ref.objective)) << "case " << t;
    }
  }
}

// Warm starts across a sequence of slightly perturbed problems give the cold results, faster.
TEST(LpSimplex, WarmStartMatchesColdAndSavesIterations) {
  Gen g(99);
  LpSimplex warm(kMaxRows, kMaxCols), cold(kMaxRows, kMaxCols);
  long warm_iters = 0, cold_iters = 0;
  int warm_used = 0;
  for (int seq = 0; seq < 100; ++seq) {
    LpProblem p = random_problem(g, Kind::bounded);
    warm.reset();
    for (int step = 0; step < 20; ++step) {
      for (int j = 0; j < p.cols(); ++j) p.c[j] += 0.02 * g.gauss();
      for (int i = 0; i < p.rows(); ++i) p.A(i, g.integer(0, p.cols() - 1)) += 0.01 * g.gauss();
      const LpResult rw = warm.solve(p, true);
      const LpResult rc = cold.solve(p, false);
      ASSERT_EQ(rw.status, rc.status);
      warm_used += rw.warm;
      if (rc.status == LpStatus::optimal) {
        EXPECT_TRUE(same_objective(rw.objective, rc.objective)) << rw.objective << " vs " << rc.objective;
        expect_feasible(p, warm.x(), "warm");
      }
      warm_iters += rw.iterations;
      cold_iters += rc.iterations;
    }
  }
  EXPECT_GT(warm_used, 1500);
  EXPECT_LT(warm_iters, cold_iters);
}

// A basis copied into another solver reproduces the optimum without pivoting.
TEST(LpSimplex, BasisTransfer) {
  Gen g(5);
  LpSimplex a(kMaxRows, kMaxCols), b(kMaxRows, kMaxCols);
  int checked = 0;
  for (int t = 0; t < 200; ++t) {
    const LpProblem p = random_problem(g, Kind::bounded);
    const LpResult ra = a.solve(p, false);
    if (ra.status != LpStatus::optimal) continue;
    LpBasis basis;
    a.get_basis(basis);
    ASSERT_EQ(basis.rows, p.rows());
    ASSERT_EQ(basis.cols, p.cols());
    b.set_basis(basis);
    const LpResult rb = b.solve(p, true);
    EXPECT_TRUE(rb.warm);
    EXPECT_EQ(rb.status, LpStatus::optimal);
    EXPECT_EQ(rb.iterations, 0);
    EXPECT_TRUE(same_objective(rb.objective, ra.objective));
    ++checked;
  }
  EXPECT_GT(checked, 150);
  LpBasis bad;
  bad.rows = 3;
  bad.cols = 7;
  bad.status.assign(10, VarStatus::at_lower);  // no basic entries
  EXPECT_THROW(b.set_basis(bad), Error);
}

TEST(LpSimplex, IterationLimitIsReported) {
  Gen g(11);
  LpOptions opt;
  opt.max_iterations = 1;
  LpSimplex limited(kMaxRows, kMaxCols, opt), full(kMaxRows, kMaxCols);
  int hit = 0;
  for (int t = 0; t < 50; ++t) {
    const LpProblem p = random_problem(g, Kind::bounded);
    const LpResult rf = full.solve(p, false);
    const LpResult rl = limited.solve(p, false);
    if (rf.iterations > 1) {
      EXPECT_EQ(rl.status, LpStatus::iteration_limit);
      ++hit;
    }
  }
  EXPECT_GT(hit, 0);
}

TEST(LpSimplex, SolveDoesNotAllocate) {
#if !THROWKIT_ALLOC_COUNTER
  GTEST_SKIP() << "allocation counter unavailable under AddressSanitizer";
#else
  Gen g(3);
  LpSimplex solver(kMaxRows, kMaxCols);
  std::vector<LpProblem> problems;
  for (int t = 0; t < 40; ++t) problems.push_back(random_problem(g, static_cast<Kind>(t % 4)));
  long allocations = 0, iterations = 0;
  {
    lp_test::AllocScope scope;
    for (const auto& p : problems) {
      iterations += solver.solve(p, false).iterations;
      iterations += solver.solve(p, true).iterations;
    }
    allocations = scope.count();
  }
  EXPECT_GT(iterations, 0);
  EXPECT_EQ(allocations, 0);
  {  // the counter itself works
    lp_test::AllocScope scope;
    Eigen::VectorXd v(100);
    v.setZero();
    EXPECT_GT(scope.count(), 0);
  }
#endif
}

TEST(LpSimplex, RejectsBadInput) {
  LpSimplex solver(4, 5);
  LpProblem p(3, 5);
  p.upper.setOnes();
  EXPECT_NO_THROW(solver.solve(p));
  LpProblem big(5, 5);
  EXPECT_THROW(solver.solve(big), Error);
  LpProblem wide(3, 6);
  EXPECT_THROW(solver.solve(wide), Error);
  LpProblem q = p;
  q.b.resize(2);
  EXPECT_THROW(solver.solve(q), Error);
  q = p;
  q.lower[2] = 2.0;  // lower > upper
  EXPECT_THROW(solver.solve(q), Error);
  q = p;
  q.A(1, 1) = std::nan("");
  EXPECT_THROW(solver.solve(q), Error);
  q = p;
  q.sense.resize(1);
  EXPECT_THROW(solver.solve(q), Error);
}
