#include "throwkit/lp/farkas.hpp"

#include <cmath>

namespace throwkit {

namespace {

// Adds coef * [lo, hi] to [low, high] (0 * inf counts as 0) and its magnitude to scale.
void add_range(double coef, double lo, double hi, double& low, double& high, double& scale) {
  if (coef == 0.0) return;
  const double a = coef * lo, b = coef * hi;
  low += std::fmin(a, b);
  high += std::fmax(a, b);
  if (std::isfinite(a)) scale += std::fabs(a);
  if (std::isfinite(b)) scale += std::fabs(b);
}

}  // namespace

bool proves_infeasible(const LpProblem& p, const Eigen::Ref<const Eigen::VectorXd>& y, double rel_tol) {
  const int m = p.rows(), n = p.cols();
  if (y.size() != m || !y.allFinite()) return false;
  double low = 0.0, high = 0.0, scale = 0.0;
  for (int j = 0; j < n; ++j) add_range(p.A.col(j).dot(y), p.lower[j], p.upper[j], low, high, scale);
  for (int i = 0; i < m; ++i) {
    const RowSense s = p.sense.empty() ? RowSense::eq : p.sense[static_cast<size_t>(i)];
    add_range(y[i], s == RowSense::ge ? -INFINITY : 0.0, s == RowSense::le ? INFINITY : 0.0, low, high, scale);
  }
  const double yb = y.dot(p.b);
  const double margin = rel_tol * (1.0 + scale + std::fabs(yb));
  return yb > high + margin || yb < low - margin;
}

}  // namespace throwkit
