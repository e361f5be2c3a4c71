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
      {"obstacles", MetaType::integer, "", "extra obstacle boxes planned around", Presence::optional},
      {"collision", MetaType::text, "", "the arm's collision file (docs/robot.md), path as given", Presence::optional},
      {"collision_sha256", MetaType::sha256, "", "SHA-256 of that file", Presence::optional},
      {"obstacle_boxes", MetaType::text, "m", "those boxes, `NAME:cx,cy,cz,sx,sy,sz` (centre and size) separated by `;`",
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
  if (!r.collision.empty()) {
    w.set_meta("collision", r.collision);
    w.set_meta("collision_sha256", r.collision_sha256);
  }
  if (!s.obstacles.empty()) {
    std::string text;
    for (const Aabb& b : s.obstacles) {
      const Eigen::Vector3d c = 0.5 * (b.lo + b.hi), d = b.hi - b.lo;
      const double v[6] = {c.x(), c.y(), c.z(), d.x(), d.y(), d.z()};
      text += (text.empty() ? "" : ";") + b.name + ":" + list(v, 6);
    }
    w.set_meta("obstacle_boxes", text);
  }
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
  r.collision = f.meta("collision").value_or("");
  r.collision_sha256 = f.meta("collision_sha256").value_or("");
  const std::string boxes = f.meta("obstacle_boxes").value_or("");
  for (size_t at = 0; !boxes.empty() && at <= boxes.size();) {
    const size_t end = std::min(boxes.find(';', at), boxes.size());
    const std::string item = boxes.substr(at, end - at);
    const size_t colon = item.rfind(':');
    double v[6];
    bool ok = colon != std::string::npos && colon > 0;
    size_t p = colon + 1;
    for (int i = 0; ok && i < 6; ++i) {
      const size_t comma = std::min(item.find(',', p), item.size());
      ok = parse_finite(item.substr(p, comma - p), v[i]) && (i < 3 || v[i] > 0) && ((i == 5) == (comma == item.size()));
      p = comma + 1;
    }
    if (!ok) throw file_error(f.path(), "metadata 'obstacle_boxes': '" + item + "' is not NAME:cx,cy,cz,sx,sy,sz");
    Aabb b;
    b.name = item.substr(0, colon);
    b.lo = Eigen::Vector3d(v[0] - v[3] / 2, v[1] - v[4] / 2, v[2] - v[5] / 2);
    b.hi = Eigen::Vector3d(v[0] + v[3] / 2, v[1] + v[4] / 2, v[2] + v[5] / 2);
    r.scene.obstacles.push_back(b);
    at = end + 1;
  }
  try {
    check_scene(r.scene, r.ground_z);
  } catch (const Error& e) {
    throw file_error(f.path(), std::string("recorded scene: ") + e.what());
  }
  return r;
}

}  // namespace throwkit::scene
