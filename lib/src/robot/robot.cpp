// RobotModel: URDF (urdfdom) -> KDL chain base -> tip, by our own conversion (no kdl_parser).
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "throwkit/core/format.hpp"
#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/io/sha256.hpp"

namespace throwkit {

namespace {

// Refuses a document whose element nesting or element count is beyond the bounds, before the
// XML parser (TinyXML, recursive per nesting level) sees it: a deep file would overflow its
// stack. A conservative scan of the markup: comments, CDATA, processing instructions and
// declarations are skipped, quoted attribute values may hold '<', '>' and '/'. What it cannot
// make sense of (an unterminated construct) is left to the parser to reject.
void check_xml_bounds(const std::string& path, const std::string& xml) {
  const std::size_t n = xml.size();
  std::size_t i = 0, depth = 0, max_depth = 0, elements = 0;
  const auto skip_past = [&](std::size_t from, const char* end) {
    const std::size_t e = xml.find(end, from);
    return e == std::string::npos ? n : e + std::strlen(end);
  };
  // the '>' that closes a tag opened before `from`, outside quotes (and, for a declaration, its
  // internal subset in [...]); n when there is none
  const auto tag_end = [&](std::size_t from, bool subset) {
    int brackets = 0;
    char quote = 0;
    for (std::size_t j = from; j < n; ++j) {
      const char c = xml[j];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (subset && (c == '[' || c == ']')) {
        brackets += c == '[' ? 1 : -1;
      } else if (c == '>' && brackets <= 0) {
        return j;
      }
    }
    return n;
  };
  while (i < n) {
    const std::size_t lt = xml.find('<', i);
    if (lt == std::string::npos) break;
    if (xml.compare(lt, 4, "<!--") == 0) {
      i = skip_past(lt + 4, "-->");
    } else if (xml.compare(lt, 9, "<![CDATA[") == 0) {
      i = skip_past(lt + 9, "]]>");
    } else if (xml.compare(lt, 2, "<?") == 0) {
      i = skip_past(lt + 2, "?>");
    } else if (xml.compare(lt, 2, "<!") == 0) {  // <!DOCTYPE ...[ internal subset ]>
      i = tag_end(lt + 2, true) + 1;
    } else if (xml.compare(lt, 2, "</") == 0) {
      if (depth > 0) --depth;
      i = skip_past(lt + 2, ">");
    } else {
      const std::size_t j = tag_end(lt + 1, false);
      ++elements;
      const bool empty_element = j < n && xml[j - 1] == '/';
      max_depth = std::max(max_depth, depth + 1);
      if (!empty_element) ++depth;
      if (max_depth > static_cast<std::size_t>(kUrdfMaxDepth))
        throw file_error(path, "XML elements nested more than " + std::to_string(kUrdfMaxDepth) +
                                   " deep (byte " + std::to_string(lt) + "); refusing to parse it");
      if (elements > static_cast<std::size_t>(kUrdfMaxElements))
        throw file_error(path, "more than " + std::to_string(kUrdfMaxElements) +
                                   " XML elements; refusing to parse it");
      i = j + 1;
    }
  }
}

// Collects urdfdom's console_bridge errors so they end up in our one-line message instead of
// being printed to stderr.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& path, const std::string& xml) {
  // console_bridge's handler is process-global: serialise parses.
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  ErrorCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw file_error(path, std::string("not a valid URDF: ") + e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    const std::string why = collector.text().empty() ? "urdfdom rejected it" : collector.text();
    // urdfdom itself rejects a revolute joint without <limit>; keep that case recognisable.
    if (why.find("does not specify limits") != std::string::npos ||
        why.find("joint limit") != std::string::npos)
      throw file_error(path, "missing joint limit: " + why);
    throw file_error(path, "not a valid URDF: " + why);
  }
  return model;
}

// Refuses a non-finite or absurd number of the chain (kUrdfMaxLength, kUrdfMaxJointValue): a
// joint origin at 1e300 m would make every later result infinite.
void check_value(const std::string& path, const std::string& what, double v, double bound, const char* unit) {
  if (!std::isfinite(v))
    throw file_error(path, what + " is not a finite number, got " + format_double(v));
  if (std::abs(v) > bound)
    throw file_error(path, what + " is " + format_double(v) + " " + unit + ", beyond +-" + format_double(bound) + " " +
                               unit);
}

void check_pose(const std::string& path, const std::string& what, const urdf::Pose& p) {
  const char* axes = "xyz";
  const double xyz[3] = {p.position.x, p.position.y, p.position.z};
  for (int a = 0; a < 3; ++a)
    check_value(path, what + " origin " + axes[a], xyz[a], kUrdfMaxLength, "m");
  for (const double r : {p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w})
    if (!std::isfinite(r)) throw file_error(path, what + " origin has a rotation that is not finite");
}

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown-type";
  }
}

// One movable segment before it becomes a KDL::Segment.
struct PendingSegment {
  std::string link;
  KDL::Joint joint;
  KDL::Frame f_tip;  // segment root -> child link frame at q = 0 (+ folded fixed joints)
};

// The collision elements of a URDF link, in its frame.
std::vector<LinkCollision> collisions_of(const std::string& path, const urdf::LinkConstSharedPtr& link) {
  std::vector<LinkCollision> out;
  std::vector<urdf::CollisionSharedPtr> all = link->collision_array;
  if (all.empty() && link->collision) all.push_back(link->collision);
  for (const urdf::CollisionSharedPtr& c : all) {
    if (!c || !c->geometry) continue;
    const std::string what = "link '" + link->name + "' collision";
    check_pose(path, what, c->origin);
    LinkCollision lc;
    lc.origin = to_kdl(c->origin);
    switch (c->geometry->type) {
      case urdf::Geometry::SPHERE:
        lc.type = LinkCollision::Type::sphere;
        lc.size.x() = std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
        break;
      case urdf::Geometry::BOX: {
        const auto& d = std::static_pointer_cast<urdf::Box>(c->geometry)->dim;
        lc.type = LinkCollision::Type::box;
        lc.size = Eigen::Vector3d(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto cyl = std::static_pointer_cast<urdf::Cylinder>(c->geometry);
        lc.type = LinkCollision::Type::cylinder;
        lc.size = Eigen::Vector3d(cyl->radius, cyl->length, 0);
        break;
      }
      default:
        lc.type = LinkCollision::Type::mesh;
        if (c->geometry->type == urdf::Geometry::MESH)
          lc.mesh = std::static_pointer_cast<urdf::Mesh>(c->geometry)->filename;
        break;
    }
    for (int a = 0; a < 3; ++a) check_value(path, what + " size", lc.size[a], kUrdfMaxLength, "m");
    out.push_back(lc);
  }
  return out;
}

}  // namespace

RobotModel RobotModel::load(const std::string& urdf_path, const std::string& base_link,
                            const std::string& tip_link) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw file_error(urdf_path, std::string("cannot open URDF: ") + std::strerror(errno));
  std::error_code ec;
  if (std::filesystem::is_directory(urdf_path, ec)) throw file_error(urdf_path, "is a directory, not a URDF");
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw file_error(urdf_path, "read error");
  const std::string xml = buf.str();
  check_xml_bounds(urdf_path, xml);
  const urdf::ModelInterfaceSharedPtr model = parse_urdf(urdf_path, xml);

  for (const std::string* name : {&base_link, &tip_link})
    if (!model->getLink(*name))
      throw file_error(urdf_path, "unknown link '" + *name + "' (robot '" + model->getName() + "')");
  if (base_link == tip_link)
    throw file_error(urdf_path, "base and tip are the same link '" + base_link + "'");

  // Walk up from the tip to the base through parent joints.
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model->getLink(tip_link); link->name != base_link;) {
    if (!link->parent_joint)
      throw file_error(urdf_path, "tip link '" + tip_link + "' is not below base link '" + base_link + "'");
    path.push_back(link->parent_joint);
    link = model->getLink(link->parent_joint->parent_link_name);
  }
  std::reverse(path.begin(), path.end());

  RobotModel m;
  std::vector<PendingSegment> segments;
  std::vector<double> q_min, q_max, dq_max;
  KDL::Frame pending = KDL::Frame::Identity();  // fixed joints before the first movable one
  // Each path link's frame relative to its segment's root-with-joint frame (offsets are fixed
  // once the segments' folded tip frames are known, below).
  std::vector<KDL::Frame> rel;
  m.path_links_.push_back({base_link, -1, KDL::Frame::Identity(), collisions_of(urdf_path, model->getLink(base_link))});
  rel.push_back(KDL::Frame::Identity());
  for (const urdf::JointConstSharedPtr& j : path) {
    const std::string where = "joint '" + j->name + "'";
    check_pose(urdf_path, where, j->parent_to_joint_origin_transform);
    const KDL::Frame origin = to_kdl(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      // Fold into the previous movable segment's tip frame (or the first one's root).
      if (segments.empty())
        pending = pending * origin;
      else
        segments.back().f_tip = segments.back().f_tip * origin;
      m.path_links_.push_back({j->child_link_name, static_cast<int>(segments.size()) - 1, KDL::Frame::Identity(),
                               collisions_of(urdf_path, model->getLink(j->child_link_name))});
      rel.push_back(segments.empty() ? pending : segments.back().f_tip);
      continue;
    }
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS)
      throw file_error(urdf_path, where + " is " + type_name(j->type) + " (between '" +
                                      j->parent_link_name + "' and '" + j->child_link_name +
                                      "'); only revolute and fixed joints may lie on the chain '" +
                                      base_link + "' -> '" + tip_link + "'");
    // Continuous joints are accepted only with explicit position limits: the hedgehog grids
    // joint space between them.
    if (!j->limits) throw file_error(urdf_path, "missing joint limit: " + where + " has no <limit>");
    if (!(j->limits->lower < j->limits->upper) || !std::isfinite(j->limits->lower) ||
        !std::isfinite(j->limits->upper))
      throw file_error(urdf_path, "bad joint limit: " + where + " (" + type_name(j->type) +
                                      ") needs lower < upper, got [" + format_double(j->limits->lower) + ", " +
                                      format_double(j->limits->upper) + "] rad");
    if (!(j->limits->velocity > 0) || !std::isfinite(j->limits->velocity))
      throw file_error(urdf_path, "bad joint limit: " + where + " needs a velocity limit > 0, got " +
                                      format_double(j->limits->velocity) + " rad/s");
    for (const double v : {j->limits->lower, j->limits->upper})
      check_value(urdf_path, "bad joint limit: " + where + " position limit", v, kUrdfMaxJointValue, "rad");
    check_value(urdf_path, "bad joint limit: " + where + " velocity limit", j->limits->velocity, kUrdfMaxJointValue,
                "rad/s");
    KDL::Vector axis(j->axis.x, j->axis.y, j->axis.z);
    const double norm = axis.Norm();
    if (!(norm > 1e-12) || !std::isfinite(norm))
      throw file_error(urdf_path, where + " has a zero or invalid axis");
    axis = axis / norm;
    // The joint rotates about its axis through its origin, both in the segment root frame.
    const KDL::Frame f = pending * origin;
    segments.push_back({j->child_link_name, KDL::Joint(j->name, f.p, f.M * axis, KDL::Joint::RotAxis), f});
    m.path_links_.push_back({j->child_link_name, static_cast<int>(segments.size()) - 1, KDL::Frame::Identity(),
                             collisions_of(urdf_path, model->getLink(j->child_link_name))});
    rel.push_back(f);
    pending = KDL::Frame::Identity();
    q_min.push_back(j->limits->lower);
    q_max.push_back(j->limits->upper);
    dq_max.push_back(j->limits->velocity);
    m.joint_names_.push_back(j->name);
  }
  if (segments.empty())
    throw file_error(urdf_path, "no revolute joint between '" + base_link + "' and '" + tip_link + "'");

  for (const PendingSegment& s : segments) m.chain_.addSegment(KDL::Segment(s.link, s.joint, s.f_tip));
  for (size_t i = 0; i < m.path_links_.size(); ++i) {
    ChainLink& l = m.path_links_[i];
    l.offset = l.segment < 0 ? rel[i] : segments[static_cast<size_t>(l.segment)].f_tip.Inverse() * rel[i];
  }
  const auto n = static_cast<Eigen::Index>(q_min.size());
  m.limits_.q_min = Eigen::Map<const Eigen::VectorXd>(q_min.data(), n);
  m.limits_.q_max = Eigen::Map<const Eigen::VectorXd>(q_max.data(), n);
  m.limits_.dq_max = Eigen::Map<const Eigen::VectorXd>(dq_max.data(), n);
  m.urdf_path_ = urdf_path;
  // Hash the bytes that were parsed, not a second read of the file.
  m.urdf_sha256_ = sha256_hex(reinterpret_cast<const uint8_t*>(xml.data()), xml.size());
  m.base_link_ = base_link;
  m.tip_link_ = tip_link;
  return m;
}

RobotSetup load_robot_with_profile(const std::string& urdf_path, const std::string& limits_path,
                                   const std::string& base_link, const std::string& tip_link) {
  RobotSetup r;
  r.limits_path = limits_path.empty() ? default_limits_profile() : limits_path;
  r.profile = LimitsProfile::load(r.limits_path);
  const std::string base = base_link.empty() ? r.profile.base_link : base_link;
  const std::string tip = tip_link.empty() ? r.profile.tip_link : tip_link;
  if (base.empty() || tip.empty())
    throw ValueError("chain_ends", "no chain base and tip link given, and the limits profile " + r.limits_path +
                                       " names none");
  r.robot = RobotModel::load(urdf_path.empty() ? default_robot_urdf() : urdf_path, base, tip);
  return r;
}

}  // namespace throwkit
