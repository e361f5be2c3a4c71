// The rows throw-sim prints: one per simulated trial (columns in docs/sim.md) and, for --trace,
// one per simulation step of the ball.
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/row_writer.hpp"
#include "throwkit/sim/sim_batch.hpp"

namespace throwkit::sim {

//! Columns of a trial row.
std::vector<std::string> result_columns();
//! A trial's row; `row` is the throw's THROWSET row (the trajectory record's row).
std::vector<Cell> result_cells(const TrialResult& r, long row);
//! The same as numbers (first_hit as its code 0..3, booleans 0/1), for the SIMRESULT file.
std::vector<double> result_numbers(const TrialResult& r, long row);

//! Columns of a trace row: throw, trial, t, x, y, z, vx, vy, vz, held, plan_x, plan_y, plan_z.
std::vector<std::string> trace_columns();
//! Every trace point of a trial as a row of numbers.
void trace_rows(const TrialResult& r, RowWriter& out);

}  // namespace throwkit::sim
