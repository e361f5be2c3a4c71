// THROWSET .tkb files (docs/FORMAT.md "## THROWSET"): the verified throws of a hedgehog-query
// run, one row per throw, for the trajectory and simulation tools. The schema is the single
// source of the file's arrays and keys (the FORMAT.md section is generated from it).
#pragma once

#include <string>
#include <vector>

#include "throwkit/io/provenance.hpp"
#include "throwkit/brt/brt_file.hpp"
#include "throwkit/io/schema.hpp"
#include "throwkit/query/throw_query.hpp"
#include "throwkit/robot/limit_scale.hpp"

namespace throwkit::query {

//! The THROWSET schema.
const tkb::Schema& throwset_schema();
//! "expanded" / "direct" / "mobile".
const char* method_name(Method m);

//! What a run was made from, for the metadata.
struct ThrowsetRun {
  tkb::Provenance provenance;  //!< tool, command, robot, limits, chain
  std::string hedgehog, brt;   //!< input paths
  double gravity = 9.81, drag = 0;
  std::string dynamics;
  bool cartesian_limit = false;
  double cap = INFINITY, rotation_cap = INFINITY;  //!< [m/s], [rad/s]
  QueryOptions options;
  LimitScale limit_scale;  //!< the derating of the query's limits (`limit_scale`, absent = 1)
};

//! A run's description from its parts (cartesian_limit: a finite speed cap).
ThrowsetRun throwset_run_for(tkb::Provenance provenance, const std::string& tool, const std::string& command,
                             const std::string& hedgehog, const std::string& brt_path, const brt::BrtFile& brt,
                             const ThrowLimits& limits, const QueryOptions& options);

//! Writes every throw of `results` (row order: target, then best first) atomically.
void write_throwset(const std::string& path, const ThrowsetRun& run, const std::vector<TargetResult>& results,
                    int dof);

//! A THROWSET opened and validated.
struct ThrowsetFile {
  tkb::File file;
  long rows = 0;
  int dof = 0;
  std::vector<std::string> columns;  //!< of `throws`
  const double* throws = nullptr;    //!< rows x columns.size(), row-major
  //! Index of a column by name; file_error naming it when absent.
  int column(const std::string& name) const;
};
ThrowsetFile read_throwset(const std::string& path);

}  // namespace throwkit::query
