// The arm's collision shapes: capsules fixed in the frames of the links on the chain's path,
// placed at a joint configuration. Where they come from (docs/robot.md, "Collision shapes"):
// the URDF's own <collision> spheres, boxes and cylinders (each as the smallest capsule about the
// element's axis that holds it); for a URDF without any, Franka's published capsules when the
// links are named as Franka's (…link0 … …link7, …hand), else capsules of radius `link_radius`
// from each link's frame to the next link's along the path. A Franka-Hand-like gripper (the one
// throw-sim builds at every chain's tip) and the held ball are added in the tip frame.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>

#include "throwkit/robot/robot.hpp"
#include "throwkit/scene/shapes.hpp"

namespace throwkit::scene {

//! Default radius of the capsules along the links of a URDF without collision shapes [m].
inline constexpr double kDefaultLinkRadius = 0.06;
//! Default radius of the held ball [m] (throw-sim's ball).
inline constexpr double kDefaultBallRadius = 0.03;

//! One capsule of the arm, in the frame of path link `link`.
struct ArmShape {
  std::string name;  //!< e.g. "panda_link3#0", "gripper_fingers", "ball"
  int link = 0;      //!< index into RobotModel::path_links()
  int segment = -1;  //!< the chain segment that moves it (-1: fixed to the base)
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  //!< in the link frame [m]
  double r = 0;      //!< [m]
  bool fingers = false;  //!< the gripper's fingers (touch the held ball)
  bool hand = false;     //!< the gripper's housing
  bool ball = false;     //!< the held ball (at the TCP until release)
};

//! Where the shapes came from.
enum class ShapeSource { urdf, franka, link_segments, file };

//! A capsule given for a link by name, in that link's frame (a collision file's line).
struct NamedCapsule {
  std::string link;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double r = 0;
};

//! A collision file (docs/robot.md, "Collision shapes"): one shape a line, `LINK sphere x y z r`
//! or `LINK capsule ax ay az bx by bz r` [m] in LINK's frame, '#' comments. A malformed line is
//! input_error with its line number.
std::vector<NamedCapsule> read_collision_file(const std::string& path);
const char* shape_source_name(ShapeSource s);

//! The shapes of one arm. Immutable; share between threads.
class ArmShapes {
 public:
  //! Shapes for `robot` as described above; `ball_radius` > 0 adds the held ball at the TCP;
  //! `given` (a collision file's shapes) replaces the URDF's and the defaults (a link not on the
  //! chain's path is input_error naming it).
  //! A URDF mesh collision element is input_error naming the link and the mesh (meshes are not
  //! supported: replace it by primitives).
  static ArmShapes from_robot(const RobotModel& robot, double link_radius, double ball_radius,
                              const std::vector<NamedCapsule>& given = {});

  const std::vector<ArmShape>& shapes() const { return shapes_; }
  ShapeSource source() const { return source_; }
  int dof() const { return dof_; }
  //! Pairs of shape indices checked against each other for self collision: shapes whose segments
  //! are at least 3 apart, neither the ball, not overlapping at `reference` (call
  //! set_reference first; a pair overlapping there is structural, as Franka's own filters).
  const std::vector<std::pair<int, int>>& self_pairs() const { return self_pairs_; }
  //! Removes self pairs that are closer than `clearance` at the reference configuration q_ref.
  void set_reference(const Eigen::VectorXd& q_ref, double clearance);
  //! Whether a shape is exempt from the mount check: it sits on the mount (the base link and the
  //! first joint's link).
  bool on_mount(int shape) const { return shapes_[static_cast<size_t>(shape)].segment <= 0; }
  //! Per joint i, an upper bound of the distance from joint i's axis to any point of any shape
  //! it moves [m]: a point's speed is at most sum_i |dq_i| reach_i.
  const Eigen::VectorXd& reach() const { return reach_; }

  //! World capsules at configuration q (dof() entries), in shapes() order; out is resized.
  void place(const double* q, std::vector<Capsule>& out) const;
  //! Shape i's end points in the frame of its chain segment's tip (the base frame for segment -1).
  void in_segment_frame(int i, Eigen::Vector3d& a, Eigen::Vector3d& b) const;

 private:
  //! Chain segment k's pose at joint value q (KDL's Segment::pose caches its last value in the
  //! shared chain, which is not safe across threads: computed here from the joint's axis).
  KDL::Frame segment_pose(int k, double q) const;
  struct Segment {
    KDL::Vector origin, axis;  //!< the joint's origin and unit axis in the segment's root frame
    KDL::Frame f_tip;          //!< root -> tip at q = 0
    bool fixed = false;
  };
  std::vector<Segment> segments_;
  std::vector<KDL::Frame> link_offsets_;  //!< per path link: its segment's tip frame -> link frame
  std::vector<ArmShape> shapes_;
  std::vector<std::pair<int, int>> self_pairs_;
  Eigen::VectorXd reach_;
  ShapeSource source_ = ShapeSource::link_segments;
  int dof_ = 0;
};

}  // namespace throwkit::scene
