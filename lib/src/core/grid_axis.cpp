#include "throwkit/core/grid_axis.hpp"

#include "throwkit/core/format.hpp"

#include <cmath>
#include <cstdio>

namespace throwkit {

const char* binning_name(Binning b) { return b == Binning::nearest ? "nearest" : "tolerance"; }

double Range::points() const {
  if (step == 0) return 1;
  return std::floor((stop - start) / step + 1e-9) + 1;
}

long Range::count() const {
  const double n = points();
  if (!(n < 4.0e18)) return 4000000000000000000L;  // saturate: a cast of a larger double is undefined
  return static_cast<long>(n);
}

std::vector<double> Range::values() const {
  std::vector<double> v;
  long n = count();
  v.reserve(static_cast<size_t>(n));
  for (long i = 0; i < n; ++i) v.push_back(start + static_cast<double>(i) * step);
  return v;
}

std::string Range::to_string() const { return format_double(start) + ":" + format_double(step) + ":" + format_double(stop); }

std::string GridAxis::to_string() const {
  return format_double(start) + ":" + format_double(step) + ":" + format_double(value(count - 1));
}

std::pair<int64_t, int64_t> bin_axis(const GridAxis& axis, double x, Binning bin, double tol) {
  const int64_t n = axis.count;
  if (!std::isfinite(x) || n < 1) return {1, 0};
  // A one-point axis has no neighbour to be nearer to: both rules keep values within tol of it.
  if (bin == Binning::nearest && n > 1 && axis.step > 0) {
    const double f = std::round((x - axis.start) / axis.step);
    if (f < 0 || f > static_cast<double>(n - 1)) return {1, 0};
    const int64_t i = static_cast<int64_t>(f);
    if (std::abs(x - axis.value(i)) > 0.5 * axis.step) return {1, 0};
    return {i, i};
  }
  // Tolerance: candidate range from the arithmetic, then the exact strict test on each end.
  if (n == 1 || axis.step <= 0) return std::abs(x - axis.start) < tol ? std::pair<int64_t, int64_t>{0, 0}
                                                                       : std::pair<int64_t, int64_t>{1, 0};
  const double last = static_cast<double>(n - 1);
  int64_t lo = static_cast<int64_t>(std::min(std::max(0.0, std::floor((x - tol - axis.start) / axis.step)), last + 1));
  int64_t hi = static_cast<int64_t>(std::max(std::min(last, std::ceil((x + tol - axis.start) / axis.step)), -1.0));
  while (lo <= hi && !(std::abs(x - axis.value(lo)) < tol)) ++lo;
  while (hi >= lo && !(std::abs(x - axis.value(hi)) < tol)) --hi;
  return {lo, hi};
}

}  // namespace throwkit
