// The throw trajectory: from a start configuration at rest to the release state (q_r, dq_r, ddq_r)
// exactly at t_release, then braking to rest, within the joint position, velocity, acceleration
// and jerk limits at every instant (closed-form constant-jerk pieces whose extrema are checked
// analytically) and the tip's Cartesian limits (proved between adaptive nodes, met by
// time-scaling). Method and what is proved vs sampled: docs/trajectory.md.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/robot/tip_motion.hpp"
#include "throwkit/trajectory/jerk_profile.hpp"

namespace throwkit::trajectory {

//! Every limit the planner respects (joint from the URDF + profile, Cartesian from the profile).
struct ArmLimits {
  Eigen::VectorXd q_min, q_max;           //!< position [rad]
  Eigen::VectorXd dq_max, ddq_max, dddq_max;  //!< velocity, acceleration, jerk [rad/s, /s^2, /s^3]
  double cart_v = 0, cart_a = 0, cart_j = 0;  //!< tip translation [m/s, m/s^2, m/s^3] (inf = none)
  double rot_v = 0, rot_a = 0, rot_j = 0;     //!< tip rotation [rad/s, rad/s^2, rad/s^3] (inf = none)
  //! From a robot and its profile; the profile must give acceleration and jerk for every joint
  //! (else input_error naming the missing key).
  static ArmLimits from(const RobotModel& robot, const LimitsProfile& profile);
};

//! The longest trajectory (t_end) the planner plans and a TRAJECTORY file may hold [s].
inline constexpr double kMaxTrajectoryDuration = 3600;

//! Planner settings.
struct PlanOptions {
  bool cartesian = true;        //!< enforce the tip's Cartesian limits (else only report peaks)
  double cart_step = 2.5e-4;    //!< step of the sampled Cartesian peaks (report only) [s]
  double cert_step = 0.128;     //!< the Cartesian proof's step, up to 4x far from the limits [s] (docs/trajectory.md)
  double cert_min_step = 1.0 / 32768;  //!< narrowest interval the proof halves down to [s]
  double release_delay = 0;     //!< gripper open command this long before release [s], >= 0
  double time_grid = 0;         //!< when > 0, pad the start with rest so t_release is a multiple [s]
  bool report_peaks = true;     //!< sample the Cartesian peaks for the report even when not enforced
  bool proportional_brake = true;  //!< brake all joints along the release direction (else each its fastest)
};

//! Peak tip quantities along a trajectory (finite differences at PlanOptions::cart_step).
struct CartesianPeaks {
  double v = 0, a = 0, j = 0;  //!< translation [m/s, m/s^2, m/s^3]
  double w = 0, dw = 0, ddw = 0;  //!< rotation [rad/s, rad/s^2, rad/s^3]
  double t_worst = 0;  //!< time of the largest limit ratio [s]
  double worst_ratio = 0;  //!< largest value / limit over the six quantities
  int worst_order = 1;     //!< its derivative order: 1 speed, 2 acceleration, 3 jerk
};

//! Joint states at one instant.
struct ArmState {
  Eigen::VectorXd q, dq, ddq;
};

//! A planned throw. Joint i's motion is joints[i] (pieces back to back from t = 0); after its
//! last piece a joint is at rest.
struct ThrowTrajectory {
  std::vector<std::vector<Piece>> joints;
  double t_release = 0;     //!< release instant [s]
  double t_end = 0;         //!< every joint at rest from here on [s]
  double t_gripper = 0;     //!< gripper open command [s] (t_release - release_delay)
  double t_start_pad = 0;   //!< rest before the approach starts (delay / time grid) [s]
  double approach_bound = 0;       //!< joint-only lower bound of the approach duration [s]
  double approach_joint_only = 0;  //!< synchronised approach duration, joint limits only [s]
  double scale_approach = 1;  //!< time-scaling of the approach limits (1 = joint limits bind)
  double scale_brake = 1;     //!< time-scaling of the braking limits
  int slowest_joint = 0;      //!< 0-based joint that sets the approach duration
  bool brake_proportional = false;  //!< braking along the release direction (false: each joint its fastest stop)
  double release_push = 0;    //!< max tip acceleration along the release velocity at and after release, first 5 ms [m/s^2]
  double release_push_time = 0;  //!< how long that stays > 0 after release [s]
  CartesianPeaks peaks;       //!< over the whole trajectory
  double approach() const { return t_release - t_start_pad; }  //!< approach duration [s]
  double braking() const { return t_end - t_release; }          //!< braking duration [s]
  int dof() const { return static_cast<int>(joints.size()); }
  //! Joint positions, velocities and accelerations at time t (t < 0 = start, t > t_end = rest).
  ArmState at(double t) const;
  //! The same into arrays of dof() entries, without allocation; cursor (dof() entries, any
  //! start) makes calls in increasing t cheap.
  void state(double t, std::size_t* cursor, double* q, double* dq, double* ddq) const;
};

//! Plans throws for one arm. Immutable; share between threads.
class Planner {
 public:
  Planner(const RevoluteChain& chain, ArmLimits limits, PlanOptions options);
  //! Plans from `start` (at rest) to (q_r, dq_r). Errors: a start or release outside the limits
  //! -> usage_error naming the joint and the quantity; no way to stop within the position limits,
  //! an approach that cannot stay in them, Cartesian limits that cannot be met, or a throw
  //! longer than kMaxTrajectoryDuration -> Error no_solution naming the joint or quantity.
  //! brake_scale in (0, 1]: the braking scale to prove first (a replan whose braking cannot
  //! differ, e.g. with only the hand turned, keeps the first plan's); the search runs only when
  //! the braking at that scale fails.
  ThrowTrajectory plan(const Eigen::VectorXd& start, const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r,
                       double brake_scale = 0) const;
  //! The same to the release state (q_r, dq_r, ddq_r): the approach's last ramp ends at the
  //! release acceleration ddq_r (each |ddq_r,i| below its limit, else usage_error "ddq_release")
  //! and the braking starts from it. With ddq_r = 0 it is the plan above.
  ThrowTrajectory plan(const Eigen::VectorXd& start, const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r,
                       const Eigen::VectorXd& ddq_r, double brake_scale = 0) const;
  //! The tip's peak Cartesian quantities of a trajectory over [t0, t1] at the planner's step;
  //! with stop_at_violation the scan ends at the first value over its limit; step > 0 replaces
  //! the planner's step [s].
  CartesianPeaks cartesian_peaks(const ThrowTrajectory& tr, double t0, double t1, bool stop_at_violation = false,
                                 double step = 0) const;
  //! Proven upper bounds of the tip's Cartesian quantities over [t0, t1] at every instant
  //! (exact twist and its derivative at adaptive nodes, the jerk bounded from the joint pieces);
  //! worst_ratio > 1 when a limit is broken or cannot be proved; with stop_at_violation the scan
  //! ends at the first such interval; the cert_step-wide interval around the time `first` (when
  //! inside [t0, t1]) is proved before the others.
  CartesianPeaks certified_peaks(const ThrowTrajectory& tr, double t0, double t1, bool stop_at_violation = false,
                                 double first = -1) const;
  //! The largest exact ratio of a tip quantity to its limit over [t0, t1] found by a local
  //! maximum search that starts at `guess` (outside [t0, t1]: at the highest point of a grid at
  //! cert_step) with steps of `window` [s] (no proof): attained, so a lower bound of the worst
  //! ratio there; t_worst and worst_order say where and which order, the values are those at
  //! that instant. Without `jerk`, only speeds and accelerations (orders 1 and 2) are looked at.
  CartesianPeaks peak_near(const ThrowTrajectory& tr, double t0, double t1, double guess, double window,
                           bool jerk = true) const;
  const ArmLimits& limits() const { return lim_; }
  const PlanOptions& options() const { return opt_; }

 private:
  RevoluteChain chain_;
  TipMotionModel tip_;
  ArmLimits lim_;
  PlanOptions opt_;
};

}  // namespace throwkit::trajectory
