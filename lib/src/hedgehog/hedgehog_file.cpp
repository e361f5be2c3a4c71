#include "throwkit/hedgehog/hedgehog_file.hpp"
#include "throwkit/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "throwkit/core/format.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/hedgehog/hedgehog_schema.hpp"
#include "throwkit/io/provenance.hpp"
#include "throwkit/io/schema.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/sha256.hpp"
#include "throwkit/io/tkb.hpp"
#include "throwkit/robot/robot_provenance.hpp"

namespace throwkit {

namespace {



std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

//! Key grid dimensions (+ K axis when keep > 1).
std::vector<int64_t> key_shape(const HedgehogGrid& g, int keep) {
  std::vector<int64_t> s;
  if (g.kind == HedgehogKind::fixed) s.push_back(g.d.count);
  s.insert(s.end(), {g.z.count, g.phi.count, g.gamma.count});
  if (keep > 1) s.push_back(keep);
  return s;
}

std::vector<double> axis_values(const GridAxis& a) {
  std::vector<double> v(a.count);
  for (int64_t i = 0; i < a.count; ++i) v[i] = a.value(i);
  return v;
}

GridAxis parse_axis(const tkb::File& f, const std::string& key) {
  const std::string text = f.meta_required(key);
  double v[3];
  std::string::size_type begin = 0;
  for (int k = 0; k < 3; ++k) {
    const auto colon = k < 2 ? text.find(':', begin) : std::string::npos;
    if (k < 2 && colon == std::string::npos)
      throw file_error(f.path(), "metadata '" + key + "' is not START:STEP:STOP: '" + text + "'");
    if (!parse_finite(text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin), v[k]))
      throw file_error(f.path(), "metadata '" + key + "' is not START:STEP:STOP: '" + text + "'");
    begin = colon + 1;
  }
  GridAxis a;
  a.start = v[0];
  a.step = v[1];
  a.count = a.step > 0 ? static_cast<int64_t>(std::llround((v[2] - v[0]) / v[1])) + 1 : 1;
  if (a.count < 1) throw file_error(f.path(), "metadata '" + key + "' describes an empty axis");
  return a;
}

int64_t meta_int(const tkb::File& f, const std::string& key, int64_t fallback) {
  auto v = f.meta(key);
  if (!v) return fallback;
  long long x = 0;
  if (!parse_integer(*v, x)) throw file_error(f.path(), "metadata '" + key + "' is not an integer");
  return x;
}

void check_shape(const tkb::File& f, const tkb::ArrayInfo& a, const std::vector<int64_t>& want) {
  if (a.shape != want) {
    std::string w, got;
    for (auto x : want) w += (w.empty() ? "" : "x") + std::to_string(x);
    for (auto x : a.shape) got += (got.empty() ? "" : "x") + std::to_string(x);
    throw file_error(f.path(), "array '" + a.name + "' has shape " + got + ", the grids need " + w);
  }
}

std::string meta_get(const Metadata& m, const std::string& key) {
  for (const auto& kv : m)
    if (kv.first == key) return kv.second;
  return "";
}

void meta_set(Metadata& m, const std::string& key, const std::string& value) {
  for (auto& kv : m)
    if (kv.first == key) {
      kv.second = value;
      return;
    }
  m.emplace_back(key, value);
}

}  // namespace

bool hedgehog_key_may_differ(const std::string& key) {
  const tkb::KeySpec* k = hedgehog_schema().key(key);
  return k && k->varies;
}

Metadata hedgehog_metadata(const HedgehogOptions& opt, const HedgehogSetup& setup, const RobotModel& robot,
                           const std::string& limits_path, const std::string& command) {
  tkb::Provenance prov = robot_provenance(robot, limits_path);
  prov.tool = "hedgehog-build";
  prov.command = command;
  Metadata m = tkb::provenance_metadata(prov, true);
  auto add = [&](const std::string& k, const std::string& v) { m.emplace_back(k, v); };
  add("kind", kind_name(opt.grid.kind));
  add("lp", lp_name(opt.lp));
  add("cartesian_limit", tkb::format_bool(opt.cartesian_limit));
  add("cap", format_double(setup.cap));
  add("speed_limits", opt.stoppable ? "stoppable" : "constant");
  add("accel_cap", tkb::format_bool(opt.accel_cap));
  if (opt.scene) {
    add("mount", scene::mount_kind_name(opt.mount.kind));
    add("mount_size", format_double(opt.mount.size.x()) + "," + format_double(opt.mount.size.y()));
    add("clearance", format_double(opt.clearance));
    if (!opt.collision_file.empty()) {
      add("collision", opt.collision_file);
      add("collision_sha256", sha256_file_hex(opt.collision_file));
    }
  }
  add("joints", join(setup.joint_names, ","));
  std::vector<std::string> meshed, hold;
  for (int i : setup.mesh.joints) meshed.push_back(setup.joint_names[i]);
  for (int i = 0; i < setup.mesh.dof(); ++i) hold.push_back(format_double(setup.mesh.q_hold(i)));
  add("mesh_joints", join(meshed, ","));
  add("mesh", setup.mesh.describe(setup.joint_names));
  add("mesh_size", std::to_string(setup.mesh.size()));
  add("q_hold", join(hold, ","));
  add("held", setup.selection.notes.empty() ? "none" : join(setup.selection.notes, "; "));
  add("dq", format_double(opt.dq));
  add("joint_margin", format_double(opt.joint_margin));
  add("sv_min", format_double(opt.sv_min));
  add("sv_jacobian", sv_jacobian_name(opt.sv_jacobian));
  add("bin", binning_name(opt.bin));
  add("tol", format_double(opt.tol));
  add("keep", std::to_string(opt.keep));
  if (opt.grid.kind == HedgehogKind::fixed) add("grid_d", opt.grid.d.to_string());
  add("grid_z", opt.grid.z.to_string());
  add("grid_phi", opt.grid.phi.to_string());
  add("grid_gamma", opt.grid.gamma.to_string());
  add("units", "d,z,tip_pos [m]; phi,gamma,configs [rad]; vmax [m/s]; dq_max [rad/s]");
  add("shard", std::to_string(opt.shard) + "/" + std::to_string(opt.shards));
  add("shard_rule", "rows");
  return m;
}

void write_hedgehog(const std::string& path, const Hedgehog& h, const Metadata& meta,
                    const std::vector<std::string>& joint_names) {
  tkb::SchemaWriter w(hedgehog_schema());
  for (const auto& kv : meta) w.set_meta(kv.first, kv.second);
  for (const HedgehogCountKey& c : hedgehog_count_keys()) w.set_meta(c.key, h.counts.*c.field);

  const HedgehogGrid& g = h.grid;
  if (g.kind == HedgehogKind::fixed) {
    auto v = axis_values(g.d);
    w.add_array<double>("d", v.data(), {g.d.count});
  }
  for (auto [name, axis] : {std::pair<const char*, const GridAxis*>{"z", &g.z}, {"phi", &g.phi}, {"gamma", &g.gamma}}) {
    auto v = axis_values(*axis);
    w.add_array<double>(name, v.data(), {axis->count});
  }
  const std::vector<int64_t> shape = key_shape(g, h.keep);
  w.add_array<double>("vmax", h.vmax.data(), shape);
  const std::vector<int32_t> idx = h.config_index();
  w.add_array<int32_t>("config", idx.data(), shape);
  const int64_t M = static_cast<int64_t>(h.config_mesh.size());
  w.add_array<double>("configs", h.configs.data(), {M, h.dof}, joint_names);
  w.add_array<double>("tip_pos", h.tip_pos.data(), {M, 3}, {"x", "y", "z"});
  w.add_array<int64_t>("config_mesh_index", h.config_mesh.data(), {M});
  std::vector<int64_t> dshape = shape;
  dshape.push_back(h.dof);
  w.add_array<double>("dq_max", h.dq_max.data(), dshape, joint_names);
  w.write(path);
}

MappedHedgehog map_hedgehog(const std::string& path) {
  MappedHedgehog out{tkb::open(path, hedgehog_schema()), {}, {}, {}, nullptr, {}};
  const tkb::File& f = out.file;
  out.meta = f.metadata();
  HedgehogView& h = out.view;
  const std::string kind = f.meta_required("kind");
  if (kind == "fixed") h.grid.kind = HedgehogKind::fixed;
  else if (kind == "mobile") h.grid.kind = HedgehogKind::mobile;
  else throw file_error(path, "metadata 'kind' is '" + kind + "', need fixed or mobile");
  if (h.grid.kind == HedgehogKind::fixed) h.grid.d = parse_axis(f, "grid_d");
  h.grid.z = parse_axis(f, "grid_z");
  h.grid.phi = parse_axis(f, "grid_phi");
  h.grid.gamma = parse_axis(f, "grid_gamma");
  h.keep = static_cast<int>(meta_int(f, "keep", 1));
  if (h.keep < 1) throw file_error(path, "metadata 'keep' must be >= 1");

  const std::vector<int64_t> shape = key_shape(h.grid, h.keep);
  const auto& vmax_a = f.require("vmax", tkb::DType::f64);
  check_shape(f, vmax_a, shape);
  const auto& cfg_a = f.require("config", tkb::DType::i32);
  check_shape(f, cfg_a, shape);
  const auto& configs_a = f.require("configs", tkb::DType::f64, 2);
  const int64_t M = configs_a.shape[0];
  h.dof = static_cast<int>(configs_a.shape[1]);
  out.joint_names = configs_a.columns;
  check_shape(f, f.require("tip_pos", tkb::DType::f64), {M, 3});
  check_shape(f, f.require("config_mesh_index", tkb::DType::i64), {M});
  std::vector<int64_t> dshape = shape;
  dshape.push_back(h.dof);
  check_shape(f, f.require("dq_max", tkb::DType::f64), dshape);

  const auto vmax = f.vector<double>("vmax");
  const auto cfg = f.vector<int32_t>("config");
  const auto mesh = f.vector<int64_t>("config_mesh_index");
  for (int64_t r = 1; r < M; ++r)
    if (mesh(r) <= mesh(r - 1)) throw file_error(path, "config_mesh_index is not strictly ascending");
  for (Eigen::Index s = 0; s < cfg.size(); ++s)
    if (cfg(s) < -1 || cfg(s) >= M) throw file_error(path, "config index " + std::to_string(cfg(s)) + " out of range");
  h.slots = vmax.size();
  h.configs_count = M;
  h.vmax = vmax.data();
  h.config_row = cfg.data();
  h.dq_max = f.vector<double>("dq_max").data();
  h.configs = f.vector<double>("configs").data();
  h.tip_pos = f.vector<double>("tip_pos").data();
  out.config_mesh = mesh.data();
  out.counts.mesh = meta_int(f, "mesh_size", 0);
  for (const HedgehogCountKey& c : hedgehog_count_keys()) out.counts.*c.field = meta_int(f, c.key, 0);
  return out;
}

HedgehogFile read_hedgehog(const std::string& path) {
  const MappedHedgehog m = map_hedgehog(path);
  const HedgehogView& v = m.view;
  HedgehogFile out;
  out.meta = m.meta;
  out.joint_names = m.joint_names;
  Hedgehog& h = out.hedgehog;
  h.grid = v.grid;
  h.keep = v.keep;
  h.dof = v.dof;
  h.counts = m.counts;
  const size_t S = static_cast<size_t>(v.slots), M = static_cast<size_t>(v.configs_count), n = static_cast<size_t>(v.dof);
  h.vmax.assign(v.vmax, v.vmax + S);
  h.config_mesh.assign(m.config_mesh, m.config_mesh + M);
  h.configs.assign(v.configs, v.configs + M * n);
  h.tip_pos.assign(v.tip_pos, v.tip_pos + M * 3);
  h.dq_max.assign(v.dq_max, v.dq_max + S * n);
  h.slot_mesh.resize(S);
  for (size_t s = 0; s < S; ++s) h.slot_mesh[s] = v.config_row[s] < 0 ? -1 : h.config_mesh[v.config_row[s]];
  return out;
}

HedgehogFile merge_hedgehog_files(const std::vector<std::string>& paths) {
  if (paths.empty()) throw ValueError("merge_inputs", "no shard files to merge");
  std::vector<HedgehogFile> in;
  for (const auto& p : paths) in.push_back(read_hedgehog(p));
  const Metadata& base = in[0].meta;
  std::map<long, std::string> seen;  // shard K -> file
  long N = -1;
  for (size_t f = 0; f < in.size(); ++f) {
    const Metadata& m = in[f].meta;
    // Every comparable key must be present in both with the same value.
    for (const Metadata* a : {&base, &m})
      for (const auto& kv : *a) {
        if (hedgehog_key_may_differ(kv.first)) continue;
        const bool in_base = std::any_of(base.begin(), base.end(), [&](auto& x) { return x.first == kv.first; });
        const bool in_m = std::any_of(m.begin(), m.end(), [&](auto& x) { return x.first == kv.first; });
        if (!in_base || !in_m)
          throw file_error(paths[f], "metadata '" + kv.first + "' is in only one of it and " + paths[0] +
                                         ": not shards of one build");
        const std::string vb = meta_get(base, kv.first), vm = meta_get(m, kv.first);
        if (vb != vm)
          throw file_error(paths[f], "'" + kv.first + "' is '" + vm + "' but " + paths[0] + " has '" + vb +
                                         "': not shards of one build");
      }
    const std::string sh = meta_get(m, "shard");
    long k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(sh.c_str(), "%ld/%ld%c", &k, &n, &tail) != 2 || k < 1 || n < 1 || k > n)
      throw file_error(paths[f], "metadata 'shard' is '" + sh + "', need K/N");
    if (N < 0) N = n;
    if (n != N)
      throw file_error(paths[f], "is shard " + sh + " but " + paths[0] + " is one of " + std::to_string(N));
    if (seen.count(k)) throw file_error(paths[f], "shard " + sh + " is also given as " + seen[k]);
    seen[k] = paths[f];
  }
  for (long k = 1; k <= N; ++k)
    if (!seen.count(k))
      throw input_error("shard " + std::to_string(k) + "/" + std::to_string(N) + " is missing from the merge inputs");
  std::vector<Hedgehog> parts;
  for (auto& f : in) parts.push_back(std::move(f.hedgehog));
  HedgehogFile out;
  out.hedgehog = merge_hedgehogs(parts);
  out.joint_names = in[0].joint_names;
  for (const auto& kv : base)
    if (!hedgehog_key_may_differ(kv.first) || kv.first == "shard") out.meta.push_back(kv);
  meta_set(out.meta, "shard", "1/1");
  meta_set(out.meta, "merged_from", std::to_string(N) + " shards");
  return out;
}

}  // namespace throwkit
