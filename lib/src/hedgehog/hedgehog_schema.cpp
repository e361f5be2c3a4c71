#include "throwkit/hedgehog/hedgehog_schema.hpp"

#include "throwkit/io/provenance.hpp"
#include "throwkit/robot/limit_scale.hpp"

namespace throwkit {

namespace {

tkb::Schema make() {
  using tkb::DType;
  using tkb::MetaType;
  constexpr auto opt = tkb::Presence::optional;
  constexpr auto req = tkb::Presence::required;
  const char* joints = "the chain's joint names (metadata `joints`)";
  // The key grid's axes (tk-dump --long): d (fixed kind only), z, phi, gamma, then k when keep > 1.
  const std::vector<tkb::AxisSpec> keys_axes = {{"d"}, {"z"}, {"phi"}, {"gamma"}, {"k", true}};
  const std::vector<tkb::ArraySpec> arrays = {
      {"d", DType::f64, 1, "[nd]", {}, "", "m", "distance of the tip from the first joint's axis (fixed kind only)", opt},
      {"z", DType::f64, 1, "[nz]", {}, "", "m", "tip height in the base frame"},
      {"phi", DType::f64, 1, "[nphi]", {}, "", "rad", "throw yaw relative to the outward radial direction"},
      {"gamma", DType::f64, 1, "[ngamma]", {}, "", "rad", "throw pitch"},
      {"vmax", DType::f64, -1, "KEYS [+K]", {}, "", "m/s", "best tip speed along the cell's direction; 0 in an empty cell", req, keys_axes},
      {"config", DType::i32, -1, "KEYS [+K]", {}, "", "", "row of `configs` reaching `vmax`; -1 = empty cell", req, keys_axes},
      {"configs", DType::f64, 2, "[M, n]", {}, joints, "rad", "joint positions; distinct, in mesh order"},
      {"tip_pos", DType::f64, 2, "[M, 3]", {{"x", "m", ""}, {"y", "m", ""}, {"z", "m", ""}}, "", "m",
       "tip position of each row of `configs`"},
      {"config_mesh_index", DType::i64, 1, "[M]", {}, "", "",
       "flat joint-mesh index of each row (ascending; last meshed joint fastest)"},
      {"dq_max", DType::f64, -1, "KEYS [+K] x n", {}, joints, "rad/s", "joint velocity reaching `vmax` along the cell's direction", req, keys_axes},
  };
  std::vector<tkb::KeySpec> keys = {
      {"kind", MetaType::choice, "", "key grid: (d, z, phi, gamma) for the fixed base, (z, phi, gamma) for the mobile one", req,
       {kind_name(HedgehogKind::fixed), kind_name(HedgehogKind::mobile)}},
      {"lp", MetaType::choice, "", "`pinv`: report's LP, `dq = s J+ u`; `full`: any `dq` with `Jv dq = s u`", req,
       {lp_name(HedgehogLp::pinv), lp_name(HedgehogLp::full)}},
      {"cartesian_limit", MetaType::boolean, "", "whether `vmax` is capped by the limits profile's Cartesian speed"},
      {"cap", MetaType::real, "m/s", "the speed cap applied to every `vmax` (`inf` when `cartesian_limit` is false)"},
      {"speed_limits", MetaType::choice, "", "`stoppable`: each meshed joint's speed bound is min(dq_max, sqrt(2 ddq_max d)), "
       "d the distance to its nearer position limit (the arm reaches and brakes from every stored speed); `constant`: "
       "dq_max (the report's model; files without the key)", tkb::Presence::optional, {"stoppable", "constant"}},
      {"accel_cap", MetaType::boolean, "", "whether each `vmax` was capped so that the tip's own acceleration J̇(q) q̇ "
       "at that speed is within the profile's Cartesian acceleration limits (files without the key: false)",
       tkb::Presence::optional},
      {"mount", MetaType::choice, "", "configurations within `clearance` of this mount (at any turn of joint 1) or of "
       "the arm itself were left out; absent: every configuration was kept (`--no-scene`)", tkb::Presence::optional,
       {"pedestal", "table"}},
      {"mount_size", MetaType::list, "m", "x, y extent of the mount block", tkb::Presence::optional},
      {"collision", MetaType::text, "", "the arm's collision file (docs/robot.md), path as given", tkb::Presence::optional},
      {"collision_sha256", MetaType::sha256, "", "SHA-256 of that file", tkb::Presence::optional},
      {"clearance", MetaType::real, "m", "clearance of the configurations from the mount and the arm", tkb::Presence::optional},
      {"joints", MetaType::text, "", "chain joint names, comma-separated (the `n` columns)"},
      {"mesh_joints", MetaType::text, "", "meshed joints, comma-separated"},
      {"mesh", MetaType::text, "rad", "per meshed joint `name=START:STEP:COUNT`"},
      {"mesh_size", MetaType::integer, "", "configurations in the whole mesh"},
      {"q_hold", MetaType::list, "rad", "value of every joint when not meshed"},
      {"held", MetaType::text, "", "why each held joint is held (`none` when none is)"},
      {"dq", MetaType::real, "rad", "mesh step"},
      {"joint_margin", MetaType::real, "rad", "margin kept inside each position limit"},
      {"sv_min", MetaType::real, "", "singular-value filter threshold"},
      {"sv_jacobian", MetaType::choice, "", "Jacobian the filter tests: `full` (6 x n geometric) or `linear` (its 3 x n linear rows)",
       req, {sv_jacobian_name(SvJacobian::full), sv_jacobian_name(SvJacobian::linear)}},
      {"bin", MetaType::choice, "", "how tips are grouped into (d, z) cells", req,
       {binning_name(Binning::nearest), binning_name(Binning::tolerance)}},
      {"tol", MetaType::real, "m", "binning tolerance (recorded for both rules)"},
      {"keep", MetaType::integer, "", "K: best configurations kept per cell"},
      {"grid_d", MetaType::range, "m", "key grid of `d` (fixed kind only)", opt},
      {"grid_z", MetaType::range, "m", "key grid of `z`"},
      {"grid_phi", MetaType::range, "rad", "key grid of `phi`"},
      {"grid_gamma", MetaType::range, "rad", "key grid of `gamma`"},
      {"units", MetaType::text, "", "human-readable units"},
      {"shard", MetaType::text, "", "`K/N`: the mesh rows (every value of the last meshed joint, the others fixed; row `r` is mesh indices `[r C, (r+1) C)`, `C` that joint's count) with `r mod N = K-1` (`1/1` unsharded or merged)",
       req, {}, "", true},
      {"shard_rule", MetaType::choice, "", "how `shard` splits the mesh: `rows` (above); absent in files written before the rule, which took contiguous index ranges and cannot be merged with these", opt, {"rows"}},
      {"merged_from", MetaType::text, "", "merged files only: `N shards`", opt, {}, "", true},
  };
  keys.push_back(limit_scale_key());
  for (const HedgehogCountKey& c : hedgehog_count_keys())
    keys.push_back({c.key, MetaType::integer, "", c.description, req, {}, "", true});
  return tkb::schema_with_provenance(tkb::kKindHedgehog, true, arrays, keys);
}

}  // namespace

const std::vector<HedgehogCountKey>& hedgehog_count_keys() {
  static const std::vector<HedgehogCountKey> keys = {
      {"shard_mesh_size", &HedgehogCounts::shard_mesh, "configurations in this shard's part of the mesh"},
      {"binned", &HedgehogCounts::binned, "(configuration, cell) pairs whose tip landed in a cell"},
      {"used", &HedgehogCounts::used, "of these, the pairs that also passed the singular-value filter"},
      {"evaluated", &HedgehogCounts::evaluated, "(configuration, cell, direction) triples considered"},
      {"lp_solves", &HedgehogCounts::solves, "full-LP dual solves run (the rest pruned by bounds)"},
      {"lp_fallbacks", &HedgehogCounts::fallback, "primal recoveries done by the general simplex"},
  };
  return keys;
}

const tkb::Schema& hedgehog_schema() {
  static const tkb::Schema s = make();
  return s;
}

}  // namespace throwkit
