// The fixed world of a throw (docs/robot.md, "The scene"): what the robot stands on (a pedestal
// column or a table top whose top is the base plane z = 0), the ground, the open target box
// centred on the target, and optional obstacles. One description, used by the planners' clearance
// checks and written out as throw-sim's MuJoCo scene.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/scene/shapes.hpp"

namespace throwkit::scene {

//! What the robot base stands on.
enum class MountKind { pedestal, table };
const char* mount_kind_name(MountKind k);

//! The mount: a block centred under the base, its top at z = 0, down to the ground. A pedestal is
//! the column the arm stands on; a table is wide, and boxes stand on it.
struct Mount {
  MountKind kind = MountKind::pedestal;
  Eigen::Vector2d size{0.5, 0.5};  //!< x, y extent [m]
};

//! Default table size [m] (a 1.2 x 0.8 m bench).
inline const Eigen::Vector2d kDefaultTableSize{1.2, 0.8};

//! The open target box: inner size, its opening's centre at the target, the floor `size.z()`
//! below it (throw-sim builds exactly these walls and floor).
struct TargetBox {
  Eigen::Vector3d size{0.25, 0.25, 0.15};  //!< inner x, y extent and wall height (depth) [m]
  double wall = 0.02;  //!< wall thickness, outside the inner size [m]
  //! Floor thickness, below the inner floor [m]. Thick because MuJoCo's contacts are soft: with
  //! its default solref/solimp a ball arriving at v sinks up to about v·0.007 s into a geom, and
  //! once its centre passes a slab's middle it is pushed out of the far side; 0.1 m holds a ball
  //! of r = 0.03 m up to about 11 m/s (docs/sim.md).
  double floor = 0.1;
};

//! Default clearance the arm keeps from the scene and from itself [m].
inline constexpr double kDefaultClearance = 0.02;
//! Radius around the base axis (x = y = 0) the robot base occupies above z = 0 [m].
inline constexpr double kBaseRadius = 0.1;

//! The whole fixed world but the target.
struct Scene {
  Mount mount;
  TargetBox box;
  //! Ground height [m]; NaN: default_ground_z of the run's lowest target.
  double ground_z = std::numeric_limits<double>::quiet_NaN();
  std::vector<Aabb> obstacles;  //!< extra boxes (a scene file)
  double clearance = kDefaultClearance;  //!< distance every arm shape keeps [m]
};

//! The ground's default height: 0.1 m below the lowest box floor, never above the base (z = 0).
double default_ground_z(double lowest_target_z, const TargetBox& box);
//! The ground a run uses: the scene's when set, else default_ground_z of the run's lowest target
//! (lowest_target_z; 0 for none).
double run_ground_z(const Scene& scene, double lowest_target_z);

//! Checks the scene's values (ValueError naming the quantity: mount_size, box_size, box_wall,
//! box_floor, ground_z, clearance, obstacle).
void check_scene(const Scene& scene, double ground_z);

//! The mount block and the ground slab (mount = true on the block) for ground height ground_z.
std::vector<Aabb> mount_and_ground(const Scene& scene, double ground_z);
//! The target box's floor and four walls with the opening's centre at `target`.
std::vector<Aabb> box_parts(const Eigen::Vector3d& target, const TargetBox& box);
//! Everything fixed for a throw into `target`: mount, ground, the box and the obstacles.
std::vector<Aabb> world_for(const Scene& scene, const Eigen::Vector3d& target, double ground_z);

//! A box at `target` must stand clear of the robot: not intersecting the mount block, the base
//! (kBaseRadius about the base axis above z = 0) or an obstacle, its floor above the ground (with a
//! table mount: at or above the table top z = 0, on which boxes stand).
//! ValueError "box_size" (or "ground_z") naming the box, the target and what it meets.
void check_box_placement(const Eigen::Vector3d& target, const Scene& scene, double ground_z);

//! Obstacles from a scene file: one box a line, "cx cy cz sx sy sz [name]" (centre and full
//! size [m]); blank and '#' lines skipped. A malformed line: input_error with the line number.
std::vector<Aabb> read_obstacles(const std::string& path);

}  // namespace throwkit::scene
