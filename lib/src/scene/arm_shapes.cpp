// The arm's capsules (docs/robot.md, "Collision shapes").
#include "throwkit/scene/arm_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <kdl/frames.hpp>

#include "throwkit/core/error.hpp"
#include "throwkit/core/line_words.hpp"
#include "throwkit/core/parse_number.hpp"
#include "throwkit/robot/revolute_chain.hpp"

namespace throwkit::scene {

namespace {

Eigen::Vector3d eig(const KDL::Vector& v) { return {v.x(), v.y(), v.z()}; }
KDL::Vector kdl(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Franka's published self-collision capsules (franka_description, robots/common/franka_arm.xacro
// and franka_hand.xacro): centre in the link frame, axis, radius, length between the sphere
// centres. link7's capsules are given in a frame turned by pi/4 about its z axis.
struct FrankaCapsule {
  const char* link;  // name suffix
  double x, y, z;
  char axis;
  double r, length;
};
constexpr FrankaCapsule kFranka[] = {
    {"link0", -0.075, 0, 0.06, 'x', 0.06, 0.03},  {"link1", 0, 0, -0.1915, 'z', 0.06, 0.283},
    {"link2", 0, 0, 0, 'z', 0.06, 0.12},          {"link3", 0, 0, -0.145, 'z', 0.06, 0.15},
    {"link4", 0, 0, 0, 'z', 0.06, 0.12},          {"link5", 0, 0, -0.26, 'z', 0.06, 0.10},
    {"link5", 0, 0.08, -0.13, 'z', 0.025, 0.14},  {"link6", 0, 0, -0.03, 'z', 0.05, 0.08},
    {"link7", 0, 0, 0.01, 'z', 0.04, 0.14},       {"link7", 0.06, 0, 0.082, 'x', 0.03, 0.01},
    {"hand", 0, 0, 0.04, 'y', 0.04, 0.1},         {"hand", 0, 0, 0.10, 'y', 0.02, 0.1},
};
// The Franka Hand's TCP is 0.1034 m along the hand frame's z axis; throw-sim's gripper (the same
// hand) is placed at every chain's tip, so a robot without a Franka hand link gets the hand's two
// capsules in its tip frame.
constexpr double kHandTcp = 0.1034;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0 &&
         (s.size() == suffix.size() || s[s.size() - suffix.size() - 1] == '_');
}

// The capsule of a Franka table row in its link's frame.
void franka_capsule(const FrankaCapsule& c, const std::string& suffix, Eigen::Vector3d& a, Eigen::Vector3d& b) {
  Eigen::Vector3d centre(c.x, c.y, c.z), axis = c.axis == 'x' ? Eigen::Vector3d::UnitX()
                                              : c.axis == 'y' ? Eigen::Vector3d::UnitY()
                                                              : Eigen::Vector3d::UnitZ();
  if (suffix == "link7") {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    centre = turn * centre;
    axis = turn * axis;
  }
  a = centre - 0.5 * c.length * axis;
  b = centre + 0.5 * c.length * axis;
}

// A capsule about a URDF element's own axis (z for a cylinder, the longest side for a box) that
// holds it, in the link frame.
ArmShape element_capsule(const LinkCollision& c) {
  ArmShape s;
  const KDL::Frame& o = c.origin;
  switch (c.type) {
    case LinkCollision::Type::sphere:
      s.a = s.b = eig(o.p);
      s.r = c.size.x();
      break;
    case LinkCollision::Type::cylinder:
      s.a = eig(o * KDL::Vector(0, 0, -0.5 * c.size.y()));
      s.b = eig(o * KDL::Vector(0, 0, 0.5 * c.size.y()));
      s.r = c.size.x();
      break;
    case LinkCollision::Type::box: {
      // the segment runs the length of the longest side; the radius is the cross-section's
      // half-diagonal, so every point of the box is within it
      int k = 0;
      const Eigen::Vector3d half = 0.5 * c.size;
      half.maxCoeff(&k);
      Eigen::Vector3d along = Eigen::Vector3d::Zero();
      along(k) = half(k);
      s.a = eig(o * kdl(-along));
      s.b = eig(o * kdl(along));
      s.r = std::sqrt(half.squaredNorm() - half(k) * half(k));
      break;
    }
    case LinkCollision::Type::mesh: break;
  }
  return s;
}

}  // namespace

const char* shape_source_name(ShapeSource s) {
  switch (s) {
    case ShapeSource::urdf: return "urdf";
    case ShapeSource::franka: return "franka";
    case ShapeSource::link_segments: return "link_segments";
    case ShapeSource::file: return "file";
  }
  return "?";
}

std::vector<NamedCapsule> read_collision_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw file_error(path, "cannot open collision file");
  std::vector<NamedCapsule> out;
  std::string line;
  for (long no = 1; std::getline(in, line); ++no) {
    const std::vector<std::string> w = line_words(line);
    if (w.empty()) continue;
    const std::string where = "line " + std::to_string(no) + ": ";
    const bool sphere = w.size() == 6 && w[1] == "sphere", capsule = w.size() == 9 && w[1] == "capsule";
    if (!sphere && !capsule)
      throw file_error(path, where + "want 'LINK sphere x y z r' or 'LINK capsule ax ay az bx by bz r'");
    std::vector<double> v;
    for (size_t i = 2; i < w.size(); ++i) {
      double x = 0;
      if (!parse_finite(w[i], x) || std::abs(x) > 10) throw file_error(path, where + "'" + w[i] + "' is not a length within 10 m");
      v.push_back(x);
    }
    NamedCapsule c;
    c.link = w[0];
    c.a = Eigen::Vector3d(v[0], v[1], v[2]);
    c.b = sphere ? c.a : Eigen::Vector3d(v[3], v[4], v[5]);
    c.r = v.back();
    if (!(c.r > 0)) throw file_error(path, where + "the radius must be > 0 m");
    out.push_back(c);
  }
  if (out.empty()) throw file_error(path, "no collision shape in the file");
  return out;
}

ArmShapes ArmShapes::from_robot(const RobotModel& robot, double link_radius, double ball_radius,
                                const std::vector<NamedCapsule>& given) {
  ArmShapes out;
  out.dof_ = robot.dof();
  for (unsigned k = 0; k < robot.chain().getNrOfSegments(); ++k) {
    const KDL::Segment& seg = robot.chain().getSegment(k);
    Segment sg;
    sg.origin = seg.getJoint().JointOrigin();
    sg.axis = seg.getJoint().JointAxis();
    sg.fixed = seg.getJoint().getType() == KDL::Joint::None;
    sg.f_tip = seg.getFrameToTip();
    out.segments_.push_back(sg);
  }
  const std::vector<ChainLink>& links = robot.path_links();
  for (const ChainLink& l : links) out.link_offsets_.push_back(l.offset);
  const auto add = [&](const std::string& name, int link, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    ArmShape s;
    s.name = name;
    s.link = link;
    s.segment = links[static_cast<size_t>(link)].segment;
    s.a = a;
    s.b = b;
    s.r = r;
    out.shapes_.push_back(s);
    return out.shapes_.size() - 1;
  };
  const int tip = static_cast<int>(links.size()) - 1;
  bool any_urdf = false, franka = true, hand = false;
  for (const ChainLink& l : links) any_urdf = any_urdf || !l.collisions.empty();
  if (!given.empty()) {
    out.source_ = ShapeSource::file;
    std::map<std::string, int> count;
    for (const NamedCapsule& c : given) {
      int link = -1;
      for (size_t i = 0; i < links.size(); ++i)
        if (links[i].name == c.link) link = static_cast<int>(i);
      if (link < 0) throw input_error("collision shapes: link '" + c.link + "' is not on the chain " + links.front().name +
                                      " -> " + links.back().name);
      add(c.link + "#" + std::to_string(count[c.link]++), link, c.a, c.b, c.r);
    }
  } else if (any_urdf) {
    out.source_ = ShapeSource::urdf;
    for (size_t i = 0; i < links.size(); ++i)
      for (size_t k = 0; k < links[i].collisions.size(); ++k) {
        const LinkCollision& c = links[i].collisions[k];
        if (c.type == LinkCollision::Type::mesh)
          throw input_error(robot.urdf_path() + ": link '" + links[i].name + "': collision mesh '" + c.mesh +
                            "' is not supported (use spheres, boxes or cylinders)");
        const ArmShape e = element_capsule(c);
        add(links[i].name + "#" + std::to_string(k), static_cast<int>(i), e.a, e.b, e.r);
      }
  } else {
    // Franka's table applies when the path has Franka's seven arm links (…link1 … …link7)
    int arm_links = 0;
    for (const ChainLink& l : links)
      for (const char* name : {"link1", "link2", "link3", "link4", "link5", "link6", "link7"})
        arm_links += ends_with(l.name, name);
    franka = arm_links == 7;
    if (franka) {
      out.source_ = ShapeSource::franka;
      for (size_t i = 0; i < links.size(); ++i) {
        int k = 0;
        for (const FrankaCapsule& c : kFranka) {
          if (!ends_with(links[i].name, c.link)) continue;
          Eigen::Vector3d a, b;
          franka_capsule(c, c.link, a, b);
          const size_t s = add(links[i].name + "#" + std::to_string(k++), static_cast<int>(i), a, b, c.r);
          if (std::string(c.link) == "hand") {
            hand = true;
            out.shapes_[s].fingers = c.z > 0.05;  // the second hand capsule is the fingers'
            out.shapes_[s].hand = !out.shapes_[s].fingers;
          }
        }
      }
    } else {
      out.source_ = ShapeSource::link_segments;
      // from each link's origin to the next link's: a joint turns about the child's origin, so that
      // point is fixed in the parent link's frame (read at q = 0)
      std::vector<KDL::Frame> tips, world;
      KDL::Frame P = KDL::Frame::Identity();
      for (int k = 0; k < out.dof_; ++k) tips.push_back(P = P * out.segment_pose(k, 0.0));
      for (const ChainLink& l : links)
        world.push_back(l.segment < 0 ? l.offset : tips[static_cast<size_t>(l.segment)] * l.offset);
      for (size_t i = 0; i + 1 < links.size(); ++i) {
        const KDL::Vector next = (world[i].Inverse() * world[i + 1]).p;
        if (next.Norm() < 1e-9 && i > 0) continue;  // coincident frames: a neighbour's capsule covers it
        add(links[i].name + "#0", static_cast<int>(i), Eigen::Vector3d::Zero(), eig(next), link_radius);
      }
    }
  }
  if (!hand) {
    // the gripper throw-sim builds at the tip: Franka Hand capsules shifted to the TCP frame
    for (const FrankaCapsule& c : kFranka) {
      if (std::string(c.link) != "hand") continue;
      Eigen::Vector3d a, b;
      franka_capsule(c, "hand", a, b);
      a.z() -= kHandTcp;
      b.z() -= kHandTcp;
      const size_t s = add(c.z > 0.05 ? "gripper_fingers" : "gripper_hand", tip, a, b, c.r);
      out.shapes_[s].fingers = c.z > 0.05;
      out.shapes_[s].hand = !out.shapes_[s].fingers;
    }
  }
  if (ball_radius > 0) {
    const size_t s = add("ball", tip, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), ball_radius);
    out.shapes_[s].ball = true;
  }

  // reach: joint origins at q = 0 (distances along rigid links do not change with q)
  const int n = out.dof_;
  std::vector<Eigen::Vector3d> origin(static_cast<size_t>(n));
  std::vector<KDL::Frame> tipf(static_cast<size_t>(n));
  KDL::Frame P = KDL::Frame::Identity();
  for (int k = 0; k < n; ++k) {
    origin[static_cast<size_t>(k)] = eig(P * out.segments_[static_cast<size_t>(k)].origin);
    P = P * out.segment_pose(k, 0.0);
    tipf[static_cast<size_t>(k)] = P;
  }
  out.reach_ = Eigen::VectorXd::Zero(n);
  for (const ArmShape& s : out.shapes_) {
    if (s.segment < 0) continue;
    const KDL::Frame F = tipf[static_cast<size_t>(s.segment)] * out.link_offsets_[static_cast<size_t>(s.link)];
    const Eigen::Vector3d pa = eig(F * kdl(s.a)), pb = eig(F * kdl(s.b));
    const Eigen::Vector3d& ok = origin[static_cast<size_t>(s.segment)];
    double along = std::max((pa - ok).norm(), (pb - ok).norm()) + s.r;
    for (int i = s.segment; i >= 0; --i) {
      out.reach_(i) = std::max(out.reach_(i), along);
      if (i > 0) along += (origin[static_cast<size_t>(i)] - origin[static_cast<size_t>(i - 1)]).norm();
    }
  }
  // self pairs: segments at least 3 apart, the ball excluded
  for (size_t i = 0; i < out.shapes_.size(); ++i)
    for (size_t j = i + 1; j < out.shapes_.size(); ++j) {
      const ArmShape &a = out.shapes_[i], &b = out.shapes_[j];
      if (a.ball || b.ball || std::abs(a.segment - b.segment) < 3) continue;
      out.self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  return out;
}

void ArmShapes::set_reference(const Eigen::VectorXd& q_ref, double clearance) {
  std::vector<Capsule> w;
  place(q_ref.data(), w);
  std::vector<std::pair<int, int>> kept;
  for (const auto& [i, j] : self_pairs_)
    if (gap(w[static_cast<size_t>(i)], w[static_cast<size_t>(j)]) >= clearance) kept.emplace_back(i, j);
  self_pairs_ = std::move(kept);
}

void ArmShapes::in_segment_frame(int i, Eigen::Vector3d& a, Eigen::Vector3d& b) const {
  const ArmShape& s = shapes_[static_cast<size_t>(i)];
  const KDL::Frame& off = link_offsets_[static_cast<size_t>(s.link)];
  a = eig(off * kdl(s.a));
  b = eig(off * kdl(s.b));
}

KDL::Frame ArmShapes::segment_pose(int k, double q) const {
  const Segment& s = segments_[static_cast<size_t>(k)];
  if (s.fixed) return s.f_tip;
  // a turn by q about the axis through the joint's origin, then the segment's tip frame
  const KDL::Rotation R = KDL::Rotation::Rot2(s.axis, q);
  return KDL::Frame(R, s.origin - R * s.origin) * s.f_tip;
}

void ArmShapes::place(const double* q, std::vector<Capsule>& out) const {
  const int n = dof_;
  KDL::Frame tips[RevoluteChain::kMaxDof];
  KDL::Frame P = KDL::Frame::Identity();
  for (int k = 0; k < n && k < RevoluteChain::kMaxDof; ++k) {
    P = P * segment_pose(k, q[k]);
    tips[k] = P;
  }
  out.resize(shapes_.size());
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const ArmShape& s = shapes_[i];
    const KDL::Frame& off = link_offsets_[static_cast<size_t>(s.link)];
    const KDL::Frame F = s.segment < 0 ? off : tips[s.segment] * off;
    out[i].a = eig(F * kdl(s.a));
    out[i].b = eig(F * kdl(s.b));
    out[i].r = s.r;
  }
}

}  // namespace throwkit::scene
