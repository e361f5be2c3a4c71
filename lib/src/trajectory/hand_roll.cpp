#include "throwkit/trajectory/hand_roll.hpp"

#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/robot/hand_symmetry.hpp"

namespace throwkit::trajectory {

namespace {
constexpr double kRollStep = 1e-3;    // [s] drift sampled at the controller's rate

}  // namespace

std::optional<double> release_roll(const RevoluteChain& chain, const ThrowTrajectory& tr, const Eigen::VectorXd& q_r,
                                   const Eigen::VectorXd& dq_r, double gravity, Eigen::Vector3d* drift_tip) {
  const int n = chain.dof();
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, n);
  Rigid tip;
  chain.jacobian(q_r.data(), tip, J);
  if (J.block<3, 1>(0, n - 1).norm() > 1e-12) return std::nullopt;  // the last joint moves the tip
  const double dot = J.block<3, 1>(3, n - 1).dot(tip.R.col(2));
  if (std::fabs(dot) < kHandAxisAlignDot) return std::nullopt;
  const Eigen::Vector3d p0 = tip.t, v0 = J.topRows<3>() * dq_r;
  const Eigen::Vector3d g(0, 0, -gravity);
  for (double s = kRollStep; s <= kRollHorizon + 1e-12; s += kRollStep) {
    const ArmState st = tr.at(tr.t_release + s);
    const Rigid hand = chain.pose(st.q.data());
    const Eigen::Vector3d drift = p0 + v0 * s + 0.5 * g * s * s - hand.t;
    if (drift.norm() < kRollClearance) continue;
    const Eigen::Vector3d d = hand.R.transpose() * drift;  // in the tip frame at that instant
    if (drift_tip) *drift_tip = d;
    if (std::hypot(d.x(), d.y()) < 1e-12) return 0.0;      // straight out of the fingertips
    return turn_to_hand_x(d.x(), d.y(), dot);
  }
  return std::nullopt;
}

std::optional<double> roll_within(double q_last, double delta, double lo, double hi) {
  std::optional<double> best;
  for (double c : {delta, delta - M_PI, delta + M_PI}) {
    const double q = q_last + c;
    if (q < lo || q > hi) continue;
    if (!best || std::fabs(c) < std::fabs(*best)) best = c;
  }
  return best;
}

RolledPlan plan_rolled(const Planner& planner, const RevoluteChain& chain, const Eigen::VectorXd& start,
                       const Eigen::VectorXd& q_r, const Eigen::VectorXd& dq_r, double gravity,
                       const Eigen::VectorXd& ddq_r) {
  RolledPlan out;
  const Eigen::VectorXd ddq = ddq_r.size() == 0 ? Eigen::VectorXd::Zero(dq_r.size()) : ddq_r;
  out.tr = planner.plan(start, q_r, dq_r, ddq);
  out.q_r = q_r;
  const std::optional<double> d = release_roll(chain, out.tr, q_r, dq_r, gravity, &out.drift_tip);
  if (!d) {
    out.roll = Roll::not_applicable;
    return out;
  }
  const int last = static_cast<int>(q_r.size()) - 1;
  const ArmLimits& lim = planner.limits();
  const std::optional<double> c = roll_within(q_r(last), *d, lim.q_min(last), lim.q_max(last));
  if (!c) {
    out.roll = Roll::out_of_limits;
    return out;
  }
  if (std::fabs(*c) <= 1e-9) return out;  // Roll::kept: the hand already faces the drift
  Eigen::VectorXd q = q_r;
  q(last) += *c;
  try {
    out.tr = planner.plan(start, q, dq_r, ddq, out.tr.scale_brake);  // turning the hand leaves the braking as it was
  } catch (const Error&) {
    out.roll = Roll::replan_failed;
    return out;
  }
  out.q_r = q;
  out.turn = *c;
  out.roll = Roll::turned;
  return out;
}

}  // namespace throwkit::trajectory
