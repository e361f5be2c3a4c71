// LpSimplex: validation and bookkeeping around the shared simplex kernel (lp_simplex_kernel.hpp).
#include "throwkit/lp/lp_simplex.hpp"

#include <cmath>
#include <string>

#include "lp/lp_simplex_kernel.hpp"
#include "throwkit/core/error.hpp"

namespace throwkit {

const char* to_string(LpStatus status) {
  switch (status) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::unbounded: return "unbounded";
    case LpStatus::iteration_limit: return "iteration_limit";
  }
  return "unknown";
}

LpProblem::LpProblem(int m, int n)
    : A(Eigen::MatrixXd::Zero(m, n)),
      b(Eigen::VectorXd::Zero(m)),
      sense(static_cast<std::size_t>(m), RowSense::eq),
      c(Eigen::VectorXd::Zero(n)),
      lower(Eigen::VectorXd::Zero(n)),
      upper(Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity())) {}

struct LpSimplex::Impl {
  Impl(int max_rows, int max_cols, const LpOptions& opt) : kernel(max_rows, max_cols), options(opt) {}
  detail::SimplexKernel<0> kernel;
  LpOptions options;
};

LpSimplex::LpSimplex(int max_rows, int max_cols, const LpOptions& options) {
  if (max_rows < 0 || max_cols < 1)
    throw input_error("LpSimplex: need max_rows >= 0 and max_cols >= 1, got " + std::to_string(max_rows) + " x " +
                      std::to_string(max_cols));
  impl_ = std::make_unique<Impl>(max_rows, max_cols, options);
}
LpSimplex::~LpSimplex() = default;
LpSimplex::LpSimplex(LpSimplex&&) noexcept = default;
LpSimplex& LpSimplex::operator=(LpSimplex&&) noexcept = default;

int LpSimplex::max_rows() const { return impl_->kernel.max_rows(); }
int LpSimplex::max_cols() const { return impl_->kernel.max_cols(); }

namespace {

void check_problem(const LpProblem& p, int max_rows, int max_cols) {
  const int m = p.rows(), n = p.cols();
  if (m > max_rows || n > max_cols || n < 1)
    throw input_error("LP: problem is " + std::to_string(m) + " x " + std::to_string(n) + ", solver holds at most " +
                      std::to_string(max_rows) + " x " + std::to_string(max_cols) + " (and at least 1 column)");
  if (p.b.size() != m) throw input_error("LP: b has " + std::to_string(p.b.size()) + " entries, A has " + std::to_string(m) + " rows");
  if (!p.sense.empty() && static_cast<int>(p.sense.size()) != m)
    throw input_error("LP: sense has " + std::to_string(p.sense.size()) + " entries, A has " + std::to_string(m) + " rows");
  if (p.c.size() != n || p.lower.size() != n || p.upper.size() != n)
    throw input_error("LP: c, lower, upper need " + std::to_string(n) + " entries (the columns of A)");
  if (!p.A.allFinite() || !p.b.allFinite() || !p.c.allFinite())
    throw input_error("LP: A, b and c must be finite");
  for (int j = 0; j < n; ++j)
    if (std::isnan(p.lower[j]) || std::isnan(p.upper[j]) || p.lower[j] > p.upper[j] ||
        (p.lower[j] == p.upper[j] && std::isinf(p.lower[j])))
      throw input_error("LP: bounds of x[" + std::to_string(j) + "] are [" + std::to_string(p.lower[j]) + ", " +
                        std::to_string(p.upper[j]) + "]");
}

}  // namespace

LpResult LpSimplex::solve(const LpProblem& p, bool warm) {
  auto& k = impl_->kernel;
  check_problem(p, k.max_rows(), k.max_cols());
  const int m = p.rows(), n = p.cols();
  k.load(m, n, p.A.data(), static_cast<int>(p.A.outerStride()), p.b.data(), p.sense.empty() ? nullptr : p.sense.data());
  for (int j = 0; j < n; ++j) {
    k.lower()[j] = p.lower[j];
    k.upper()[j] = p.upper[j];
    k.cost()[j] = p.c[j];
  }
  LpResult res;
  res.warm = k.start(warm);
  const int limit = impl_->options.max_iterations > 0 ? impl_->options.max_iterations : 50 * (m + n) + 100;
  res.status = k.run(limit, impl_->options.bland_after, impl_->options.tol, res.iterations);
  const double* x = k.x();
  switch (res.status) {
    case LpStatus::infeasible: res.objective = std::numeric_limits<double>::quiet_NaN(); break;
    case LpStatus::unbounded: res.objective = std::numeric_limits<double>::infinity(); break;
    default: {
      double obj = 0.0;
      for (int j = 0; j < n; ++j) obj += p.c[j] * x[j];
      res.objective = obj;
    }
  }
  k.load(m, n, nullptr, 0, nullptr, p.sense.empty() ? nullptr : p.sense.data());  // drop the caller's pointers
  return res;
}

Eigen::Map<const Eigen::VectorXd> LpSimplex::x() const {
  return Eigen::Map<const Eigen::VectorXd>(impl_->kernel.x(), impl_->kernel.cols());
}

Eigen::Map<const Eigen::VectorXd> LpSimplex::duals() const {
  return Eigen::Map<const Eigen::VectorXd>(impl_->kernel.duals(), impl_->kernel.rows());
}

void LpSimplex::get_basis(LpBasis& out) const {
  const auto& k = impl_->kernel;
  if (!k.has_basis()) {
    out.rows = out.cols = 0;
    out.status.clear();
    return;
  }
  out.rows = k.rows();
  out.cols = k.cols();
  out.status.assign(k.status(), k.status() + out.rows + out.cols);
}

void LpSimplex::set_basis(const LpBasis& basis) {
  auto& k = impl_->kernel;
  const int nt = basis.rows + basis.cols;
  int nbasic = 0;
  for (VarStatus s : basis.status) nbasic += s == VarStatus::basic;
  if (basis.rows < 0 || basis.cols < 1 || basis.rows > k.max_rows() || basis.cols > k.max_cols() ||
      static_cast<int>(basis.status.size()) != nt || nbasic != basis.rows)
    throw input_error("LP: basis must hold rows + cols statuses with exactly rows basic, got " +
                      std::to_string(basis.status.size()) + " statuses, " + std::to_string(nbasic) + " basic, shape " +
                      std::to_string(basis.rows) + " x " + std::to_string(basis.cols));
  k.load(basis.rows, basis.cols, nullptr, 0, nullptr, nullptr);
  for (int j = 0; j < nt; ++j) k.status()[j] = basis.status[static_cast<std::size_t>(j)];
  k.adopt_basis();
}

void LpSimplex::reset() { impl_->kernel.forget(); }

}  // namespace throwkit
