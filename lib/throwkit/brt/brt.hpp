// Backward reachable tube (report §1.1) of a planar point mass: for every landing velocity on a
// grid, fly backward from a landing at the origin and record the states every dt, as the rows
// dist, dz, v_r, v_z, flight_time, land_vr, land_vz (docs/brt.md, docs/FORMAT.md "## BRT").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "throwkit/core/grid_axis.hpp"

namespace throwkit::brt {

//! Backward drag flight blows up in finite time (|v| ~ v0 / (1 − K v0 s)); a trajectory stops
//! before its first state faster than this [m/s], far beyond any thrown object.
inline constexpr double kMaxSpeed = 1000.0;

//! Columns of the `states` array, in order (names from the BRT schema, brt_schema.hpp).
enum Column : int { kDist = 0, kDz, kVr, kVz, kFlightTime, kLandVr, kLandVz, kColumns };
//! "dist", "dz", "v_r", "v_z", "flight_time", "land_vr", "land_vz".
const std::vector<std::string>& column_names();

//! Closed interval [min, max] used by the filters.
struct Interval {
  double min = 0, max = 0;
  bool contains(double v) const { return v >= min && v <= max; }
  std::string to_string() const;  //!< "MIN:MAX" with format_double (shortest exact)
};

//! Everything that defines a BRT. Defaults are brt-gen's defaults.
struct Params {
  Range land_vr{0.1, 0.05, 4.0};   //!< landing horizontal speeds [m/s], all > 0 (docs/brt.md: why this range)
  Range land_vz{-8.0, 0.05, -0.5};  //!< landing vertical speeds [m/s], all < 0
  double horizon = 2.0;                   //!< longest flight time sampled [s], > 0
  double dt = 0.04;                       //!< sampling interval of flight time [s], > 0
  double gravity = 9.81;                  //!< g [m/s²], > 0
  double drag = 0.0;                      //!< quadratic drag K [1/m], ≥ 0
  std::optional<Interval> dz_range;       //!< keep dz in [min, max] [m]
  std::optional<Interval> pitch_range;    //!< keep atan2(v_z, v_r) in [min, max] [rad]
  std::optional<double> vmax;             //!< keep hypot(v_r, v_z) ≤ vmax [m/s], > 0
  uint64_t max_memory = 4ULL << 30;       //!< refuse grids needing more [bytes]
};

//! Throws ValueError naming the quantity (field = the member, e.g. "dt") for: non-finite values, step ≤ 0 on a multi-point grid,
//! STOP < START, land_vr ≤ 0, land_vz ≥ 0, horizon ≤ 0, dt ≤ 0, dt > horizon, gravity ≤ 0,
//! drag < 0, filter MIN > MAX, vmax ≤ 0, max_memory = 0.
void validate(const Params& p);

//! Flight-time samples per landing velocity: t_k = k dt, k = 1..floor(horizon/dt + 1e-9).
//! t = 0 (the landing state itself) is not stored.
long time_samples(const Params& p);
//! Rows before filtering: #land_vr × #land_vz × time_samples (as a double: may be huge).
double max_states(const Params& p);
//! Peak memory of generate() + writing the file [bytes], an upper bound (3 copies of the
//! unfiltered table: generation buffer, writer payload, serialised image).
double memory_needed(const Params& p);
//! Throws ValueError "max_memory": "the grid needs about X MiB (...), above the memory limit Y" when over.
void check_memory(const Params& p);

//! A generated tube.
struct Result {
  std::vector<double> states;  //!< row-major rows × kColumns
  long rows = 0;               //!< states kept after the filters
  long generated = 0;          //!< states computed before the filters
  long landings = 0;           //!< landing velocities on the grid
  long samples = 0;            //!< time samples per landing velocity
  long truncated = 0;          //!< drag trajectories cut short because backward flight blew up
  long max_substeps = 0;       //!< most RK4 sub-steps used in one dt interval (0: closed form)
  long min_substeps = 0;       //!< fewest RK4 sub-steps used in one dt interval
};

//! Validates, checks memory (both before any work), then generates. `progress(done, total)`
//! is called after each landing velocity when given.
Result generate(const Params& p, const std::function<void(long, long)>& progress = {});

}  // namespace throwkit::brt
