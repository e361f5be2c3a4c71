// Dense bounded-variable primal simplex for small LPs (a few rows, ~10 columns):
//   max cᵀx  s.t.  A x (=, <=, >=) b,  lower <= x <= upper   (bounds may be ±inf).
// Algorithm, anti-cycling, warm start and tolerances: docs/lp.md.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace throwkit {

//! Sense of one constraint row.
enum class RowSense : unsigned char {
  eq,  //!< A_i x == b_i
  le,  //!< A_i x <= b_i
  ge,  //!< A_i x >= b_i
};

//! Outcome of a solve.
enum class LpStatus : unsigned char {
  optimal,          //!< x is optimal
  infeasible,       //!< no x satisfies rows and bounds (objective is NaN)
  unbounded,        //!< the objective grows without bound (objective is +inf)
  iteration_limit,  //!< gave up after LpOptions::max_iterations (x is the last basic point)
};
//! "optimal", "infeasible", "unbounded", "iteration_limit".
const char* to_string(LpStatus status);

//! State of one variable in a basis.
enum class VarStatus : unsigned char {
  basic,     //!< in the basis
  at_lower,  //!< nonbasic at its lower bound
  at_upper,  //!< nonbasic at its upper bound
  at_zero,   //!< nonbasic at 0 strictly inside its bounds (free variables, cold start)
};

//! A problem with m rows and n columns. The caller owns it; the solver reads it only during solve().
struct LpProblem {
  Eigen::MatrixXd A;             //!< m x n constraint matrix
  Eigen::VectorXd b;             //!< m right-hand sides
  std::vector<RowSense> sense;   //!< m senses; empty means every row is eq
  Eigen::VectorXd c;             //!< n objective coefficients (maximised; minimise with -c)
  Eigen::VectorXd lower, upper;  //!< n bounds, may be -inf / +inf

  LpProblem() = default;
  //! m x n problem with A = 0, b = 0, c = 0, eq rows, bounds [0, +inf).
  LpProblem(int m, int n);
  int rows() const { return static_cast<int>(A.rows()); }
  int cols() const { return static_cast<int>(A.cols()); }
};

//! Tolerances (absolute, for data of order 1; see docs/lp.md).
struct LpTolerances {
  double primal = 1e-9;  //!< allowed bound violation of a basic variable, times (1 + |bound|)
  double dual = 1e-9;    //!< reduced cost needed for a column to enter
  double pivot = 1e-9;   //!< smallest |entry| of the entering column accepted as a pivot
};

//! Solver options.
struct LpOptions {
  int max_iterations = 0;  //!< 0: 50 * (rows + cols) + 100
  int bland_after = 10;    //!< consecutive degenerate steps before Bland's rule (<= 0: Bland always)
  LpTolerances tol;
};

//! Result of one solve (x is read from the solver, see LpSimplex::x()).
struct LpResult {
  LpStatus status = LpStatus::infeasible;
  double objective = 0.0;   //!< cᵀx (NaN when infeasible, +inf when unbounded)
  int iterations = 0;       //!< pivots + bound flips, phase 1 included
  bool warm = false;        //!< true when the solve started from the previous basis
};

//! A basis: status of the n structural variables followed by the m row logicals
//! (logical i is b_i - A_i x). Exactly m entries are VarStatus::basic.
struct LpBasis {
  int rows = 0, cols = 0;
  std::vector<VarStatus> status;  //!< size cols + rows
};

//! The solver: workspace for up to max_rows x max_cols is allocated in the constructor, so
//! solve() never allocates. Keeps the last basis for warm starts. One object per thread.
class LpSimplex {
 public:
  LpSimplex(int max_rows, int max_cols, const LpOptions& options = LpOptions());
  ~LpSimplex();
  LpSimplex(LpSimplex&&) noexcept;
  LpSimplex& operator=(LpSimplex&&) noexcept;

  //! Solve. With warm = true and a stored basis of the same shape, start from it (falls back
  //! to a cold start when that basis is singular for the new A). Throws throwkit::Error
  //! (bad_input) on inconsistent sizes, sizes above the maxima, NaN, or lower > upper.
  LpResult solve(const LpProblem& problem, bool warm = true);
  //! x of the last solve (size = its cols). Valid until the next solve.
  Eigen::Map<const Eigen::VectorXd> x() const;
  //! Row multipliers y = B⁻ᵀc_B of the last solve's final basis (size = its rows): the duals at
  //! an optimum; after an infeasible end, the phase-1 duals, a candidate proof for
  //! proves_infeasible (farkas.hpp). Valid until the next solve.
  Eigen::Map<const Eigen::VectorXd> duals() const;
  //! Copy the current basis (empty when none yet).
  void get_basis(LpBasis& out) const;
  //! Use this basis for the next warm solve (its shape must match that problem).
  //! Throws throwkit::Error (bad_input) unless it has exactly `rows` basic entries.
  void set_basis(const LpBasis& basis);
  //! Forget the basis: the next solve starts cold.
  void reset();

  int max_rows() const;
  int max_cols() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace throwkit
