// throw-plan's core (docs/plan.md): from a box position to a throw the arm can execute. The
// query's verified throws are tried best first; each becomes a trajectory from the start pose
// through the release state and back to rest within every joint and Cartesian limit
// (trajectory::Planner, with the hand rolled for the release), and is kept only when the arm
// keeps its clearance from the scene and from itself along the whole motion, the freed ball does
// not drift into the palm, and the ball's flight keeps its clearance from the braking arm. The
// first throw that passes (or the shortest approach among the first few, Select::duration) is
// the plan.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "throwkit/query/throw_query.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/tip_motion.hpp"
#include "throwkit/scene/motion_clearance.hpp"
#include "throwkit/scene/scene.hpp"
#include "throwkit/trajectory/release_acceleration.hpp"
#include "throwkit/trajectory/throw_trajectory.hpp"

namespace throwkit::plan {

//! ok: a throw the arm executes; unreachable: no verified throw reaches the box; infeasible:
//! throws reach it but none passed the checks; invalid: the target itself is unusable.
enum class PlanStatus { ok, unreachable, infeasible, invalid };
const char* plan_status_name(PlanStatus s);

//! Why a candidate was refused.
enum class Refusal {
  release_acceleration,  //!< no release joint acceleration meets the Cartesian limits and the release condition
  joint_limits,  //!< no trajectory within the joint limits (position, speed, stopping)
  cartesian,     //!< the tip's Cartesian limits cannot be met
  palm,          //!< the freed ball drifts into the palm
  scene,         //!< an arm shape comes within the clearance of the mount, ground, box or an obstacle
  self,          //!< two arm shapes come within the clearance of each other
  ball,          //!< the flying ball comes within the clearance of the braking arm, or meets the scene
  count_
};
constexpr int kRefusals = static_cast<int>(Refusal::count_);
const char* refusal_name(Refusal r);

//! At most this many trajectory attempts per target go to release states whose own tip
//! acceleration breaks a Cartesian limit; they come after every other candidate.
constexpr int kDeferredAttempts = 4;

//! How to choose among the candidates that pass.
enum class Select { first, duration };
const char* select_name(Select s);

//! Options of the planner.
struct ThrowPlanOptions {
  int max_candidates = 32;  //!< trajectory attempts per target, in the query's order (it gives 4x as many)
  Select select = Select::first;
  int keep = 4;              //!< Select::duration: the shortest approach among the first `keep` passing
  double ball_radius = scene::kDefaultBallRadius;  //!< [m]
  double gravity = 9.81;     //!< the BRT's [m/s^2]
  double ball_clear_within = 0.2;  //!< the freed ball must clear the hand within this [s]
  bool scene_checks = true;  //!< false: no clearance checks (scene, self, ball), for measuring what they cost
  //! The release joint acceleration (docs/plan.md): off = q̈_r = 0; condition = the q̈_r that
  //! makes the hand fall back from the ball (u · a <= 0); full = also the q̈_r that brings a
  //! release state's own tip acceleration within the Cartesian limits (those candidates are
  //! tried last, at most kDeferredAttempts). Without full, a release state whose own tip
  //! acceleration J̇ q̇ breaks a Cartesian limit is refused before planning.
  enum class ReleaseAccel { off, condition, full } release_accel = ReleaseAccel::condition;
};

const char* release_accel_name(ThrowPlanOptions::ReleaseAccel m);

//! The planned throw of a target.
struct PlannedThrow {
  query::QueryThrow release;       //!< the query's throw (q as the query gave it)
  int rank = 0;                    //!< its 0-based rank in the query's order
  Eigen::VectorXd q_r, dq_r, ddq_r;  //!< the release state planned to (last joint rolled) [rad, /s, /s^2]
  trajectory::ThrowTrajectory tr;
  double min_clearance = 0;        //!< smallest gap of the arm to the scene or itself [m]
  double ball_clearance = 0;       //!< smallest gap of the flying ball to the arm once clear [m]
};

//! The answer for one target.
struct TargetPlan {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  PlanStatus status = PlanStatus::unreachable;
  std::string reason;       //!< why not ok (no commas or quotes)
  int n_tried = 0;          //!< trajectory attempts
  int rank = -1;            //!< the chosen candidate's 0-based rank in the query's order
  int n_throws = 0;         //!< verified throws the query returned
  std::array<int, kRefusals> refused{};
  std::vector<PlannedThrow> planned;  //!< the plan (one entry when ok)
};

//! A reason as it goes into a row: commas become ';', quotes and line breaks spaces.
std::string cell_text(std::string s);

//! The arm's clearance along a whole planned trajectory (the held ball until the release): empty
//! when it holds, else why not ("panda_link4#0 within 0.02 m of pedestal at t = 1.2 s"); *self
//! tells whether the two bodies are both the arm's, *min_gap gets the smallest gap at a node.
std::string scene_violation(const trajectory::ThrowTrajectory& tr, const scene::ClearanceChecker& checker,
                            const std::vector<scene::Aabb>& world, bool* self = nullptr, double* min_gap = nullptr);

//! One planner per worker thread (it owns a query session). `query`, `planner`, `chain`,
//! `checker` and `scene` must outlive it.
class ThrowPlanner {
 public:
  ThrowPlanner(query::ThrowQuery& query, const trajectory::Planner& planner, const RevoluteChain& chain,
               const scene::ClearanceChecker& checker, const scene::Scene& scene, double ground_z,
               Eigen::VectorXd start, ThrowPlanOptions options);
  TargetPlan plan(const Eigen::Vector3d& target);

 private:
  query::ThrowQuery& query_;
  const trajectory::Planner& planner_;
  const RevoluteChain& chain_;
  TipMotionModel tip_;
  const scene::ClearanceChecker& checker_;
  const scene::Scene& scene_;
  double ground_z_;
  Eigen::VectorXd start_;
  ThrowPlanOptions opt_;
};


}  // namespace throwkit::plan
