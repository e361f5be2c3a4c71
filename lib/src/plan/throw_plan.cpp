// throw-plan's core: candidates to an executable throw (the order of checks is cheapest first).
#include "throwkit/plan/throw_plan.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"
#include "throwkit/io/row_writer.hpp"
#include "throwkit/robot/tip_motion.hpp"
#include "throwkit/trajectory/hand_roll.hpp"

namespace throwkit::plan {

namespace {

std::string g3(double v) { return format_printf("%.3g", v); }

// The trajectory planner says no in words; the words name the limit.
Refusal classify(const std::string& why) {
  return why.find("Cartesian") != std::string::npos || why.find("tip's") != std::string::npos ? Refusal::cartesian
                                                                                                : Refusal::joint_limits;
}

scene::MotionFn motion_of(const trajectory::ThrowTrajectory& tr) {
  auto cursor = std::make_shared<std::vector<std::size_t>>(static_cast<size_t>(tr.dof()), 0);
  auto ddq = std::make_shared<std::vector<double>>(static_cast<size_t>(tr.dof()));
  return [&tr, cursor, ddq](double t, double* q, double* dq) {
    // the cursor is only a speed-up for increasing t: restart it for an earlier instant
    tr.state(t, cursor->data(), q, dq, ddq->data());
  };
}

}  // namespace

std::string scene_violation(const trajectory::ThrowTrajectory& tr, const scene::ClearanceChecker& checker,
                            const std::vector<scene::Aabb>& world, bool* self, double* min_gap) {
  const scene::ClearanceResult arm = checker.check_arm(motion_of(tr), 0, tr.t_end, world, tr.t_release);
  if (self) *self = arm.self;
  if (min_gap) *min_gap = arm.min_gap;
  if (arm.ok) return "";
  return arm.a + " within " + g3(checker.clearance()) + " m of " + arm.b + " at t = " + g3(arm.t) + " s" +
         (arm.unproved ? " (not proved clear)" : "");
}

std::string cell_text(std::string s) { return comma_free(std::move(s)); }

const char* plan_status_name(PlanStatus s) {
  switch (s) {
    case PlanStatus::ok: return "ok";
    case PlanStatus::unreachable: return "unreachable";
    case PlanStatus::infeasible: return "infeasible";
    case PlanStatus::invalid: return "invalid";
  }
  return "?";
}

const char* refusal_name(Refusal r) {
  switch (r) {
    case Refusal::release_acceleration: return "release_acceleration";
    case Refusal::joint_limits: return "joint_limits";
    case Refusal::cartesian: return "cartesian";
    case Refusal::palm: return "palm";
    case Refusal::scene: return "scene";
    case Refusal::self: return "self";
    case Refusal::ball: return "ball";
    case Refusal::count_: break;
  }
  return "?";
}

const char* release_accel_name(ThrowPlanOptions::ReleaseAccel m) {
  using RA = ThrowPlanOptions::ReleaseAccel;
  return m == RA::off ? "off" : m == RA::condition ? "condition" : "full";
}

const char* select_name(Select s) { return s == Select::duration ? "duration" : "first"; }

ThrowPlanner::ThrowPlanner(query::ThrowQuery& query, const trajectory::Planner& planner, const RevoluteChain& chain,
                           const scene::ClearanceChecker& checker, const scene::Scene& scene, double ground_z,
                           Eigen::VectorXd start, ThrowPlanOptions options)
    : query_(query),
      planner_(planner),
      chain_(chain),
      tip_(chain),
      checker_(checker),
      scene_(scene),
      ground_z_(ground_z),
      start_(std::move(start)),
      opt_(options) {}

TargetPlan ThrowPlanner::plan(const Eigen::Vector3d& target) {
  TargetPlan out;
  out.target = target;
  if (!target.allFinite() || target.cwiseAbs().maxCoeff() > 1000) {
    out.status = PlanStatus::invalid;
    out.reason = "target is not a finite position within 1 km";
    return out;
  }
  try {
    scene::check_box_placement(target, scene_, ground_z_);
  } catch (const ValueError& e) {
    out.status = PlanStatus::invalid;
    out.reason = cell_text(e.what());
    return out;
  }
  const query::TargetResult r = query_.plan(target);
  if (r.status != query::Status::ok) {
    out.status = r.status == query::Status::invalid ? PlanStatus::invalid : PlanStatus::unreachable;
    out.reason = cell_text(r.reason.empty() ? "no verified throw reaches the box" : r.reason);
    return out;
  }
  out.n_throws = static_cast<int>(r.throws.size());
  const std::vector<scene::Aabb> world = scene::world_for(scene_, target, ground_z_);
  // what the flying ball must miss: all but the box it flies into
  std::vector<scene::Aabb> in_flight = scene::mount_and_ground(scene_, ground_z_);
  in_flight.insert(in_flight.end(), scene_.obstacles.begin(), scene_.obstacles.end());
  std::array<std::string, kRefusals> example;
  const auto refuse = [&](Refusal why, const std::string& text) {
    ++out.refused[static_cast<size_t>(why)];
    if (example[static_cast<size_t>(why)].empty()) example[static_cast<size_t>(why)] = text;
  };
  const auto enough = [&] {
    return static_cast<int>(out.planned.size()) >= (opt_.select == Select::first ? 1 : opt_.keep);
  };
  // One trajectory attempt: plan, then the palm, scene, self and ball checks; a pass is kept.
  const auto attempt = [&](size_t k, const Eigen::VectorXd& ddq_r) {
    const query::QueryThrow& thr = r.throws[k];
    ++out.n_tried;
    PlannedThrow p;
    p.release = thr;
    p.rank = static_cast<int>(k);
    trajectory::RolledPlan rolled;
    try {
      rolled = trajectory::plan_rolled(planner_, chain_, start_, thr.q, thr.dq, opt_.gravity, ddq_r);
    } catch (const Error& e) {
      if (e.code() != Exit::no_solution) throw;
      refuse(classify(e.what()), e.what());
      return;
    }
    if (rolled.drift_tip.z() < 0) {  // NaN (no drift found) compares false
      refuse(Refusal::palm, "the freed ball drifts into the palm");
      return;
    }
    p.tr = std::move(rolled.tr);
    p.q_r = rolled.q_r;
    p.dq_r = thr.dq;
    p.ddq_r = ddq_r;
    if (opt_.scene_checks) {
      bool self = false;
      const std::string blocked = scene_violation(p.tr, checker_, world, &self, &p.min_clearance);
      if (!blocked.empty()) {
        refuse(self ? Refusal::self : Refusal::scene, blocked);
        return;
      }
      const scene::ClearanceResult ball =
          checker_.check_ball(motion_of(p.tr), p.tr.t_release, p.tr.t_release + thr.flight_time, thr.release,
                              thr.velocity, opt_.gravity, opt_.ball_radius, opt_.ball_clear_within, in_flight);
      if (!ball.ok) {
        refuse(Refusal::ball, "the flying ball meets " + ball.a + " (the arm's clearance or the scene) at t = " +
                                  g3(ball.t) + " s" + (ball.unproved ? " (not proved clear)" : ""));
        return;
      }
      p.ball_clearance = ball.min_gap;
    }
    out.planned.push_back(std::move(p));
  };
  // Release states whose own tip acceleration J̇ q̇ breaks a Cartesian limit rarely get a
  // trajectory even with a release acceleration (the joints' approach cannot hold the tip's
  // acceleration near the release, docs/plan.md): they are tried after the others, at most
  // kDeferredAttempts of them.
  std::vector<std::pair<size_t, Eigen::VectorXd>> deferred;
  using RA = ThrowPlanOptions::ReleaseAccel;
  for (size_t k = 0; k < r.throws.size() && out.n_tried < opt_.max_candidates && !enough(); ++k) {
    const query::QueryThrow& thr = r.throws[k];
    // a release velocity into the palm (against the fingers' direction, the tip's z axis): the
    // braking hand runs into the freed ball; refused before any trajectory is planned
    if (chain_.pose(thr.q.data()).R.col(2).dot(thr.velocity) < 0) {
      refuse(Refusal::palm, "the release velocity points into the palm");
      continue;
    }
    // the release acceleration: q̈_r that brings the tip's acceleration at the release,
    // J q̈_r + J̇ q̇_r, within the Cartesian limits with the hand falling back from the ball;
    // none -> refused before planning (with q̈_r = 0 no time-scaling could change J̇ q̇_r)
    trajectory::ReleaseAcceleration ra =
        trajectory::choose_release_acceleration(tip_, planner_.limits(), thr.q, thr.dq, opt_.release_accel != RA::off);
    if (opt_.release_accel != RA::full && ra.ok() && ra.limits_fix)
      ra.failure = "the release state's own tip " +
                   (ra.a_own > planner_.limits().cart_a
                        ? "acceleration " + g3(ra.a_own) + " m/s^2 is above the limit " + g3(planner_.limits().cart_a)
                        : "rotational acceleration " + g3(ra.dw_own) + " rad/s^2 is above the limit " +
                              g3(planner_.limits().rot_a)) +
                   " (--release-accel full tries a release acceleration for it)";
    if (!ra.ok()) {
      refuse(Refusal::release_acceleration, ra.failure);
      continue;
    }
    if (ra.limits_fix)
      deferred.emplace_back(k, std::move(ra.ddq));
    else
      attempt(k, ra.ddq);
  }
  for (size_t d = 0; d < deferred.size() && static_cast<int>(d) < kDeferredAttempts &&
                     out.n_tried < opt_.max_candidates && !enough();
       ++d)
    attempt(deferred[d].first, deferred[d].second);
  if (out.planned.empty()) {
    out.status = PlanStatus::infeasible;
    int worst = 0;
    for (int i = 1; i < kRefusals; ++i)
      if (out.refused[static_cast<size_t>(i)] > out.refused[static_cast<size_t>(worst)]) worst = i;
    out.reason = cell_text(std::string(refusal_name(static_cast<Refusal>(worst))) + ": " +
                           std::to_string(out.refused[static_cast<size_t>(worst)]) + " of " +
                           std::to_string(out.n_tried) + " candidates; e.g. " + example[static_cast<size_t>(worst)]);
    return out;
  }
  if (opt_.select == Select::duration) {
    size_t best = 0;
    for (size_t i = 1; i < out.planned.size(); ++i)
      if (out.planned[i].tr.approach() < out.planned[best].tr.approach()) best = i;
    PlannedThrow chosen = std::move(out.planned[best]);
    out.planned.clear();
    out.planned.push_back(std::move(chosen));
  }
  out.rank = out.planned.front().rank;
  out.status = PlanStatus::ok;
  return out;
}

}  // namespace throwkit::plan
