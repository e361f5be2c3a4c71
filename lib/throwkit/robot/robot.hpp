// Robot model: a URDF loaded with urdfdom, converted to a KDL chain base -> tip by our own
// small conversion (fixed joints fold into segment frames), joint limits from the URDF, and the
// limits profile for what URDF cannot hold. Kinematics (FK, Jacobian) lives in kinematics.hpp.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>

namespace throwkit {

//! Joint limits of the chain's movable joints, in chain order.
struct JointLimits {
  Eigen::VectorXd q_min;   //!< lower position limit [rad]
  Eigen::VectorXd q_max;   //!< upper position limit [rad]
  Eigen::VectorXd dq_max;  //!< symmetric velocity limit, dq in [-dq_max, dq_max] [rad/s]
};

//! Limits URDF cannot hold, from a `key = value` text file (share/robots/panda.limits).
struct LimitsProfile {
  Eigen::VectorXd ddq_max;   //!< joint acceleration limits [rad/s^2] (empty = unknown)
  Eigen::VectorXd dddq_max;  //!< joint jerk limits [rad/s^3] (empty = unknown)
  double cart_speed_max = std::numeric_limits<double>::infinity();      //!< tip speed [m/s]
  double cart_accel_max = std::numeric_limits<double>::infinity();      //!< tip acceleration [m/s^2]
  double cart_rot_speed_max = std::numeric_limits<double>::infinity();  //!< tip rotation rate [rad/s]
  double cart_jerk_max = std::numeric_limits<double>::infinity();       //!< tip translational jerk [m/s^3]
  double cart_rot_accel_max = std::numeric_limits<double>::infinity();  //!< tip rotational accel. [rad/s^2]
  double cart_rot_jerk_max = std::numeric_limits<double>::infinity();   //!< tip rotational jerk [rad/s^3]
  std::string base_link;  //!< default base link ("" = none)
  std::string tip_link;   //!< default tip link ("" = none)

  //! Parses PATH; unknown keys, malformed lines or bad numbers -> file_error naming the line.
  static LimitsProfile load(const std::string& path);
};

//! A collision element of a link as its URDF gives it, in the link's frame.
struct LinkCollision {
  enum class Type { sphere, box, cylinder, mesh };
  Type type = Type::sphere;
  KDL::Frame origin;                            //!< link frame -> the element's frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< sphere (r, 0, 0), box (x, y, z), cylinder (r, length, 0) [m]
  std::string mesh;                             //!< the mesh's file name (Type::mesh)
};

//! A link on the path from the chain's base link to its tip link and what moves it: at joint
//! configuration q its frame is (pose of chain segments 0..segment at q) * offset, or offset
//! itself (in the base frame) when segment is -1 (the link is fixed to the base).
struct ChainLink {
  std::string name;
  int segment = -1;   //!< 0-based chain segment (movable joint) whose tip frame carries the link
  KDL::Frame offset;  //!< that segment's tip frame -> the link's frame
  std::vector<LinkCollision> collisions;
};

//! Bounds of what RobotModel::load reads (each beyond them a file_error, exit 3): checked on the
//! text before the XML parser runs, the nesting depth of its elements and their count (a deeper
//! file would overflow the recursive parser's stack; real robot descriptions nest under 10 deep);
//! after parsing, on the chain's joints and its links' collision elements, every origin, axis,
//! shape size and limit finite, and origins and sizes at most kUrdfMaxLength, position and
//! velocity limits at most kUrdfMaxJointValue in magnitude.
inline constexpr int kUrdfMaxDepth = 256;
inline constexpr long kUrdfMaxElements = 1000000;
inline constexpr double kUrdfMaxLength = 1e3;      //!< [m]
inline constexpr double kUrdfMaxJointValue = 1e3;  //!< [rad, rad/s]

//! A serial chain from a URDF. Immutable after load; share it between threads freely.
class RobotModel {
 public:
  //! Loads URDF_PATH and builds the chain BASE_LINK -> TIP_LINK. Errors (file_error, exit 3):
  //! missing/malformed URDF, unknown link, tip not below base, a joint in the chain that is
  //! neither revolute nor fixed, a revolute joint without position or velocity limits, a file
  //! beyond the bounds above (kUrdfMaxDepth, ...).
  static RobotModel load(const std::string& urdf_path, const std::string& base_link,
                         const std::string& tip_link);

  int dof() const { return static_cast<int>(joint_names_.size()); }
  const KDL::Chain& chain() const { return chain_; }
  const JointLimits& limits() const { return limits_; }
  //! A copy whose joint speed limits are `factor` times these (derating, limit_scale.hpp).
  RobotModel with_speed_scale(double factor) const {
    RobotModel r = *this;
    r.limits_.dq_max *= factor;
    return r;
  }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  //! Every link from the base link to the tip link, in order, with its collision elements.
  const std::vector<ChainLink>& path_links() const { return path_links_; }
  const std::string& urdf_path() const { return urdf_path_; }
  const std::string& urdf_sha256() const { return urdf_sha256_; }  //!< hex digest of the file
  const std::string& base_link() const { return base_link_; }
  const std::string& tip_link() const { return tip_link_; }

 private:
  KDL::Chain chain_;
  JointLimits limits_;
  std::vector<std::string> joint_names_;
  std::vector<ChainLink> path_links_;
  std::string urdf_path_, urdf_sha256_, base_link_, tip_link_;
};

//! A robot model with the limits profile it was loaded with, as the tools use them.
struct RobotSetup {
  LimitsProfile profile;
  std::string limits_path;  //!< the profile's path (the default one when none was given)
  RobotModel robot;
};

//! Loads the limits profile LIMITS_PATH, then URDF_PATH's chain BASE_LINK -> TIP_LINK. An empty
//! path means the shipped default (default_robot_urdf(), default_limits_profile()); an empty link
//! the profile's base_link / tip_link. Errors: those of LimitsProfile::load and RobotModel::load
//! (exit 3); no link given and none in the profile -> ValueError "chain_ends" (exit 2).
RobotSetup load_robot_with_profile(const std::string& urdf_path, const std::string& limits_path,
                                   const std::string& base_link, const std::string& tip_link);

//! Folder of shipped data: $THROWKIT_SHARE if set, else the installed share/throwkit,
//! else the source tree's share/ (build-tree runs).
std::string share_dir();
//! share_dir()/robots/panda.urdf and share_dir()/robots/panda.limits.
std::string default_robot_urdf();
std::string default_limits_profile();

//! A shipped robot's name ("panda", "fr3": a file share_dir()/robots/NAME.urdf exists) ->
//! that URDF's path. A bare name is letters, digits, '_' and '-' only; anything else (it has a
//! '/' or a '.'), an unknown name and "" are returned unchanged, as paths.
std::string resolve_robot(const std::string& name_or_path);
//! The same for limits profiles: a shipped name -> share_dir()/robots/NAME.limits.
std::string resolve_limits(const std::string& name_or_path);
//! Names of the shipped robots (share_dir()/robots/NAME.urdf), sorted: "fr3", "panda".
std::vector<std::string> shipped_robots();

}  // namespace throwkit
