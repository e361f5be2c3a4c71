// The rows hedgehog-query prints (CSV / JSON Lines) and the THROWSET .tkb file it writes for
// the trajectory and simulation tools (docs/FORMAT.md "## THROWSET"). One place defines the
// columns, so the CSV, the file and the docs agree.
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/row_writer.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/query/throw_query.hpp"

namespace throwkit::query {

inline constexpr const char* kKindThrowset = "THROWSET";

//! target_x,target_y,target_z,status,n_candidates,q1..qN,dq1..dqN,release_x,release_y,release_z,
//! vel_x,vel_y,vel_z,flight_time,land_err,margin,peak_dq_ratio (+ base_x,base_y when mobile).
std::vector<std::string> row_columns(int dof, bool mobile);
//! The cells of one printed row (RowWriter): the target and, when t is given, the throw; no
//! value (CSV empty, JSON null) where absent.
std::vector<Cell> row_cells(const TargetResult& r, const QueryThrow* t, int dof, bool mobile);

//! Columns of THROWSET's `throws` array: target_index, then every numeric column of the row
//! (status dropped), landing_speed, max_speed, slot, brt_row, ddq1..n (without_ddq: the columns
//! of files written before the release acceleration, read as ddq = 0).
std::vector<std::string> throwset_columns(int dof, bool mobile, bool without_ddq = false);
//! Appends one `throws` row.
void append_throwset_row(std::vector<double>& table, long target_index, const TargetResult& r, const QueryThrow& t,
                         bool mobile);

}  // namespace throwkit::query
