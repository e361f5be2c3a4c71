// One joint's motion as constant-jerk pieces: the velocity ramp between two velocities at zero
// acceleration, the approach family (ramp to a peak velocity, cruise, ramp to the release
// velocity) with its time-optimal member, and the acceleration-limited (jerk-free) lower bound.
#pragma once

#include <cstddef>
#include <vector>

namespace throwkit::trajectory {

//! One polynomial piece of one joint: constant jerk over [t0, t0 + dt]; the state is at t0.
//! q(t0 + s) = q + dq s + ddq s^2 / 2 + jerk s^3 / 6.
struct Piece {
  double t0 = 0;    //!< start time [s]
  double dt = 0;    //!< duration [s], >= 0
  double q = 0;     //!< position at t0 [rad]
  double dq = 0;    //!< velocity at t0 [rad/s]
  double ddq = 0;   //!< acceleration at t0 [rad/s^2]
  double jerk = 0;  //!< constant jerk [rad/s^3]
};

//! Position, velocity, acceleration of a piece s seconds after its start.
struct JointState {
  double q = 0, dq = 0, ddq = 0;
};
inline JointState eval_piece(const Piece& p, double s) {  // inline: it runs inside every search
  return {p.q + s * (p.dq + s * (p.ddq / 2 + s * p.jerk / 6)), p.dq + s * (p.ddq + s * p.jerk / 2), p.ddq + s * p.jerk};
}

//! Limits of one joint (symmetric velocity, acceleration, jerk) [rad/s, rad/s^2, rad/s^3].
//! jerk = infinity gives the acceleration-limited (second-order) model.
struct JointDynLimits {
  double v = 0, a = 0, j = 0;
};

//! Duration [s] of the fastest change of velocity by |dv| [rad/s] starting and ending at zero
//! acceleration: 2 sqrt(|dv|/J) when |dv| < A^2/J, else |dv|/A + A/J (|dv|/A when J is infinite).
double ramp_time(double dv, double a_max, double j_max);

//! Appends the pieces of that fastest velocity change from (q, v1, a = 0) at time t to v2, and
//! returns the end time. Its displacement is (v1 + v2)/2 times its duration (odd-symmetric acc.).
double append_ramp(std::vector<Piece>& out, double t, double q, double v1, double v2, double a_max,
                   double j_max);

//! The fastest velocity change from (v1, a1) to (v2, a2) [rad/s, rad/s^2] with |a| <= a_max and
//! |jerk| <= j_max (finite), one of a1, a2 zero, both within a_max: a jerk phase to a peak
//! acceleration, a plateau at +-a_max when the peak would pass it, a jerk phase to a2 (the
//! time-optimal control of the acceleration, bang-bang with one switch). With a1 = a2 = 0 it is
//! append_ramp's. Appends its pieces from (q, v1, a1) at time t and returns the end time; the
//! last piece ends exactly at (v2, a2).
double append_ramp_acc(std::vector<Piece>& out, double t, double q, double v1, double a1, double v2, double a2,
                       double a_max, double j_max);

//! Duration [s] and displacement [rad] of that velocity change.
struct RampSpan {
  double duration = 0, displacement = 0;
};
RampSpan ramp_span(double v1, double a1, double v2, double a2, double a_max, double j_max);

//! A member of the approach family from rest at 0 to displacement d [rad], velocity vr and
//! acceleration ar: ramp 0 -> vc, cruise at vc for t_cruise, ramp vc -> (vr, ar); every other
//! boundary at zero acceleration. The last ramp may use |ar| as its acceleration bound when that
//! is above the limits' (a slowed-down approach still reaches the release acceleration).
struct ApproachShape {
  double vc = 0;        //!< peak (cruise) velocity [rad/s]
  double t_cruise = 0;  //!< cruise duration [s]
  double duration = 0;  //!< total [s]
};

//! The family's members that can be time-optimal, fastest first: cruise at +-v_max when the
//! displacement allows it, and every peak velocity with no cruise (roots of the displacement
//! equation, found on an 8-cell grid plus the points where it is not smooth, touching pairs by a
//! bracketed maximum search; docs/trajectory.md). Never empty for finite limits.
std::vector<ApproachShape> approach_candidates(double d, double vr, const JointDynLimits& lim, double ar = 0);

//! The shortest time [s] from rest to (d, vr) with |v| <= v_max and |a| <= a_max and no jerk
//! limit or position limit: a rigorous lower bound for any jerk-limited motion (the second-order
//! time-optimal control is bang-bang with a possible cruise at +-v_max, which this family holds).
double approach_lower_bound(double d, double vr, double v_max, double a_max);

//! Appends an approach shape's pieces from (q0, rest) at time t; returns the end time.
double append_approach(std::vector<Piece>& out, double t, double q0, double vr, const ApproachShape& s,
                       const JointDynLimits& lim, double ar = 0);

//! Extreme values of position, velocity, acceleration and |jerk| over pieces, found analytically
//! (roots of the velocity quadratic and acceleration line inside each piece, and its ends).
struct PieceExtrema {
  double q_min = 0, q_max = 0, dq_abs = 0, ddq_abs = 0, jerk_abs = 0;
};
PieceExtrema piece_extrema(const std::vector<Piece>& pieces);

//! State of one joint at time t: before the first piece its start state, after the last at rest
//! at its end position. `cursor` makes calls in increasing time cheap; any start is valid.
JointState state_at(const std::vector<Piece>& pieces, double t, std::size_t& cursor);

//! Upper bounds of |velocity|, |acceleration| and |jerk| of one joint over [ta, tb] (exact maxima
//! of the pieces overlapping it, clipped to it; before the first piece the joint holds its start
//! state, after the last it is at rest). `cursor` speeds up calls in increasing time; any start is
//! valid.
struct MotionBounds {
  double dq = 0, ddq = 0, jerk = 0;
  //! The integral of |jerk| over each half of [ta, tb] (the total variation of the acceleration
  //! there) [rad/s^2].
  double ddq_variation[2] = {0, 0};
  int pieces = 0;          //!< pieces overlapping (ta, tb) with a positive length
  double jerk_value = 0;   //!< the (signed) jerk there when pieces <= 1
  double inner_cut = -1;   //!< a piece boundary inside (ta, tb), the nearest to its middle (-1: none)
};
MotionBounds motion_bounds(const std::vector<Piece>& pieces, double ta, double tb, std::size_t& cursor);

}  // namespace throwkit::trajectory
