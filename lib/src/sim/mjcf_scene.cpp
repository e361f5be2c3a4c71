// The scene as MJCF text. Geometry choices and their sources: docs/sim.md.
#include "throwkit/sim/mjcf_scene.hpp"

#include <cmath>
#include <sstream>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/ready_pose.hpp"
#include "throwkit/scene/arm_shapes.hpp"

namespace throwkit::sim {

namespace {

// Gripper geometry in the tip (TCP) frame of a Franka Hand: z out of the fingers, y the finger
// axis. Published Panda hand dimensions (docs/sim.md): TCP 0.105 m from the flange, finger joints
// 0.0584 m from the flange.
constexpr double kHandToTcp = 0.105;
constexpr double kFingerBase = 0.0584 - kHandToTcp;  // finger frames' z in the TCP frame
constexpr double kPadHalf[3] = {0.01, 0.004, 0.011};  // pad half sizes x, y (thickness), z
constexpr double kPadCentreZ = -0.0036;                // pad centre's z in the TCP frame
constexpr double kFingerHalf[3] = {0.01, 0.006, 0.027};
// The hand housing below the finger roots, sized to lie inside the planner's hand capsule (radius
// 0.04 m, 0.1 m between its sphere centres along y, 0.04 m above the hand's root): a housing that
// stuck out of it could touch the mount where the planner proved a clearance.
constexpr double kHandHalf[3] = {0.025, 0.06, 0.025};
constexpr double kHandCentre = 0.04;  // above the hand's root [m]
// Collision groups: the object (1) touches the arm (2) and the scenery (4); the arm's links touch
// the scenery too (a kinematic playback cannot be pushed away: throw-sim reports such a contact);
// the gripper's geoms touch the object and the scenery; the planner's hand capsules (8) only the
// scenery; links that sit on the mount only the object.
constexpr const char* kArmBits = "contype=\"2\" conaffinity=\"4\"";
constexpr const char* kOnMountBits = "contype=\"2\" conaffinity=\"0\"";
constexpr const char* kHandProbeBits = "contype=\"8\" conaffinity=\"4\"";
constexpr const char* kSceneryBits = "contype=\"4\" conaffinity=\"0\"";
constexpr const char* kObjectBits = "contype=\"1\" conaffinity=\"6\"";
// Kinematic playback: the arm's joints get a large armature so that within one step a contact
// moves the object, not the arm (its state is set from the trajectory before every step).
constexpr double kArmature = 100;

std::string num(double v) { return format_double(v); }
std::string g6(double v) { return format_printf("%.6g", v); }  // in messages
std::string vec(const KDL::Vector& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string vec3(double x, double y, double z) { return num(x) + " " + num(y) + " " + num(z); }
std::string quat(const KDL::Rotation& r) {
  double x, y, z, w;
  r.GetQuaternion(x, y, z, w);
  return num(w) + " " + num(x) + " " + num(y) + " " + num(z);
}

// A capsule from a to b (a sphere when they coincide), in the current body's frame.
void link_geom(std::ostringstream& o, const std::string& name, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
               double radius, const char* bits) {
  const KDL::Vector ka(a.x(), a.y(), a.z()), kb(b.x(), b.y(), b.z());
  if ((b - a).norm() < 1e-6)
    o << "<geom name=\"" << name << "\" type=\"sphere\" size=\"" << num(radius) << "\" pos=\"" << vec(ka) << "\" "
      << bits << "/>\n";
  else
    o << "<geom name=\"" << name << "\" type=\"capsule\" size=\"" << num(radius) << "\" fromto=\"" << vec(ka) << " "
      << vec(kb) << "\" " << bits << "/>\n";
}

// The planner's capsules of chain segment `segment` (-1: the base, in the world) in that body's frame.
void arm_geoms(std::ostringstream& o, const scene::ArmShapes& shapes, int segment) {
  for (size_t i = 0; i < shapes.shapes().size(); ++i) {
    const scene::ArmShape& s = shapes.shapes()[i];
    if (s.ball || s.segment != segment) continue;
    Eigen::Vector3d a, b;
    shapes.in_segment_frame(static_cast<int>(i), a, b);
    const char* bits = s.fingers || s.hand ? kHandProbeBits : shapes.on_mount(static_cast<int>(i)) ? kOnMountBits : kArmBits;
    link_geom(o, s.name, a, b, s.r, bits);
  }
}

void box_geom(std::ostringstream& o, const std::string& name, double x, double y, double z, double hx, double hy,
              double hz, const char* bits) {
  o << "<geom name=\"" << name << "\" type=\"box\" pos=\"" << vec3(x, y, z) << "\" size=\"" << vec3(hx, hy, hz)
    << "\" " << bits << "/>\n";
}

void finger(std::ostringstream& o, const char* side, double sign) {
  o << "<body name=\"finger_" << side << "\" pos=\"0 0 " << num(kFingerBase) << "\">\n"
    << "<inertial pos=\"0 0 0\" mass=\"0.015\" diaginertia=\"1e-5 1e-5 1e-5\"/>\n"
    << "<joint name=\"finger_joint_" << side << "\" type=\"slide\" axis=\"0 " << num(sign) << " 0\" armature=\""
    << num(kArmature) << "\"/>\n";
  box_geom(o, std::string("pad_") + side, 0, sign * kPadHalf[1], kPadCentreZ - kFingerBase, kPadHalf[0], kPadHalf[1],
           kPadHalf[2], kArmBits);
  box_geom(o, std::string("finger_") + side, 0, sign * (2 * kPadHalf[1] + kFingerHalf[1]), kFingerHalf[2],
           kFingerHalf[0], kFingerHalf[1], kFingerHalf[2], kArmBits);
  o << "</body>\n";
}

// The bottle in its body frame (origin at the top, node 1): a cylinder of the bottle's height and
// radius along the axis (bottle-sim's outline, the neck as wide as the body), and the two-mass
// model's mass, centre of mass and inertia about it. The point masses have no inertia about the
// axis; MuJoCo needs one, and the water as a solid cylinder (m2 R^2 / 2) is used: a planar flip
// does not turn about the axis.
void bottle_body(std::ostringstream& o, const ObjectSpec& obj) {
  const BottleParams& b = obj.bottle;
  const Eigen::Vector3d a = obj.bottle_axis, com = b.com_offset() * a, base = b.height * a;
  const double across = b.inertia_com(), along = 0.5 * b.m2 * b.radius * b.radius;
  const Eigen::Matrix3d I = across * (Eigen::Matrix3d::Identity() - a * a.transpose()) + along * a * a.transpose();
  o << "<inertial pos=\"" << vec3(com.x(), com.y(), com.z()) << "\" mass=\"" << num(b.mass()) << "\" fullinertia=\""
    << num(I(0, 0)) << " " << num(I(1, 1)) << " " << num(I(2, 2)) << " " << num(I(0, 1)) << " " << num(I(0, 2)) << " "
    << num(I(1, 2)) << "\"/>\n"
    << "<geom name=\"object\" type=\"cylinder\" size=\"" << num(b.radius) << "\" fromto=\"0 0 0 "
    << vec3(base.x(), base.y(), base.z()) << "\" " << kObjectBits << "/>\n";
}

void require(bool ok, const char* field, const std::string& message) {
  if (!ok) throw ValueError(field, message);
}

}  // namespace

void check_scene(const SceneSpec& s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (s.object.kind == ObjectKind::ball) {
    // Below 1 mm or 1 g MuJoCo's compiler refuses the ball (its inertia 2/5 m r^2 under mjMINVAL);
    // above 10 kg it is no ball an arm throws (Panda and FR3 carry 3 kg). The radius's upper
    // bound is the open hand's, below.
    require(s.object.radius >= 1e-3, "object_radius", "object radius must be >= 0.001 [m], got " + g6(s.object.radius));
    require(s.object.mass >= 1e-3 && s.object.mass <= 10, "object_mass",
            "object mass must be in [0.001, 10] [kg], got " + g6(s.object.mass));
    require(positive(s.box.size.x()) && positive(s.box.size.y()) && positive(s.box.size.z()), "box_size",
            "box size must be three lengths > 0 [m], got " + g6(s.box.size.x()) + "," + g6(s.box.size.y()) + "," +
                g6(s.box.size.z()));
    require(positive(s.box.wall), "box_wall", "box wall thickness must be > 0 [m], got " + g6(s.box.wall));
    require(positive(s.box.floor), "box_floor", "box floor thickness must be > 0 [m], got " + g6(s.box.floor));
    require(positive(s.box.size.x() - 2 * s.object.radius) && positive(s.box.size.y() - 2 * s.object.radius),
            "box_size", "box must be wider than the object (diameter " + g6(2 * s.object.radius) + " m)");
  } else {
    try {
      s.object.bottle.validate();
    } catch (const ValueError& e) {
      throw ValueError("bottle", e.what());
    }
    const Eigen::Vector3d& a = s.object.bottle_axis;
    require(a.allFinite() && std::abs(a.norm() - 1) < 1e-9, "bottle_axis", "bottle axis must be a unit vector");
    // the fingers close across the bottle: an axis along them would put the bottle through a pad
    require(std::abs(a.y()) < 1e-6, "bottle_axis",
            "bottle axis must be across the fingers' axis (TCP y), got y component " + g6(a.y()));
    require(std::isfinite(s.object.upright_tol) && s.object.upright_tol > 0 && s.object.upright_tol < M_PI / 2,
            "upright_tol", "upright tolerance must be in (0, 90) degrees, got " + g6(s.object.upright_tol * 180 / M_PI));
  }
  require(s.object.hold_radius() < s.gripper.max_opening, "object_radius",
          "object radius must be < the gripper's opening per finger " + g6(s.gripper.max_opening) +
              " m (the open hand must let it go), got " + g6(s.object.hold_radius()) + " m");
  // below 10 us a throw of a few seconds takes millions of steps per trial and gains nothing
  require(s.timestep >= 1e-5 && s.timestep <= 0.01, "timestep",
          "time step must be in [1e-5, 0.01] [s], got " + g6(s.timestep));
  require(positive(s.gripper.finger_speed), "finger_speed",
          "finger speed must be > 0 [m/s], got " + g6(s.gripper.finger_speed));
  require(positive(s.gravity), "gravity", "gravity must be > 0 [m/s^2], got " + g6(s.gravity));
  require(std::isfinite(s.ground_z), "ground_z", "ground height must be finite [m]");
  require(s.ground_z <= 0, "ground_z",
          "ground height must not be above the robot base (z = 0) [m], got " + g6(s.ground_z));
  const ContactParams& c = s.contact;
  require(c.friction.allFinite() && c.friction.minCoeff() >= 0 && c.friction.x() > 0, "friction",
          "friction must be sliding > 0, torsional >= 0, rolling >= 0, got " + g6(c.friction.x()) + "," +
              g6(c.friction.y()) + "," + g6(c.friction.z()));
  require(positive(c.solref.x()) && positive(c.solref.y()), "solref",
          "solref must be a time constant > 0 [s] and a damping ratio > 0, got " + g6(c.solref.x()) + "," +
              g6(c.solref.y()));
  require(c.solimp.allFinite() && c.solimp.x() > 0 && c.solimp.x() < 1 && c.solimp.y() > 0 && c.solimp.y() < 1 &&
              c.solimp.z() > 0,
          "solimp", "solimp must be d0 and dwidth in (0, 1) and a width > 0 [m], got " + g6(c.solimp.x()) + "," +
                        g6(c.solimp.y()) + "," + g6(c.solimp.z()));
  require(c.condim == 1 || c.condim == 3 || c.condim == 4 || c.condim == 6, "condim",
          "contact dimensionality must be 1, 3, 4 or 6, got " + std::to_string(c.condim));
}

void check_box_placement(const Eigen::Vector3d& t, const SceneSpec& spec) {
  scene::Scene world;
  world.mount = spec.mount;
  world.box = spec.box;
  world.obstacles = spec.obstacles;
  scene::check_box_placement(t, world, spec.ground_z);
}

std::string scene_mjcf(const RobotModel& robot, const SceneSpec& s, const Eigen::Vector3d& t) {
  std::ostringstream o;
  const ContactParams& c = s.contact;
  o << "<mujoco model=\"throwkit-sim\">\n"
    << "<compiler angle=\"radian\"/>\n"
    << "<option timestep=\"" << num(s.timestep) << "\" gravity=\"0 0 " << num(-s.gravity) << "\"/>\n"
    << "<default><geom friction=\"" << num(c.friction.x()) << " " << num(c.friction.y()) << " " << num(c.friction.z())
    << "\" solref=\"" << num(c.solref.x()) << " " << num(c.solref.y()) << "\" solimp=\"" << num(c.solimp.x()) << " "
    << num(c.solimp.y()) << " " << num(c.solimp.z()) << "\" condim=\"" << c.condim << "\"/></default>\n"
    << "<worldbody>\n"
    << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 " << num(s.ground_z) << "\" " << kSceneryBits
    << "/>\n";
  // the box (a ball's scene): floor and four walls outside the inner size, the opening's centre
  // at the target
  const double hx = s.box.size.x() / 2, hy = s.box.size.y() / 2, h = s.box.size.z(), w = s.box.wall;
  const double fl = s.box.floor;
  if (s.object.kind == ObjectKind::ball) {
    box_geom(o, "box_floor", t.x(), t.y(), t.z() - h - fl / 2, hx + w, hy + w, fl / 2, kSceneryBits);
    box_geom(o, "box_wall_xp", t.x() + hx + w / 2, t.y(), t.z() - h / 2, w / 2, hy + w, h / 2, kSceneryBits);
    box_geom(o, "box_wall_xn", t.x() - hx - w / 2, t.y(), t.z() - h / 2, w / 2, hy + w, h / 2, kSceneryBits);
    box_geom(o, "box_wall_yp", t.x(), t.y() + hy + w / 2, t.z() - h / 2, hx, w / 2, h / 2, kSceneryBits);
    box_geom(o, "box_wall_yn", t.x(), t.y() - hy - w / 2, t.z() - h / 2, hx, w / 2, h / 2, kSceneryBits);
  }

  // the mount: a block from the ground up to the base plane z = 0 (none when the ground is the base plane)
  if (s.ground_z < 0) {
    const double mx = s.mount.size.x() / 2, my = s.mount.size.y() / 2, mz = -s.ground_z / 2;
    box_geom(o, "mount", 0, 0, -mz, mx, my, mz, kSceneryBits);
  }
  for (const scene::Aabb& b : s.obstacles) {
    const Eigen::Vector3d mid = 0.5 * (b.lo + b.hi), half = 0.5 * (b.hi - b.lo);
    box_geom(o, "obstacle_" + b.name, mid.x(), mid.y(), mid.z(), half.x(), half.y(), half.z(), kSceneryBits);
  }

  // the arm: one body per KDL segment, placed by the segment's frame at q = 0, the hinge through
  // the joint's origin about its axis, both expressed in the body's own frame; its collision
  // shapes are the planner's (scene::ArmShapes)
  const KDL::Chain& chain = robot.chain();
  const unsigned n = chain.getNrOfSegments();
  const scene::ArmShapes shapes = scene::ArmShapes::from_robot(robot, s.link_radius, 0, s.arm_shapes);
  arm_geoms(o, shapes, -1);
  int joint = 0;
  for (unsigned i = 0; i < n; ++i) {
    const KDL::Segment& seg = chain.getSegment(i);
    const KDL::Frame f = seg.getFrameToTip();
    const KDL::Frame inv = f.Inverse();
    o << "<body name=\"arm_link" << i + 1 << "\" pos=\"" << vec(f.p) << "\" quat=\"" << quat(f.M) << "\">\n"
      << "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>\n";
    if (seg.getJoint().getType() != KDL::Joint::None) {
      ++joint;
      o << "<joint name=\"arm_joint" << joint << "\" type=\"hinge\" pos=\"" << vec(inv * seg.getJoint().JointOrigin())
        << "\" axis=\"" << vec(inv.M * seg.getJoint().JointAxis()) << "\" armature=\"" << num(kArmature) << "\"/>\n";
    }
    arm_geoms(o, shapes, static_cast<int>(i));
    if (i + 1 == n) {
      // the last body's frame is the tip (TCP): the hand housing, the fingers and the TCP site
      box_geom(o, "hand", 0, 0, -kHandToTcp + kHandCentre, kHandHalf[0], kHandHalf[1], kHandHalf[2], kArmBits);
      o << "<site name=\"tcp\" pos=\"0 0 0\"/>\n";
      finger(o, "left", 1);
      finger(o, "right", -1);
    }
  }
  for (unsigned i = 0; i < n; ++i) o << "</body>\n";
  o << "<body name=\"object\" pos=\"0 0 1\">\n<freejoint name=\"object_free\"/>\n";
  if (s.object.kind == ObjectKind::ball) {
    o << "<geom name=\"object\" type=\"sphere\" size=\"" << num(s.object.radius) << "\" mass=\"" << num(s.object.mass)
      << "\" " << kObjectBits << "/>\n";
  } else {
    bottle_body(o, s.object);
  }
  o << "</body>\n</worldbody>\n";
  // self collision: the pairs the planner checks (shapes of joints at least 3 apart, apart at the
  // ready pose), as explicit pairs (contype/conaffinity keep every other arm geom apart)
  scene::ArmShapes paired = shapes;
  paired.set_reference(ready_pose(robot), 0);
  if (!paired.self_pairs().empty()) {
    o << "<contact>\n";
    for (const auto& [i, j] : paired.self_pairs())
      o << "<pair geom1=\"" << paired.shapes()[static_cast<size_t>(i)].name << "\" geom2=\""
        << paired.shapes()[static_cast<size_t>(j)].name << "\"/>\n";
    o << "</contact>\n";
  }
  o << "</mujoco>\n";
  return o.str();
}

}  // namespace throwkit::sim
