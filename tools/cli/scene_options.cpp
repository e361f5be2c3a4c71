#include "cli/scene_options.hpp"

#include "cli/parse.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"

namespace throwkit::cli {

namespace {

enum : int {
  kNoScene = OptionGroup::kGroupIds + 0x200, kMount, kPedestal, kTable, kClearance, kGround, kBox, kBoxWall,
  kBoxFloor, kSceneFile, kLinkRadius, kCollision
};

void line(std::FILE* out, const char* option, const std::string& what) {
  std::fprintf(out, "%-27s%s\n", option, what.c_str());
}

Eigen::Vector2d vec2(const char* flag, const std::string& text) {
  const std::vector<double> v = parse_list(flag, text, 2);
  return {v[0], v[1]};
}

}  // namespace

std::vector<LongOption> SceneOptions::options() const {
  std::vector<LongOption> o = {{"no-scene", no_argument, kNoScene},        {"mount", required_argument, kMount},
                               {"pedestal-size", required_argument, kPedestal}, {"table-size", required_argument, kTable},
                               {"clearance", required_argument, kClearance},
                               {"collision", required_argument, kCollision}};
  if (with_box_)
    for (const LongOption& b : std::vector<LongOption>{{"ground-z", required_argument, kGround},
                                                       {"box-size", required_argument, kBox},
                                                       {"box-wall", required_argument, kBoxWall},
                                                       {"box-floor", required_argument, kBoxFloor},
                                                       {"scene", required_argument, kSceneFile},
                                                       {"link-radius", required_argument, kLinkRadius}})
      o.push_back(b);
  return o;
}

void SceneOptions::parse(int id, const std::string& arg) {
  switch (id) {
    case kNoScene: enabled = false; break;
    case kMount:
      if (arg != "pedestal" && arg != "table") throw usage_error("--mount: '" + arg + "' is not one of pedestal, table");
      scene_.mount.kind = arg == "table" ? scene::MountKind::table : scene::MountKind::pedestal;
      break;
    case kPedestal: pedestal_ = vec2("--pedestal-size", arg); break;
    case kTable: table_ = vec2("--table-size", arg); break;
    case kClearance: scene_.clearance = parse_double("--clearance", arg); break;
    case kGround: scene_.ground_z = parse_double("--ground-z", arg); break;
    case kBox: {
      const std::vector<double> v = parse_list("--box-size", arg, 3);
      scene_.box.size = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    }
    case kBoxWall: scene_.box.wall = parse_double("--box-wall", arg); break;
    case kBoxFloor: scene_.box.floor = parse_double("--box-floor", arg); break;
    case kSceneFile: scene_file = arg; break;
    case kCollision: collision_file = arg; break;
    case kLinkRadius:
      link_radius = parse_double("--link-radius", arg);
      if (!(link_radius > 0 && link_radius <= 1)) throw usage_error("--link-radius: must be in (0, 1] m, got " + arg);
      break;
  }
}

void SceneOptions::help(std::FILE* out) const {
  line(out, "      --no-scene", with_box_ ? "no clearance checks (the mount, the ground, the box, obstacles, the arm"
                                          : "keep configurations that touch the mount or the arm itself");
  line(out, "", with_box_ ? "itself, the flying ball): as without a scene, to compare [checked]"
                          : "(the report's hedgehog) [left out]");
  line(out, "      --mount M", "pedestal (a column under the base) or table (a wide top at z = 0");
  line(out, "", "on which boxes stand) [pedestal]");
  line(out, "      --pedestal-size X,Y", "the pedestal's extent [m] [0.5,0.5]");
  line(out, "      --table-size X,Y", "the table's extent [m] [" + format_double(scene::kDefaultTableSize.x()) + "," +
                                         format_double(scene::kDefaultTableSize.y()) + "]");
  line(out, "      --clearance M", "distance the arm keeps from the scene and itself [m] [" +
                                      format_double(scene::kDefaultClearance) + "]");
  line(out, "      --collision FILE", "the arm's collision shapes, one a line: LINK sphere x y z r or");
  line(out, "", "LINK capsule ax ay az bx by bz r [m] in LINK's frame [the URDF's; Franka's");
  line(out, "", "capsules for the Panda and FR3; capsules along the links]");
  if (!with_box_) return;
  line(out, "      --ground-z Z", "ground height [m] [0.1 m below the lowest box floor, at most 0]");
  line(out, "      --box-size X,Y,H", "inner box size; the floor is H below the target [0.25,0.25,0.15]");
  line(out, "      --box-wall T", "wall thickness [m] [0.02]");
  line(out, "      --box-floor T", "floor thickness [m] [0.1]");
  line(out, "      --scene FILE", "obstacle boxes, one a line: cx cy cz sx sy sz [name]");
  line(out, "      --link-radius R", "capsule radius along the links of a URDF without collision shapes");
  line(out, "", "[m] [" + format_double(scene::kDefaultLinkRadius) + "]");
}

std::vector<scene::NamedCapsule> SceneOptions::collision_shapes() const {
  if (collision_file.empty()) return {};
  return scene::read_collision_file(collision_file);
}

scene::Scene SceneOptions::scene() const {
  scene::Scene s = scene_;
  if (pedestal_ && s.mount.kind != scene::MountKind::pedestal) throw usage_error("--pedestal-size: needs --mount pedestal");
  if (table_ && s.mount.kind != scene::MountKind::table) throw usage_error("--table-size: needs --mount table");
  s.mount.size = s.mount.kind == scene::MountKind::table ? table_.value_or(scene::kDefaultTableSize)
                                                        : pedestal_.value_or(Eigen::Vector2d(0.5, 0.5));
  if (!scene_file.empty()) s.obstacles = scene::read_obstacles(scene_file);
  return s;
}

}  // namespace throwkit::cli
