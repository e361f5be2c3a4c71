// Clearance along a motion, proved between nodes (docs/robot.md, "Clearance along a motion"): at
// a node t every arm shape's gap to the world and to the other shapes is computed exactly; no
// point of a shape moves faster than V(t, h) = sum_i reach_i (|dq_i(t)| + ddq_max_i h) over
// [t, t + h], so a gap g > c stays above the clearance c for as long as V h < g - c (half of that
// for two moving shapes). The next node is placed there; the motion is never sampled blindly.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/scene/arm_shapes.hpp"
#include "throwkit/scene/shapes.hpp"

namespace throwkit::scene {

//! The arm's joint positions and velocities at time t, into arrays of dof entries.
using MotionFn = std::function<void(double t, double* q, double* dq)>;

//! What a clearance check found.
struct ClearanceResult {
  bool ok = true;
  double min_gap = std::numeric_limits<double>::infinity();  //!< smallest gap at a node [m]
  double t = 0;            //!< where (the first node below the clearance when !ok) [s]
  std::string a, b;        //!< the two bodies there (an arm shape; a world box, a shape or "ball")
  bool self = false;       //!< a and b are both arm shapes
  long nodes = 0;          //!< nodes evaluated
  bool unproved = false;   //!< !ok because the node budget ran out, not because of a contact
};

//! Checks motions of one arm. Immutable; share between threads (scratch is per call).
class ClearanceChecker {
 public:
  //! ddq_max: per joint acceleration bound of every checked motion [rad/s^2].
  ClearanceChecker(const ArmShapes& shapes, Eigen::VectorXd ddq_max, double clearance);
  //! The checker of `robot`'s shapes (ArmShapes::from_robot with link_radius, ball_radius and
  //! given), the self pairs that are apart by the clearance at `reference`.
  static ClearanceChecker for_arm(const RobotModel& robot, double link_radius, double ball_radius,
                                  const std::vector<NamedCapsule>& given, const Eigen::VectorXd& reference,
                                  double clearance, Eigen::VectorXd ddq_max);

  //! Every arm shape against `world` and the self pairs over [t0, t1]; the held ball (if the
  //! shapes have one) only before t_release.
  ClearanceResult check_arm(const MotionFn& motion, double t0, double t1, const std::vector<Aabb>& world,
                            double t_release) const;

  //! The freed ball (radius r, centre p0 + v0 s - g s^2 / 2 e_z at s = t - t_release) against
  //! every arm shape over [t_release, t_land]. Shapes closer than the clearance at the release (the
  //! fingers, the hand) are left out until the ball is clear of all of them, which must happen
  //! within `clear_within` seconds; from then on, and for every other shape from the release, the
  //! gap stays at least the clearance. The ball must not touch any box of `world` (the mount,
  //! the ground, obstacles; not the target box it flies into) on its way.
  ClearanceResult check_ball(const MotionFn& motion, double t_release, double t_land, const Eigen::Vector3d& p0,
                             const Eigen::Vector3d& v0, double gravity, double r, double clear_within,
                             const std::vector<Aabb>& world = {}) const;

  //! One configuration at rest: every arm shape (but the ball) against `world` and the self pairs;
  //! ok when every gap is at least the clearance.
  ClearanceResult check_pose(const double* q, const std::vector<Aabb>& world) const;

  double clearance() const { return clearance_; }
  const ArmShapes& shapes() const { return shapes_; }

 private:
  //! Point-speed bound coefficients at a node: V(h) = A + B h.
  void speed_bound(const double* dq, double& A, double& B) const;
  ArmShapes shapes_;
  Eigen::VectorXd ddq_max_;
  double clearance_;
  long max_nodes_ = 200000;
};

//! A start pose at rest must keep the clearance from `world` (the mount and the ground):
//! ValueError "start_clearance" naming the two bodies otherwise.
void require_clear_start(const ClearanceChecker& checker, const Eigen::VectorXd& start, const std::vector<Aabb>& world);

//! The largest h >= 0 with (A + B h) h <= slack (slack >= 0).
double step_within(double slack, double A, double B);

}  // namespace throwkit::scene
