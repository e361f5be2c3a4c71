// Which way the hand faces at release. The point-mass throw fixes the tip's position and velocity;
// when the tip lies on the last joint's axis (the Panda's and FR3's hand), that joint's angle is
// still free, and it decides where the fingers are when they open. Freed, the ball flies on while
// the hand brakes and falls behind it; if a finger lies across that drift, the ball rubs along it
// and leaves slow and deflected (docs/sim.md). The roll turns the last joint so that the fingers'
// axis (the tip frame's y axis, the Franka Hand's convention) is perpendicular to the ball's drift
// away from the hand, measured on the planned trajectory.
#pragma once

#include <limits>
#include <optional>

#include <Eigen/Core>

#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::trajectory {

//! The gravity the ball's drift is computed with [m/s^2] (flight models and throw-sim default to it).
constexpr double kStandardGravity = 9.81;
//! How far the ball must drift from the tip before the drift's direction is taken [m]: the
//! Franka Hand's pad width, over which ball and pads overlap.
constexpr double kRollClearance = 0.02;
//! The drift is followed this long after release at most [s].
constexpr double kRollHorizon = 0.2;

//! The turn of the last joint [rad] to add to q_r(n-1) (in (-pi/2, pi/2], either finger may be
//! below), or nothing when the roll does not apply: the tip is off the last joint's axis, that
//! axis is not the tip's z axis, or the ball does not drift kRollClearance within kRollHorizon.
//! `tr` is the trajectory planned to (q_r, dq_r); the ball flies from the tip's release state
//! under `gravity` [m/s^2] along -z. The tip's motion after release does not depend on the last
//! joint's angle, so the same trajectory re-planned to the turned q_r has the same drift.
//! drift_tip (when given and a drift is found) gets that drift in the tip frame before the turn [m].
std::optional<double> release_roll(const RevoluteChain& chain, const ThrowTrajectory& tr, const Eigen::VectorXd& q_r,
                                   const Eigen::VectorXd& dq_r, double gravity, Eigen::Vector3d* drift_tip = nullptr);

//! Of delta, delta - pi and delta + pi, the smallest turn that keeps q_last + turn within
//! [lo, hi] (the fingers are symmetric), or nothing.
std::optional<double> roll_within(double q_last, double delta, double lo, double hi);

//! What plan_rolled did.
enum class Roll { turned, kept, not_applicable, out_of_limits, replan_failed };

//! A trajectory with the hand rolled for the release.
struct RolledPlan {
  ThrowTrajectory tr;
  Eigen::VectorXd q_r;  //!< the release configuration planned to (q_r with the last joint turned)
  double turn = 0;      //!< added to the last joint [rad]
  Roll roll = Roll::kept;
  //! The ball's drift from the tip where it reaches kRollClearance, in the tip frame before the
  //! turn [m] (NaN when none was found); its z < 0 means the ball drifts into the palm.
  Eigen::Vector3d drift_tip = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

//! Plans to (q_r, dq_r, ddq_r) (ddq_r empty: zero; errors as Planner::plan), then, when
//! release_roll gives a turn of more than 1e-9 rad that roll_within keeps within the last
//! joint's limits, plans again to the turned configuration with the same ddq_r (the tip's motion
//! does not depend on the last joint's angle); if that plan fails, the first one is kept
//! (Roll::replan_failed).
RolledPlan plan_rolled(const Planner& planner, const RevoluteChain& chain, const Eigen::VectorXd& start,
                       const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r, double gravity,
                       const Eigen::VectorXd& ddq_r = Eigen::VectorXd());

}  // namespace throwkit::trajectory
