// Regular axes: the inclusive range START:STEP:STOP as a user gives it, the axis
// start + i * step (i < count) that grids are made of, and binning a value into its cells
// (report Alg. 1/3 "GroupBy").
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace throwkit {

//! Inclusive grid START:STEP:STOP, or a single value START (step 0, one point).
struct Range {
  double start = 0, step = 0, stop = 0;  //!< [unit of the quantity; radians for angles]
  //! Number of points: floor((stop - start) / step + 1e-9) + 1, saturated at 4e18.
  long count() const;
  //! The same number as a double, never saturated: for size estimates before allocating.
  double points() const;
  //! The points start + i*step, i < count() (computed by multiplication, not accumulation).
  std::vector<double> values() const;
  //! "START:STEP:STOP" with format_double (shortest exact), for metadata.
  std::string to_string() const;
};

//! An inclusive regular axis start + i * step, i < count (step 0 when count == 1).
struct GridAxis {
  double start = 0, step = 0;
  int64_t count = 1;
  double value(int64_t i) const { return start + static_cast<double>(i) * step; }
  std::string to_string() const;  //!< "START:STEP:STOP" with format_double
};

//! nearest: the closest cell (values more than half a step outside the axis are dropped);
//! tolerance: every cell with |x - X_i| < tol (the report's). A one-point axis keeps values
//! with |x - X_0| < tol under both rules (it has no step to be half of).
enum class Binning { nearest, tolerance };
const char* binning_name(Binning b);

//! Cells along one axis that x belongs to: indices lo..hi inclusive (empty when lo > hi).
std::pair<int64_t, int64_t> bin_axis(const GridAxis& axis, double x, Binning bin, double tol);

}  // namespace throwkit
