#include "throwkit/query/throwset.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "throwkit/core/error.hpp"
#include "throwkit/query/throw_table.hpp"

namespace throwkit::query {

namespace {

tkb::Schema make() {
  using tkb::MetaType;
  constexpr auto req = tkb::Presence::required;
  const std::vector<tkb::ArraySpec> arrays = {
      {"throws", tkb::DType::f64, 2, "[N, C]", {},
       "`target_index`, `target_x..z` [m], `n_candidates`, `q1..qn` [rad], `dq1..dqn` [rad/s], `release_x..z` [m], "
       "`vel_x..z` [m/s], `flight_time` [s], `land_err` [m], `margin` [m/s], `peak_dq_ratio`, (`base_x`, `base_y` [m] "
       "for method mobile), `landing_speed` [m/s], `max_speed` [m/s], `slot`, `brt_row`, `ddq1..ddqn` [rad/s^2] "
       "(the release joint acceleration: throw-plan's, zero from hedgehog-query; files without it read as zero)",
       "", "one row per throw: the targets in input order (`target_index`, 0-based), each target's throws best first"},
  };
  std::vector<tkb::KeySpec> keys = {
      {"hedgehog", MetaType::text, "", "path of the HEDGEHOG file"},
      {"brt", MetaType::text, "", "path of the BRT file"},
      {"gravity", MetaType::real, "m/s^2", "the BRT's g"},
      {"drag", MetaType::real, "1/m", "the BRT's quadratic drag K"},
      {"dynamics", MetaType::choice, "", "the BRT's flight model", req, {"gravity", "gravity+quadratic-drag"}},
      {"method", MetaType::choice, "", "matching method", req, {"expanded", "direct", "mobile"}},
      {"status", MetaType::choice, "", "verified throws, or the unrefined grid answers (`--raw`)", req, {"verified", "raw"}},
      {"tol", MetaType::real, "m", "distance window of the match"},
      {"margin", MetaType::real, "m/s", "speed margin of the match"},
      {"cartesian_limit", MetaType::boolean, "", "whether the Cartesian caps were enforced"},
      {"cap", MetaType::real, "m/s", "tip speed cap (`inf` without the Cartesian limit)"},
      {"rotation_cap", MetaType::real, "rad/s", "tip rotation-rate cap (`inf` without the Cartesian limit)"},
      {"dof", MetaType::integer, "", "joints `n`"},
      {"targets", MetaType::integer, "", "targets of the run (rows of its CSV)"},
      {"rows", MetaType::integer, "", "rows of `throws`"},
      {"units", MetaType::text, "", "human-readable units of the columns"},
  };
  keys.push_back(limit_scale_key());
  return tkb::schema_with_provenance(kKindThrowset, true, arrays, keys);
}

}  // namespace

const tkb::Schema& throwset_schema() {
  static const tkb::Schema s = make();
  return s;
}

const char* method_name(Method m) {
  switch (m) {
    case Method::expanded: return "expanded";
    case Method::direct: return "direct";
    case Method::mobile: return "mobile";
  }
  return "?";
}

ThrowsetRun throwset_run_for(tkb::Provenance provenance, const std::string& tool, const std::string& command,
                             const std::string& hedgehog, const std::string& brt_path, const brt::BrtFile& brt,
                             const ThrowLimits& limits, const QueryOptions& options) {
  ThrowsetRun run;
  run.provenance = std::move(provenance);
  run.provenance.tool = tool;
  run.provenance.command = command;
  run.hedgehog = hedgehog;
  run.brt = brt_path;
  run.gravity = brt.gravity;
  run.drag = brt.drag;
  run.dynamics = brt.dynamics;
  run.cartesian_limit = std::isfinite(limits.speed_cap);
  run.cap = limits.speed_cap;
  run.rotation_cap = limits.rotation_cap;
  run.options = options;
  return run;
}

void write_throwset(const std::string& path, const ThrowsetRun& run, const std::vector<TargetResult>& results,
                    int dof) {
  const bool mobile = run.options.method == Method::mobile;
  const std::vector<std::string> cols = throwset_columns(dof, mobile);
  std::vector<double> table;
  long rows = 0;
  for (size_t i = 0; i < results.size(); ++i)
    for (const auto& t : results[i].throws) {
      append_throwset_row(table, static_cast<long>(i), results[i], t, mobile);
      ++rows;
    }
  tkb::SchemaWriter w(throwset_schema());
  tkb::add_provenance(w, run.provenance);
  w.set_meta("hedgehog", run.hedgehog);
  w.set_meta("brt", run.brt);
  w.set_meta("gravity", run.gravity);
  w.set_meta("drag", run.drag);
  w.set_meta("dynamics", run.dynamics);
  w.set_meta("method", method_name(run.options.method));
  w.set_meta("status", run.options.raw ? "raw" : "verified");
  w.set_meta("tol", run.options.tol);
  w.set_meta("margin", run.options.margin);
  w.set_meta("cartesian_limit", run.cartesian_limit);
  w.set_meta("cap", run.cap);
  w.set_meta("rotation_cap", run.rotation_cap);
  if (!run.limit_scale.unit()) w.set_meta("limit_scale", run.limit_scale.text());
  w.set_meta("dof", static_cast<long>(dof));
  w.set_meta("targets", static_cast<long>(results.size()));
  w.set_meta("rows", rows);
  w.set_meta("units", "target,release,base [m]; q [rad]; dq [rad/s]; ddq [rad/s^2]; vel,margin,landing_speed,max_speed [m/s]; "
                      "flight_time [s]; land_err [m]");
  w.add_array<double>("throws", table.data(), {static_cast<int64_t>(rows), static_cast<int64_t>(cols.size())}, cols);
  w.write(path);
}

ThrowsetFile read_throwset(const std::string& path) {
  ThrowsetFile t{tkb::open(path, throwset_schema()), 0, 0, {}, nullptr};
  const tkb::ArrayInfo& a = t.file.require("throws", tkb::DType::f64, 2);
  t.rows = static_cast<long>(a.shape[0]);
  t.columns = a.columns;
  t.dof = static_cast<int>(t.file.meta_double("dof"));
  const bool mobile = t.file.meta_required("method") == "mobile";
  if (t.dof < 1 || (t.columns != throwset_columns(t.dof, mobile) && t.columns != throwset_columns(t.dof, mobile, true)))
    throw file_error(path, "array 'throws' does not have the columns of a THROWSET with dof " + std::to_string(t.dof));
  t.throws = reinterpret_cast<const double*>(t.file.payload(a));
  return t;
}

int ThrowsetFile::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw file_error(file.path(), "array 'throws' has no column '" + name + "'");
  return static_cast<int>(it - columns.begin());
}

}  // namespace throwkit::query
