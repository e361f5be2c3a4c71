// The two primitives the scene is made of: capsules (every shape of the arm, the hand and the
// held ball: a segment swept by a sphere) and axis-aligned boxes (the mount, the ground slab, the
// target box's walls and floor, obstacles). Distances between them, exact up to a tolerance
// stated per function; negative values are penetration depths only in the sense "< 0 = overlap".
#pragma once

#include <string>

#include <Eigen/Core>

namespace throwkit::scene {

//! The points within r of the segment a-b [m] (a sphere when a = b).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double r = 0;
};

//! An axis-aligned box lo <= x <= hi [m], with a name for messages ("pedestal", "box_wall_xp").
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  std::string name;
  bool mount = false;  //!< part of what the robot stands on (the links that sit on it are not checked against it)
};

//! Distance from point p to the box (0 inside) [m].
double point_box_distance(const Eigen::Vector3d& p, const Aabb& box);

//! Closest distance between segments p0-p1 and q0-q1 [m] (exact, degenerate segments included).
double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1);

//! Closest distance between the segment a-b and the box (0 when they meet) [m]; the distance is
//! convex along the segment and is minimised to 1e-9 m.
double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Aabb& box);

//! Gap between two capsules: segment distance minus both radii [m] (< 0: they overlap).
double gap(const Capsule& c, const Capsule& d);

//! Gap between a capsule and a box [m] (< 0: they overlap). A cheap lower bound is tried first:
//! when the capsule's bounding sphere is farther than `enough`, that bound is returned instead of
//! the exact gap (pass +inf for the exact value always).
double gap(const Capsule& c, const Aabb& box, double enough);

}  // namespace throwkit::scene
