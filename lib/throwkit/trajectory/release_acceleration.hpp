// The release state's joint accelerations (docs/trajectory.md, "Release acceleration"). At the
// release the tip accelerates by J(q) q̈ + J̇(q, q̇) q̇; with q̈ = 0 that is J̇ q̇ alone, which can
// exceed the Cartesian acceleration limit or push the ball forward. This chooses q̈ (the smallest
// in the joints' limit-weighted norm) that moves the tip's acceleration to the nearest point
// within the limits where the hand falls back from the ball (u · a <= 0, u the release
// direction), and keeps today's q̈ = 0 whenever that already holds.
#pragma once

#include <string>

#include <Eigen/Core>

#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/tip_motion.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::trajectory {

//! The share of each joint's acceleration limit a release acceleration may use: the rest is
//! the braking's, which starts from it.
constexpr double kReleaseJointShare = 0.5;
//! The share of the Cartesian acceleration limits the tip's release acceleration is moved to
//! (room for the jerk-limited approach to arrive there); a second try uses kReleaseCartShareMax.
constexpr double kReleaseCartShare = 0.8;
constexpr double kReleaseCartShareMax = 0.97;

//! What choose_release_acceleration found.
struct ReleaseAcceleration {
  Eigen::VectorXd ddq;                          //!< [rad/s^2]; zero when q̈ = 0 already holds
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  //!< the tip's acceleration with it [m/s^2]
  Eigen::Vector3d dw = Eigen::Vector3d::Zero(); //!< its rotational acceleration [rad/s^2]
  double along = 0;     //!< a · u, the acceleration along the release direction [m/s^2]
  double a_own = 0, dw_own = 0;  //!< |J̇ q̇| of translation [m/s^2] and rotation [rad/s^2]: with q̈ = 0
  bool limits_fix = false;  //!< q̈ = 0 breaks a Cartesian limit (not only the release condition)
  std::string failure;  //!< empty when ok, else why none exists (no commas)
  bool ok() const { return failure.empty(); }
};

//! The release acceleration of (q, dq) under `limits` (joint accelerations within
//! kReleaseJointShare of theirs, and none that pushes a joint at 95 % of its speed limit further
//! towards it). With release_condition false only the Cartesian limits are sought (u · a free).
//! The result is verified on the exact tip motion; failure names the quantity that is missed.
ReleaseAcceleration choose_release_acceleration(const TipMotionModel& tip, const ArmLimits& limits,
                                                const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                                bool release_condition = true);

}  // namespace throwkit::trajectory
