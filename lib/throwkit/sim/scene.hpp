// The physics scene of a simulated throw (docs/sim.md): the arm's kinematic tree from the same
// KDL chain as every other tool, simple collision capsules for its links, a Franka-Hand-like
// gripper at the chain's tip (hand housing, two prismatic fingers with pads), a free ball, an
// open box whose opening is centred on the target, and the ground plane; written as MJCF text.
#pragma once

#include <string>

#include <Eigen/Core>

#include "throwkit/robot/robot.hpp"

namespace throwkit::sim {

//! Contact parameters of every geom; defaults are MuJoCo 2.2's own geom defaults.
struct ContactParams {
  Eigen::Vector3d friction{1, 0.005, 0.0001};  //!< sliding, torsional [-], rolling [m]
  Eigen::Vector2d solref{0.02, 1};             //!< time constant [s], damping ratio [-]
  Eigen::Vector3d solimp{0.9, 0.95, 0.001};    //!< impedance d0, dwidth [-], width [m]
  int condim = 3;                              //!< contact dimensionality: 1, 3, 4 or 6
};

//! The thrown ball.
struct ObjectSpec {
  double radius = 0.03;  //!< [m]
  double mass = 0.06;    //!< [kg]
};

//! The open box: inner size, its opening's centre at the target, the floor `depth` below.
struct BoxSpec {
  Eigen::Vector3d size{0.25, 0.25, 0.15};  //!< inner x, y extent and wall height (depth) [m]
  double wall = 0.02;  //!< wall thickness, outside the inner size [m]
  //! Floor thickness, below the inner floor [m]. Thick because MuJoCo's contacts are soft: with
  //! its default solref/solimp a ball arriving at v sinks up to about v·0.007 s into a geom
  //! (critically damped, time constant 0.02 s), and once its centre passes a slab's middle it is
  //! pushed out of the far side. 0.1 m holds a ball of r = 0.03 m up to about 11 m/s; a 0.02 m
  //! floor let half of the grid's throws through (docs/sim.md).
  double floor = 0.1;
};

//! The gripper: the fingers open at `finger_speed` each from holding the ball to `max_opening`.
struct GripperSpec {
  double finger_speed = 0.05;  //!< per finger [m/s] (Franka Hand: 0.1 m/s of width, docs/sim.md)
  double max_opening = 0.04;   //!< per finger [m] (the URDF's finger joint range)
};

//! Everything of the scene but the target (which moves the box per throw, sim_model.hpp).
struct SceneSpec {
  ObjectSpec object;
  BoxSpec box;
  GripperSpec gripper;
  ContactParams contact;
  double timestep = 0.001;  //!< [s]
  double ground_z = 0;      //!< ground plane height [m] (default_ground_z)
  double gravity = 9.81;    //!< [m/s^2], downwards along -z
};

//! Radius of the links' collision capsules [m] (docs/sim.md).
inline constexpr double kLinkRadius = 0.06;
//! Radius around the base axis (x = y = 0) the robot base occupies [m].
inline constexpr double kBaseRadius = 0.1;

//! Checks every value of `spec` (ValueError naming the quantity: object_radius, object_mass,
//! box_size, timestep, friction, solref, solimp, condim, finger_speed, ground_z, gravity); the
//! ball must fit the fully open gripper (2 * radius < 2 * max_opening).
void check_scene(const SceneSpec& spec);

//! The ground's default height: 0.1 m below the lowest box floor, never above the base (z = 0).
double default_ground_z(double lowest_target_z, const BoxSpec& box);

//! A box at `target` must not intersect the robot base (a vertical cylinder of kBaseRadius about
//! the base axis): ValueError "box_size" naming the box and the target otherwise. Its floor must be
//! above the ground: ValueError "ground_z".
void check_box_placement(const Eigen::Vector3d& target, const BoxSpec& box, double ground_z);

//! The MJCF text of the scene for `robot`'s chain with the box at `target`. Bodies: arm_link1..N
//! (hinges arm_joint1..N), the last one carries the hand, fingers finger_left/finger_right (slides
//! finger_joint_left/right, 0 = touching, positive = open), site "tcp" at the chain's tip; body
//! "object" with a free joint; world geoms box_floor, box_wall_xp/xn/yp/yn, ground.
std::string scene_mjcf(const RobotModel& robot, const SceneSpec& spec, const Eigen::Vector3d& target);

}  // namespace throwkit::sim
