#include "throwkit/scene/scene_meta.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"

namespace throwkit::scene {

namespace {

std::string list(const double* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? "," : "") + format_double(v[i]);
  return s;
}

void parse_list(const tkb::File& f, const std::string& key, double* v, int n) {
  const std::string text = f.meta_required(key);
  size_t at = 0;
  for (int i = 0; i < n; ++i) {
    const size_t comma = text.find(',', at);
    const std::string part = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    if (!parse_finite(part, v[i]) || (i + 1 < n) != (comma != std::string::npos))
      throw file_error(f.path(), "metadata '" + key + "' must be " + std::to_string(n) + " numbers, got '" + text + "'");
    at = comma + 1;
  }
}

}  // namespace

std::vector<tkb::KeySpec> scene_keys() {
  using tkb::MetaType;
  using tkb::Presence;
  return {
      {"mount", MetaType::choice, "", "what the robot stands on", Presence::optional, {"pedestal", "table"}},
      {"mount_size", MetaType::list, "m", "x, y extent of the mount block (its top is z = 0)", Presence::optional},
      {"ground_z", MetaType::real, "m", "ground height", Presence::optional},
      {"box_size", MetaType::list, "m", "target box inner x, y extent and depth", Presence::optional},
      {"box_wall", MetaType::real, "m", "target box wall thickness", Presence::optional},
      {"box_floor", MetaType::real, "m", "target box floor thickness", Presence::optional},
      {"clearance", MetaType::real, "m", "clearance the arm kept from the scene and itself", Presence::optional},
      {"obstacles", MetaType::integer, "", "extra obstacle boxes planned around (not recorded here)",
       Presence::optional},
  };
}

void write_scene_meta(tkb::SchemaWriter& w, const SceneRecord& r) {
  const Scene& s = r.scene;
  w.set_meta("mount", mount_kind_name(s.mount.kind));
  w.set_meta("mount_size", list(s.mount.size.data(), 2));
  w.set_meta("ground_z", r.ground_z);
  w.set_meta("box_size", list(s.box.size.data(), 3));
  w.set_meta("box_wall", s.box.wall);
  w.set_meta("box_floor", s.box.floor);
  w.set_meta("clearance", s.clearance);
  w.set_meta("obstacles", static_cast<long>(s.obstacles.size()));
}

std::optional<SceneRecord> read_scene_meta(const tkb::File& f) {
  const std::optional<std::string> mount = f.meta("mount");
  if (!mount) return std::nullopt;
  SceneRecord r;
  r.scene.mount.kind = *mount == "table" ? MountKind::table : MountKind::pedestal;
  parse_list(f, "mount_size", r.scene.mount.size.data(), 2);
  r.ground_z = f.meta_double("ground_z");
  parse_list(f, "box_size", r.scene.box.size.data(), 3);
  r.scene.box.wall = f.meta_double("box_wall");
  r.scene.box.floor = f.meta_double("box_floor");
  r.scene.clearance = f.meta_double("clearance");
  try {
    check_scene(r.scene, r.ground_z);
  } catch (const Error& e) {
    throw file_error(f.path(), std::string("recorded scene: ") + e.what());
  }
  return r;
}

}  // namespace throwkit::scene
