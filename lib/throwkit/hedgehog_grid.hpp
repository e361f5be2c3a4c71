// The velocity hedgehog's key grid (report Table 2.1 plus D for the fixed base) and the
// binning of an end-effector position into (d, z) cells (report Alg. 1/3 "GroupBy").
#pragma once

#include <cstdint>
#include <string>
#include <utility>

namespace throwkit {

//! fixed: keys D x Z x Phi x Gamma (report Alg. 3); mobile: Z x Phi x Gamma (Alg. 1).
enum class HedgehogKind { fixed, mobile };
const char* kind_name(HedgehogKind k);  //!< "fixed" / "mobile"

//! An inclusive regular axis start + i * step, i < count (step 0 when count == 1).
struct GridAxis {
  double start = 0, step = 0;
  int64_t count = 1;
  double value(int64_t i) const { return start + static_cast<double>(i) * step; }
  std::string to_string() const;  //!< "START:STEP:STOP" with %.17g
};

//! nearest: the closest cell (values more than half a step outside the axis are dropped);
//! tolerance: every cell with |x - X_i| < tol (the report's). A one-point axis keeps values
//! with |x - X_0| < tol under both rules (it has no step to be half of).
enum class Binning { nearest, tolerance };
const char* binning_name(Binning b);

//! Cells along one axis that x belongs to: indices lo..hi inclusive (empty when lo > hi).
std::pair<int64_t, int64_t> bin_axis(const GridAxis& axis, double x, Binning bin, double tol);

//! The key grid. Angles in radians, lengths in metres.
struct HedgehogGrid {
  HedgehogKind kind = HedgehogKind::fixed;
  GridAxis d, z, phi, gamma;  //!< d unused by the mobile kind

  int64_t nd() const { return kind == HedgehogKind::fixed ? d.count : 1; }
  //! Number of (d, z) position cells (z only for mobile).
  int64_t position_cells() const { return nd() * z.count; }
  //! Number of (phi, gamma) directions per position cell.
  int64_t directions() const { return phi.count * gamma.count; }
  //! Flat position cell of (id, iz).
  int64_t cell(int64_t id, int64_t iz) const { return id * z.count + iz; }
  bool operator==(const HedgehogGrid& o) const;
};

}  // namespace throwkit
