// throw-sim's physics (MuJoCo): a ball dropped from rest crosses a height at the closed-form
// time; a held ball follows the TCP exactly (KDL's FK and Jacobian, an independent path through
// the same URDF); a planned throw lands and rests in its box; the same throw at 0.9 x the release
// speed misses; the scene refuses bad values and a box on the robot base.
#include "throwkit/sim/throw_sim.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "panda_ready.hpp"

#include "throwkit/core/error.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/flip/bottle.hpp"
#include "throwkit/flip/flip_solve.hpp"
#include "throwkit/flip/flipset.hpp"
#include "throwkit/robot/kinematics.hpp"
#include "throwkit/sim/flip_targets.hpp"
#include "throwkit/sim/mjcf_scene.hpp"
#include "throwkit/sim/sim_batch.hpp"
#include "throwkit/sim/sim_model.hpp"
#include "throwkit/sim/trajectory_check.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

using namespace throwkit;
using namespace throwkit::sim;
namespace tj = throwkit::trajectory;

namespace {

const std::string kShare = THROWKIT_SHARE_DIR;

// the shipped Panda, loaded once
const RobotSetup& arm() {
  static const RobotSetup s = load_robot_with_profile(kShare + "/robots/panda.urdf", kShare + "/robots/panda.limits", "", "");
  return s;
}

Eigen::VectorXd ready() { return panda_ready_pose(); }

// The arm standing still at q for `duration`, the gripper command at t_open.
tj::ThrowTrajectory rest_at(const Eigen::VectorXd& q, double duration, double t_open) {
  tj::ThrowTrajectory tr;
  for (int i = 0; i < q.size(); ++i) tr.joints.push_back({tj::Piece{0, duration, q[i], 0, 0, 0}});
  tr.t_release = tr.t_gripper = t_open;
  tr.t_end = duration;
  return tr;
}

// Where a point mass released at (p, v) comes down through height z.
Eigen::Vector3d ballistic_crossing(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double z, double g = 9.81) {
  const double t = (v.z() + std::sqrt(v.z() * v.z() + 2 * g * (p.z() - z))) / g;
  return {p.x() + v.x() * t, p.y() + v.y() * t, z};
}

struct PlannedThrow {
  tj::ThrowTrajectory tr;
  Eigen::VectorXd q, dq;
  Eigen::Vector3d target;
};

// A throw from the ready pose (joint limits only, as throw-traj --no-cartesian-limit: 2.2 m/s, a
// 0.94 m flight); its target is where the planner's point-mass model lands it 0.3 m below the
// release height. Chosen as one whose ball leaves the opening hand at once (docs/sim.md: many
// release states make the ball rub along a finger first).
PlannedThrow planned_throw() {
  PlannedThrow p;
  p.q.resize(7);
  p.dq.resize(7);
  p.q << 0.1606, 0.1445, 0, -1.1045, 0, 2.6144, -0.2835;
  p.dq << 0.6716, -1.9533, 0, 1.6669, 0, 0.6433, 0;
  tj::PlanOptions o;
  o.time_grid = 1e-3;
  o.cartesian = false;
  const tj::Planner planner(RevoluteChain::from_kdl(arm().robot.chain()), tj::ArmLimits::from(arm().robot, arm().profile), o);
  p.tr = planner.plan(ready(), p.q, p.dq);
  Kinematics kin(arm().robot);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  kin.jacobian(p.q, J);
  const Eigen::Vector3d pos = kin.position(p.q);
  p.target = ballistic_crossing(pos, J.topRows<3>() * p.dq, pos.z() - 0.3);
  return p;
}

SceneSpec scene_for(const Eigen::Vector3d& target) {
  SceneSpec s;
  s.ground_z = default_ground_z(target.z(), s.box);
  return s;
}

}  // namespace

// A scene with its ground at z.
SceneSpec with_ground(SceneSpec s, double z) {
  s.ground_z = z;
  return s;
}

TEST(Sim, DroppedBallCrossesAtClosedFormTime) {
  // the ready pose points the hand down: opened at t = 0.05 s the ball falls out of the fingers
  Kinematics kin(arm().robot);
  const Eigen::Vector3d tcp = kin.position(ready());
  const double drop = 0.4;
  const Eigen::Vector3d target(tcp.x(), tcp.y(), tcp.z() - drop);
  const SceneSpec spec = scene_for(target);
  const SimModel model(arm().robot, spec, target);
  ThrowSimulator sim(model, arm().robot);
  std::vector<TracePoint> trace;
  const ThrowOutcome o = sim.run(rest_at(ready(), 1.0, 0.05), ready(), Eigen::VectorXd::Zero(7), target, {}, true);
  ASSERT_TRUE(o.crossed);
  // find the crossing time in the trace: the first step below the target height
  double t_cross = NAN;
  for (std::size_t i = 1; i < o.trace.size(); ++i)
    if (o.trace[i].pos.z() < target.z()) {
      const TracePoint &a = o.trace[i - 1], &b = o.trace[i];
      t_cross = a.t + (a.pos.z() - target.z()) / (a.pos.z() - b.pos.z()) * (b.t - a.t);
      break;
    }
  // closed form sqrt(2 h / g); MuJoCo's semi-implicit Euler (velocity first) at dt = 1 ms is ahead
  // of the exact parabola by dt/2 in time (z_n = z_0 - g dt^2 n (n + 1) / 2)
  const double want = o.t_open + std::sqrt(2 * drop / 9.81) - spec.timestep / 2;
  EXPECT_NEAR(t_cross, want, 2e-4);
  // straight down: the opening fingers' last contact pushes it sideways by well under a millimetre
  EXPECT_NEAR(o.land_error, 0, 1e-3);
  EXPECT_TRUE(o.in_box);
  EXPECT_TRUE(o.settled);
  EXPECT_NEAR(o.rest.z(), target.z() - spec.box.size.z() + spec.object.radius, 2e-3);  // on the floor
}

TEST(Sim, FastBallGoesThroughAThinFloorAndIsFlagged) {
  // dropped 3 m, the ball meets the floor at 7.9 m/s and sinks ~5.3 cm into MuJoCo's default soft
  // contact: a 0.02 m floor is passed (its middle at r + 1 cm), the default 0.1 m floor holds it
  Kinematics kin(arm().robot);
  const Eigen::Vector3d tcp = kin.position(ready());
  const Eigen::Vector3d target(tcp.x(), tcp.y(), tcp.z() - 3.0);
  for (double floor : {0.02, 0.1}) {
    SceneSpec spec;
    spec.box.floor = floor;
    spec.ground_z = default_ground_z(target.z(), spec.box);
    const SimModel model(arm().robot, spec, target);
    ThrowSimulator sim(model, arm().robot);
    const ThrowOutcome o = sim.run(rest_at(ready(), 2.0, 0.05), ready(), Eigen::VectorXd::Zero(7), target, {}, false);
    ASSERT_TRUE(o.crossed) << floor;
    EXPECT_NEAR(o.land_error, 0, 1e-3) << floor;
    EXPECT_EQ(o.breach, floor < 0.05) << floor;
    EXPECT_EQ(o.in_box, floor > 0.05) << floor;
    if (floor < 0.05) {
      EXPECT_LT(o.rest.z(), target.z() - spec.box.size.z() - floor) << "under the floor";
    }
  }
}

TEST(Sim, HeldBallFollowsTheTcp) {
  const PlannedThrow p = planned_throw();
  const SimModel model(arm().robot, scene_for(p.target), p.target);
  ThrowSimulator sim(model, arm().robot);
  const ThrowOutcome o = sim.run(p.tr, p.q, p.dq, p.target, {}, true);
  Kinematics kin(arm().robot);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, 7);
  int checked = 0;
  for (std::size_t i = 0; i < o.trace.size(); i += 25) {
    const TracePoint& tp = o.trace[i];
    if (!tp.held) break;
    const tj::ArmState s = p.tr.at(tp.t);
    kin.jacobian(s.q, J);
    EXPECT_LT((tp.pos - kin.position(s.q)).norm(), 1e-9) << "t = " << tp.t;
    EXPECT_LT((tp.vel - J.topRows<3>() * s.dq).norm(), 1e-9) << "t = " << tp.t;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // the hold ends at the gripper command (= the planned release here): the ball has the planned state
  EXPECT_NEAR(o.t_open, p.tr.t_release, 1e-9);
}

TEST(Sim, PlannedThrowLandsInItsBoxAndSlowerMisses) {
  const PlannedThrow p = planned_throw();
  const SimModel model(arm().robot, scene_for(p.target), p.target);
  ThrowSimulator sim(model, arm().robot);
  const ThrowOutcome o = sim.run(p.tr, p.q, p.dq, p.target, {});
  EXPECT_TRUE(o.in_box) << "rest " << o.rest.transpose() << " target " << p.target.transpose();
  EXPECT_LT(o.land_error, 0.01);
  EXPECT_LT((o.v_release - o.v_plan).norm() / o.v_plan.norm(), 0.01);
  EXPECT_GE(o.t_release, o.t_open);
  EXPECT_LT(o.t_release - o.t_open, 0.005);
  EXPECT_EQ(o.first_hit, FirstHit::box_floor);
  TrialSettings slow;
  slow.speed_scale = 0.9;
  const ThrowOutcome s = sim.run(p.tr, p.q, p.dq, p.target, slow);
  EXPECT_FALSE(s.in_box) << "rest " << s.rest.transpose();
  EXPECT_GT(s.land_error, 0.125);  // outside the 0.25 m opening
  EXPECT_NEAR(s.v_plan.norm(), o.v_plan.norm(), 1e-12);  // the plan reported is the file's
}

TEST(Sim, TrialsAreReproducibleAndIndependentOfThreads) {
  BatchOptions o;
  o.trials = 3;
  o.release_jitter = 0.01;
  o.speed_noise = 0.02;
  o.seed = 7;
  const TrialSettings a = trial_settings(o, 4, 2), b = trial_settings(o, 4, 2), c = trial_settings(o, 4, 1);
  EXPECT_EQ(a.command_shift, b.command_shift);
  EXPECT_EQ(a.speed_scale, b.speed_scale);
  EXPECT_NE(a.command_shift, c.command_shift);
  o.trials = 0;
  EXPECT_THROW(check_batch_options(o), ValueError);
}

TEST(Sim, BadScenesAreRefused) {
  SceneSpec s;
  EXPECT_NO_THROW(check_scene(s));
  const auto field_of = [](const SceneSpec& x) {
    try {
      check_scene(x);
    } catch (const ValueError& e) {
      return e.field();
    }
    return std::string("none");
  };
  SceneSpec r = s;
  r.object.radius = 0.05;  // wider than the open hand
  EXPECT_EQ(field_of(r), "object_radius");
  SceneSpec t = s;
  t.timestep = 0;
  EXPECT_EQ(field_of(t), "timestep");
  SceneSpec c = s;
  c.contact.condim = 2;
  EXPECT_EQ(field_of(c), "condim");
  SceneSpec f = s;
  f.contact.solref = {-1, 1};
  EXPECT_EQ(field_of(f), "solref");
  // a box around the base, and one reaching below the ground
  EXPECT_THROW(check_box_placement({0.1, 0, 0}, with_ground(s, -1)), ValueError);
  EXPECT_THROW(check_box_placement({1.0, 0, 0}, with_ground(s, -0.1)), ValueError);
  EXPECT_NO_THROW(check_box_placement({1.0, 0, 0}, with_ground(s, default_ground_z(0, s.box))));
}

TEST(Sim, TrajectoriesForAnotherRobotOrOutsideTheLimitsAreRefused) {
  tj::TrajectoryFile f;
  f.meta.robot_sha256 = arm().robot.urdf_sha256();
  f.meta.base = arm().robot.base_link();
  f.meta.tip = arm().robot.tip_link();
  tj::TrajectoryRecord r;
  r.tr = rest_at(ready(), 0.5, 0.1);
  f.records.push_back(r);
  EXPECT_NO_THROW(check_trajectory_for_robot(f, arm().robot, "t.tkb", 1e-3));
  const auto status_of = [&](const tj::TrajectoryFile& x) {
    try {
      check_trajectory_for_robot(x, arm().robot, "t.tkb", 1e-3);
    } catch (const Error& e) {
      return std::make_pair(static_cast<int>(e.code()), std::string(e.what()));
    }
    return std::make_pair(0, std::string());
  };
  tj::TrajectoryFile other = f;
  other.meta.robot_sha256 = std::string(64, 'a');
  EXPECT_EQ(status_of(other).first, 3);
  EXPECT_NE(status_of(other).second.find("planned for another robot"), std::string::npos);
  tj::TrajectoryFile beyond = f;
  Eigen::VectorXd q = ready();
  q[3] = 0.1;  // joint 4's upper limit is -0.0698 rad
  beyond.records[0].tr = rest_at(q, 0.5, 0.1);
  EXPECT_EQ(status_of(beyond).first, 3);
  EXPECT_NE(status_of(beyond).second.find("joint 4 (panda_joint4) at t = 0 s is at 0.1 rad, outside its position limits"),
            std::string::npos)
      << status_of(beyond).second;
  // a velocity beyond the limit between two pieces' samples
  tj::TrajectoryFile fast = f;
  fast.records[0].tr.joints[0] = {tj::Piece{0, 0.5, 0, 3.0, 0, 0}};
  EXPECT_NE(status_of(fast).second.find("beyond its velocity limit"), std::string::npos) << status_of(fast).second;
}

namespace {

// A flip from flip-solve (joint limits only, as the report simulated its flips) planned from the
// ready pose and simulated with the bottle; also the planar impact model's verdict on the planned
// touchdown (bottle_simulate + bottle_landing), an independent estimate.
struct SimulatedFlip {
  ThrowOutcome o;
  BottleOutcome model;
};

SimulatedFlip simulate_flip(const Eigen::VectorXd& q) {
  FlipOptions fo;
  fo.cart_speed_limit = fo.cart_rot_limit = false;
  FlipSolver solver(arm().robot, fo);
  const FlipSolution f = solver.solve(q);
  EXPECT_TRUE(f.feasible) << f.reason;
  tj::PlanOptions po;
  po.time_grid = 1e-3;
  po.cartesian = false;
  const tj::Planner planner(RevoluteChain::from_kdl(arm().robot.chain()), tj::ArmLimits::from(arm().robot, arm().profile), po);
  const tj::ThrowTrajectory tr = planner.plan(ready(), f.q, f.dq);
  FlipsetFile flips;
  flips.bottle = fo.bottle;
  flips.bottle_axis = fo.bottle_axis;
  flips.land_z = fo.land_z;
  flips.land_pitch = fo.land_pitch;
  flips.grip_height = fo.grip_height();
  flips.q = {f.q};
  flips.land_x = {f.land_x};
  const Eigen::Vector3d target = flip_landing_point(arm().robot, flips, 0);
  SceneSpec spec;
  spec.object = bottle_object(flips, 10 * M_PI / 180);
  spec.ground_z = fo.land_z;
  const SimModel model(arm().robot, spec, target);
  ThrowSimulator sim(model, arm().robot);
  SimulatedFlip out;
  out.o = sim.run(tr, f.q, f.dq, target, {});
  BottleSimOptions bo;
  bo.floor = fo.land_z;
  bo.dt = 1e-4;
  const BottleSimResult landed = bottle_simulate(fo.bottle, release_state(f), BottleForce{}, bo);
  out.model = bottle_landing(fo.bottle, landed.final.state).outcome;
  return out;
}

}  // namespace

// Two neighbouring flips of the report's grid: both land on their base within a few mm of the
// plan; the first stands, the second comes in faster (4.3 m/s along the ground at the top) and
// tips over its leading edge, as the planar impact model says too.
TEST(Sim, BottleFlipFromFlipSolveLandsUpright) {
  Eigen::VectorXd q(7);
  q << 0, -1.5628, 0, -2.2718, 0, 2.8825, M_PI / 4;
  const SimulatedFlip a = simulate_flip(q);
  EXPECT_TRUE(a.o.upright) << "tilt " << a.o.tilt << " rest " << a.o.rest.transpose();
  EXPECT_LT(a.o.tilt, 0.01);
  EXPECT_TRUE(a.o.settled);
  EXPECT_TRUE(a.o.crossed);
  EXPECT_LT(a.o.land_error, 0.01);
  EXPECT_NEAR(a.o.t_release, a.o.t_open, 2e-3);  // the fingers let it go at once
  EXPECT_FALSE(a.o.in_box);
  EXPECT_EQ(a.model, BottleOutcome::upright);

  q << 0, -1.5628, 0, -2.4718, 0, 3.3825, M_PI / 4;
  const SimulatedFlip b = simulate_flip(q);
  EXPECT_LT(b.o.land_error, 0.01);
  EXPECT_FALSE(b.o.upright);
  EXPECT_GT(b.o.tilt, 1.0);  // on its side
  EXPECT_EQ(b.model, BottleOutcome::toppled);
  EXPECT_FALSE(a.o.hit_arm);
  EXPECT_FALSE(b.o.hit_arm);
}

// A flip planned to land 0.2 m behind the base axis (flip-solve ignores the robot): the bottle
// comes down on the arm, which is not its release.
TEST(Sim, BottleFlyingBackOntoTheRobotHitsTheArm) {
  Eigen::VectorXd q(7);
  q << 0, 1.0372, 0, -2.8718, 0, 1.1825, M_PI / 4;
  const SimulatedFlip c = simulate_flip(q);
  EXPECT_TRUE(c.o.hit_arm);
  EXPECT_GT(c.o.t_hit_arm, c.o.t_release + kReleaseGap) << "release " << c.o.t_release << " open " << c.o.t_open;
  EXPECT_FALSE(c.o.upright);
}

TEST(Sim, BadBottlesAreRefused) {
  SceneSpec s;
  s.object.kind = ObjectKind::bottle;
  s.ground_z = 0;
  check_scene(s);
  const auto field = [](SceneSpec v) -> std::string {
    try {
      check_scene(v);
    } catch (const ValueError& e) {
      return e.field();
    }
    return "";
  };
  SceneSpec wide = s;
  wide.object.bottle.radius = 0.045;  // wider than the open gripper (0.04 per finger)
  EXPECT_EQ(field(wide), "object_radius");
  SceneSpec along = s;
  along.object.bottle_axis = Eigen::Vector3d::UnitY();  // through a finger
  EXPECT_EQ(field(along), "bottle_axis");
  SceneSpec light = s;
  light.object.bottle.m1 = 0;
  EXPECT_EQ(field(light), "bottle");
  SceneSpec tol = s;
  tol.object.upright_tol = M_PI / 2;
  EXPECT_EQ(field(tol), "upright_tol");
}
