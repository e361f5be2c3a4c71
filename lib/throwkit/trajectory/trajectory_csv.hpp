// Sampled trajectories as CSV (or JSON Lines, the same names as keys) for a joint position
// controller: throw,t,q1..qN,dq1..dqN,ddq1..ddqN,gripper,phase at a fixed rate.
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/row_writer.hpp"
#include "throwkit/trajectory/trajectory_file.hpp"

namespace throwkit::trajectory {

//! Sample rates [Hz]: at least 100 Hz, so that rounding the release onto the grid moves it by at
//! most 10 ms; at most 100 kHz, so that a throw of seconds stays a file of thousands of rows.
constexpr double kMinSampleRate = 100, kMaxSampleRate = 100000;

//! Throws ValueError("rate") unless kMinSampleRate <= rate <= kMaxSampleRate.
void check_sample_rate(double rate);

//! Writes every record sampled at `rate` [Hz] from t = 0 to the first sample at or after t_end,
//! atomically to PATH ("-" = stdout). t_k = k / rate; the release falls on a sample when the
//! planner's time grid was 1 / rate. gripper = 1 from the open command on, else 0; phase is
//! approach (before release), release (the release sample), brake, rest (after t_end).
//! Numbers are format_double (shortest exact text).
void write_trajectory_csv(const std::string& path, const std::vector<TrajectoryRecord>& records, double rate,
                          RowFormat format = RowFormat::csv);

}  // namespace throwkit::trajectory
