// One planned throw executed in MuJoCo (docs/sim.md): the arm plays the trajectory back
// kinematically (joint positions and velocities set before every step), the object is held
// rigidly in the closed hand until the fingers start to open (the gripper command plus its delay),
// then the fingers open at the gripper's speed and the object leaves by contact; the run ends when
// it rests (or a ball hits the ground, or time runs out). Measures the release (last contact with
// the hand), the crossing of the target height (a bottle: where it first touches the ground),
// where the object comes to rest, whether a ball is in the box and whether a bottle stands.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/robot/kinematics.hpp"
#include "throwkit/robot/robot.hpp"
#include "throwkit/sim/sim_model.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

struct mjData_;

namespace throwkit::sim {

//! What may differ between trials of one throw.
struct TrialSettings {
  double command_shift = 0;  //!< added to the trajectory's gripper command time [s] (< 0: earlier)
  double gripper_delay = 0;  //!< from the command to the fingers starting to open [s], >= 0
  //! The arm plays the trajectory back at this rate (> 0): q(s t), s q'(s t), so the release
  //! velocity is s times the planned one (and the gripper command and release come at t / s);
  //! s <= 1 keeps every joint limit.
  double speed_scale = 1;
};

//! When a run ends.
struct StopRule {
  double max_time = 3;        //!< after the arm is at rest and the hold has ended [s]
  double settle_speed = 0.01; //!< the ball rests below this speed [m/s] ...
  double settle_time = 0.2;   //!< ... for this long [s]
  double trapped_time = 0.1;  //!< or stays trapped in the box (ThrowOutcome::in_box) this long [s]
  double after_ground = 0.05; //!< a ground contact ends a ball's run this much later [s]
};

//! A gap in the object's contact with the arm longer than this ends the release [s]: a ball that
//! rubs along a pad may lose and regain contact for a few steps.
inline constexpr double kReleaseGap = 0.02;

//! The first thing the ball touches after leaving the hand.
enum class FirstHit { none = 0, box_floor = 1, box_wall = 2, ground = 3, scenery = 4 };  //!< scenery: the mount or an obstacle
const char* first_hit_name(FirstHit h);

//! One sample of the object's path: the ball's centre or the bottle's centre of mass.
struct TracePoint {
  double t = 0;
  Eigen::Vector3d pos, vel;
  //! The planned flight at t (NaN before the planned release): the point mass from the planned tip
  //! state, or the bottle's centre of mass from the planned tip twist (a parabola in both cases).
  Eigen::Vector3d planned;
  bool held = false;
};

//! The outcome of one simulated throw.
struct ThrowOutcome {
  double t_command = 0;      //!< gripper open command [s]
  double t_open = 0;         //!< the hold ends, fingers start to open [s]
  double t_release_plan = 0; //!< planned release [s]
  //! The end of the release contact: the last step touching the hand or arm in the first stretch
  //! of contact after the hold ends, gaps up to kReleaseGap included (t_open without one) [s].
  double t_release = 0;
  Eigen::Vector3d p_release, v_release, w_release;  //!< simulated at t_release [m, m/s, rad/s]
  Eigen::Vector3d p_plan, v_plan, w_plan;           //!< planned tip state at t_release_plan (the file's
                                                    //!< plan, whatever the playback rate)
  //! The planned release velocity's direction in the TCP frame (z out of the fingertips, y the
  //! fingers' axis): a ball can leave the closed hand freely along x and +z only.
  Eigen::Vector3d dir_plan_tcp;
  //! The world z component of the fingers' axis (TCP y) at the planned release: |1| = one finger
  //! right below the ball (gravity pulls the freed ball onto it), 0 = fingers side by side.
  double finger_axis_z = 0;
  //! The ball came down through the target height; a bottle touched the ground (cross: its base
  //! centre then).
  bool crossed = false;
  Eigen::Vector2d cross = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());  //!< x, y there [m]
  double land_error = std::numeric_limits<double>::quiet_NaN();  //!< horizontal distance to the target there [m]
  FirstHit first_hit = FirstHit::none;
  Eigen::Vector3d rest;      //!< the ball's position at the end [m]
  bool settled = false;      //!< it rested (speed below StopRule::settle_speed long enough)
  //! At the end the ball is trapped in the box: its centre inside the inner walls and its energy
  //! too low to lift the centre to the opening (z + |v|^2 / 2g < target z), so it can only come to
  //! rest inside (with MuJoCo's default condim 3 a ball rolls without rolling resistance and may
  //! take long to rest).
  bool in_box = false;
  //! The ball's centre went into the box's floor or a wall past the slab's middle: the soft
  //! contact let it sink deeper than the slab can hold, and MuJoCo pushes it out of the far side.
  //! Thicker slabs (BoxSpec) or a stiffer solref fix that; such a row is not physics.
  bool breach = false;
  //! The object touched the arm again after the release contact (e.g. a ball or bottle flying back
  //! onto the robot); t_hit_arm: the first such contact [s] (NaN without one).
  bool hit_arm = false;
  double t_hit_arm = std::numeric_limits<double>::quiet_NaN();
  //! An arm shape (link capsule, gripper geom or hand capsule) touched the mount, the ground, an
  //! obstacle, another arm shape (the planner's self pairs) or the
  //! box at some step of the whole trajectory (a kinematic playback cannot be pushed away: a
  //! failure, not a deflection); the first such contact's time [s] and MuJoCo geom ids (-1: none).
  bool arm_contact = false;
  double t_arm_contact = std::numeric_limits<double>::quiet_NaN();
  int arm_contact_geom[2] = {-1, -1};
  std::string arm_contact_name[2];  //!< their names (the arm's first)
  //! A bottle's axis at the end from the downward vertical [rad] (NaN for a ball), and whether it
  //! rested within ObjectSpec::upright_tol of it: it stands on its base.
  double tilt = std::numeric_limits<double>::quiet_NaN();
  bool upright = false;
  double t_end = 0;          //!< simulated time at the end [s]
  long steps = 0;
  std::vector<TracePoint> trace;  //!< every step, when asked for
};

//! Simulates throws of one arm in one scene. Holds its own copy of the model and its mjData: one
//! object per thread.
class ThrowSimulator {
 public:
  ThrowSimulator(const SimModel& model, const RobotModel& robot, StopRule stop = {});
  ~ThrowSimulator();
  ThrowSimulator(const ThrowSimulator&) = delete;
  ThrowSimulator& operator=(const ThrowSimulator&) = delete;

  //! Runs the trajectory `tr` whose planned release state is (q_r, dq_r) into the box at `target`
  //! (a bottle: `target` is its planned landing point, the base centre on the ground).
  ThrowOutcome run(const trajectory::ThrowTrajectory& tr, const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r,
                   const Eigen::Vector3d& target, const TrialSettings& trial, bool trace = false);

  SimModel& model() { return model_; }

 private:
  void attach();  //!< the ball rigidly at the TCP with its velocity (the arm's state already set)
  SimModel model_;
  mjData_* d_ = nullptr;
  Kinematics kin_;
  StopRule stop_;
};

}  // namespace throwkit::sim
