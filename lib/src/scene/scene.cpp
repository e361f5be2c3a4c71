// The fixed world of a throw (docs/robot.md, "The scene").
#include "throwkit/scene/scene.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "throwkit/core/error.hpp"
#include "throwkit/core/line_words.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::scene {

namespace {

std::string g6(double v) { return format_printf("%.6g", v); }

// A slab far wider than any throw reaches stands for the ground plane.
constexpr double kGroundHalf = 1e4;

bool overlap(const Aabb& a, const Aabb& b) {
  return (a.lo.array() < b.hi.array()).all() && (b.lo.array() < a.hi.array()).all();
}

}  // namespace

const char* mount_kind_name(MountKind k) { return k == MountKind::table ? "table" : "pedestal"; }

double default_ground_z(double lowest_target_z, const TargetBox& box) {
  return std::min(lowest_target_z - box.size.z() - box.floor - 0.1, 0.0);
}

double run_ground_z(const Scene& s, double lowest_target_z) {
  return std::isnan(s.ground_z) ? default_ground_z(std::min(lowest_target_z, 0.0), s.box) : s.ground_z;
}

void check_scene(const Scene& s, double ground_z) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!(positive(s.mount.size.x()) && positive(s.mount.size.y()) && s.mount.size.maxCoeff() <= 100))
    throw ValueError("mount_size", "mount size must be two lengths in (0, 100] [m], got " + g6(s.mount.size.x()) +
                                       "," + g6(s.mount.size.y()));
  if (!(positive(s.box.size.x()) && positive(s.box.size.y()) && positive(s.box.size.z())))
    throw ValueError("box_size", "box size must be three lengths > 0 [m], got " + g6(s.box.size.x()) + "," +
                                     g6(s.box.size.y()) + "," + g6(s.box.size.z()));
  if (!positive(s.box.wall)) throw ValueError("box_wall", "box wall thickness must be > 0 [m], got " + g6(s.box.wall));
  if (!positive(s.box.floor))
    throw ValueError("box_floor", "box floor thickness must be > 0 [m], got " + g6(s.box.floor));
  if (!(std::isfinite(ground_z) && ground_z <= 0 && ground_z > -100))
    throw ValueError("ground_z", "ground height must be in (-100, 0] [m] (not above the robot base), got " + g6(ground_z));
  if (!(std::isfinite(s.clearance) && s.clearance >= 0 && s.clearance <= 0.5))
    throw ValueError("clearance", "clearance must be in [0, 0.5] [m], got " + g6(s.clearance));
  for (const Aabb& o : s.obstacles) {
    // an obstacle that holds the base axis just above the mount swallows the robot's base
    const Eigen::Vector3d base(0, 0, 0.05);
    if (point_box_distance(base, o) == 0)
      throw ValueError("obstacle", "obstacle '" + o.name + "' swallows the robot base (it holds the point 0, 0, 0.05)");
  }
}

std::vector<Aabb> mount_and_ground(const Scene& s, double ground_z) {
  Aabb block;
  block.lo = Eigen::Vector3d(-s.mount.size.x() / 2, -s.mount.size.y() / 2, ground_z);
  block.hi = Eigen::Vector3d(s.mount.size.x() / 2, s.mount.size.y() / 2, 0);
  block.name = mount_kind_name(s.mount.kind);
  block.mount = true;
  Aabb ground;
  ground.lo = Eigen::Vector3d(-kGroundHalf, -kGroundHalf, ground_z - 1);
  ground.hi = Eigen::Vector3d(kGroundHalf, kGroundHalf, ground_z);
  ground.name = "ground";
  // the ground under the mount is where the mount stands: the mount's exemption covers it
  ground.mount = true;
  std::vector<Aabb> out;
  if (ground_z < 0) out.push_back(block);
  out.push_back(ground);
  return out;
}

std::vector<Aabb> box_parts(const Eigen::Vector3d& t, const TargetBox& b) {
  const double hx = b.size.x() / 2, hy = b.size.y() / 2, h = b.size.z(), w = b.wall, fl = b.floor;
  const auto part = [](const char* name, Eigen::Vector3d c, Eigen::Vector3d half) {
    Aabb a;
    a.lo = c - half;
    a.hi = c + half;
    a.name = name;
    return a;
  };
  return {part("box_floor", {t.x(), t.y(), t.z() - h - fl / 2}, {hx + w, hy + w, fl / 2}),
          part("box_wall_xp", {t.x() + hx + w / 2, t.y(), t.z() - h / 2}, {w / 2, hy + w, h / 2}),
          part("box_wall_xn", {t.x() - hx - w / 2, t.y(), t.z() - h / 2}, {w / 2, hy + w, h / 2}),
          part("box_wall_yp", {t.x(), t.y() + hy + w / 2, t.z() - h / 2}, {hx, w / 2, h / 2}),
          part("box_wall_yn", {t.x(), t.y() - hy - w / 2, t.z() - h / 2}, {hx, w / 2, h / 2})};
}

std::vector<Aabb> world_for(const Scene& s, const Eigen::Vector3d& target, double ground_z) {
  std::vector<Aabb> out = mount_and_ground(s, ground_z);
  for (const Aabb& a : box_parts(target, s.box)) out.push_back(a);
  for (const Aabb& a : s.obstacles) out.push_back(a);
  return out;
}

void check_box_placement(const Eigen::Vector3d& t, const Scene& s, double ground_z) {
  const TargetBox& box = s.box;
  const double hx = box.size.x() / 2 + box.wall, hy = box.size.y() / 2 + box.wall;
  Aabb outer;
  outer.lo = Eigen::Vector3d(t.x() - hx, t.y() - hy, t.z() - box.size.z() - box.floor);
  outer.hi = Eigen::Vector3d(t.x() + hx, t.y() + hy, t.z());
  const std::string where = "box of outer size " + g6(2 * hx) + " x " + g6(2 * hy) + " m at target (" + g6(t.x()) +
                            ", " + g6(t.y()) + ", " + g6(t.z()) + ")";
  for (const Aabb& m : mount_and_ground(s, ground_z))
    if (m.name != "ground" && overlap(outer, m))
      throw ValueError("box_size", where + " intersects the " + m.name + " (" + g6(s.mount.size.x()) + " x " +
                                       g6(s.mount.size.y()) + " m under the base)");
  const double dx = std::max(std::abs(t.x()) - hx, 0.0), dy = std::max(std::abs(t.y()) - hy, 0.0);
  if (outer.hi.z() > 0 && std::hypot(dx, dy) < kBaseRadius)
    throw ValueError("box_size", where + " intersects the robot base (radius " + g6(kBaseRadius) + " m about x = y = 0)");
  for (const Aabb& o : s.obstacles)
    if (overlap(outer, o)) throw ValueError("box_size", where + " intersects obstacle '" + o.name + "'");
  if (s.mount.kind == MountKind::table && outer.lo.z() < 0)
    throw ValueError("box_size", where + " reaches below the table top (z = 0), on which boxes stand");
  if (outer.lo.z() < ground_z)
    throw ValueError("ground_z", where + " reaches below the ground at z = " + g6(ground_z) + " m");
}

std::vector<Aabb> read_obstacles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw file_error(path, "cannot open scene file");
  std::vector<Aabb> out;
  std::string line;
  for (long no = 1; std::getline(in, line); ++no) {
    const std::vector<std::string> w = line_words(line);
    if (w.empty()) continue;
    if (w.size() != 6 && w.size() != 7)
      throw file_error(path, "line " + std::to_string(no) + ": want 'cx cy cz sx sy sz [name]', got " +
                                 std::to_string(w.size()) + " fields");
    double v[6];
    for (int i = 0; i < 6; ++i) {
      if (!parse_finite(w[static_cast<size_t>(i)], v[i]) || !std::isfinite(v[i]) || std::abs(v[i]) > 1000)
        throw file_error(path, "line " + std::to_string(no) + ": '" + w[static_cast<size_t>(i)] +
                                   "' is not a finite number within 1 km");
      if (i >= 3 && !(v[i] > 0))
        throw file_error(path, "line " + std::to_string(no) + ": a size must be > 0, got " + w[static_cast<size_t>(i)]);
    }
    Aabb a;
    a.lo = Eigen::Vector3d(v[0] - v[3] / 2, v[1] - v[4] / 2, v[2] - v[5] / 2);
    a.hi = Eigen::Vector3d(v[0] + v[3] / 2, v[1] + v[4] / 2, v[2] + v[5] / 2);
    a.name = w.size() == 7 ? w[6] : "obstacle" + std::to_string(out.size() + 1);
    if (a.name.find_first_of(",;:\"") != std::string::npos)
      throw file_error(path, "line " + std::to_string(no) + ": a name may not hold , ; : or \", got '" + a.name + "'");
    out.push_back(a);
  }
  return out;
}

}  // namespace throwkit::scene
