// The physics scene of a simulated throw as MJCF text (docs/sim.md): the arm's kinematic tree
// from the same KDL chain as every other tool with the planner's own collision capsules
// (scene/arm_shapes.hpp), a Franka-Hand-like gripper at the chain's tip (hand housing, two
// prismatic fingers with pads), a free object (a ball thrown into an open box whose opening is
// centred on the target, or a bottle flipped onto the ground plane, its landing surface), the
// mount the robot stands on (scene/scene.hpp) and the ground plane.
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "throwkit/flip/bottle.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/scene.hpp"

namespace throwkit::sim {

//! Contact parameters of every geom; defaults are MuJoCo 2.2's own geom defaults.
struct ContactParams {
  Eigen::Vector3d friction{1, 0.005, 0.0001};  //!< sliding, torsional [-], rolling [m]
  Eigen::Vector2d solref{0.02, 1};             //!< time constant [s], damping ratio [-]
  Eigen::Vector3d solimp{0.9, 0.95, 0.001};    //!< impedance d0, dwidth [-], width [m]
  int condim = 3;                              //!< contact dimensionality: 1, 3, 4 or 6
};

//! What is thrown: a ball into a box, or a bottle flipped onto the ground (flip-solve's flips).
enum class ObjectKind { ball, bottle };

//! The thrown object.
struct ObjectSpec {
  ObjectKind kind = ObjectKind::ball;
  double radius = scene::kDefaultBallRadius;  //!< ball radius [m]
  double mass = 0.06;    //!< ball mass [kg]
  //! Bottle: the two-mass bottle of bottle-sim as a rigid cylinder of its height and radius, its
  //! top (node 1) at the TCP, with the masses' total, centre of mass and inertia (docs/sim.md).
  BottleParams bottle;
  Eigen::Vector3d bottle_axis = Eigen::Vector3d::UnitZ();  //!< TCP-frame axis from the top to the base
  double upright_tol = 10 * M_PI / 180;  //!< at rest within this of the downward vertical: upright [rad]
  //! The pads' distance from the TCP while held: the ball's or the bottle's radius [m].
  double hold_radius() const { return kind == ObjectKind::ball ? radius : bottle.radius; }
};

//! The open box: the scene area's (one description for planning and simulation).
using BoxSpec = scene::TargetBox;

//! The gripper: the fingers open at `finger_speed` each from holding the ball to `max_opening`.
struct GripperSpec {
  double finger_speed = 0.05;  //!< per finger [m/s] (Franka Hand: 0.1 m/s of width, docs/sim.md)
  double max_opening = 0.04;   //!< per finger [m] (the URDF's finger joint range)
};

//! Everything of the scene but the target (which moves the box per throw, sim_model.hpp). A
//! bottle's scene has no box: it lands on the ground plane, which is then its landing surface.
struct SceneSpec {
  ObjectSpec object;
  BoxSpec box;
  GripperSpec gripper;
  ContactParams contact;
  double timestep = 0.001;  //!< [s], in [1e-5, 0.01]
  double ground_z = 0;      //!< ground plane height [m] (default_ground_z)
  scene::Mount mount;       //!< what the robot stands on (a block from the ground to z = 0)
  std::vector<scene::Aabb> obstacles;  //!< extra boxes (geoms obstacle_NAME)
  std::vector<scene::NamedCapsule> arm_shapes;  //!< the arm's shapes from a collision file (none: the defaults)
  double link_radius = scene::kDefaultLinkRadius;  //!< capsules of a URDF without collision shapes [m]
  double gravity = 9.81;    //!< [m/s^2], downwards along -z
};


//! Checks every value of `spec` (ValueError naming the quantity: object_radius, object_mass,
//! box_size, timestep, friction, solref, solimp, condim, finger_speed, ground_z, gravity, bottle,
//! bottle_axis, upright_tol); a ball's radius is at least 1 mm and its mass 1 g to 10 kg, the
//! object must fit the fully open gripper (hold radius < max_opening), a bottle's axis must be
//! across the fingers' axis (TCP y).
void check_scene(const SceneSpec& spec);

//! The ground's default height (scene::default_ground_z).
using scene::default_ground_z;

//! A box at `target` must stand clear of the mount and the robot base (scene::check_box_placement):
//! ValueError "box_size" naming the box, the target and what it meets; its floor must be above the
//! ground: ValueError "ground_z".
void check_box_placement(const Eigen::Vector3d& target, const SceneSpec& spec);

//! The MJCF text of the scene for `robot`'s chain with the box at `target`. Bodies: arm_link1..N
//! (hinges arm_joint1..N), the last one carries the hand, fingers finger_left/finger_right (slides
//! finger_joint_left/right, 0 = touching, positive = open), site "tcp" at the chain's tip; body
//! "object" with a free joint (its frame the TCP's while held; a bottle's geom runs from its
//! origin, the top, along the bottle axis); world geoms box_floor, box_wall_xp/xn/yp/yn (a ball's
//! scene only), mount (when the ground is below the base), ground. The arm's capsules are named
//! after their shapes (scene::ArmShape::name); those named in scene::ArmShapes as the hand's or the
//! fingers' only touch the scenery (the gripper's own geoms hold and free the object).
std::string scene_mjcf(const RobotModel& robot, const SceneSpec& spec, const Eigen::Vector3d& target);

}  // namespace throwkit::sim
