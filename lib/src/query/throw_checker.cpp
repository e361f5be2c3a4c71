#include "throwkit/query/throw_checker.hpp"

#include <cmath>

#include "throwkit/core/format.hpp"
#include "throwkit/core/limit_slack.hpp"

namespace throwkit::query {

ThrowChecker::ThrowChecker(const RobotModel& robot, const ThrowLimits& limits, const flight::Model& flight)
    : kin_(robot), limits_(limits), flight_(flight) {}

double ThrowChecker::landing_error(const Throw& t, const Eigen::Vector3d& target, std::string* why) {
  auto fail = [&](const std::string& what) {
    if (why && why->empty()) *why = what;
  };
  if (why) why->clear();
  const int n = kin_.dof();
  for (int i = 0; i < n; ++i) {
    if (!(t.q(i) >= limits_.q_min(i) - 1e-12 && t.q(i) <= limits_.q_max(i) + 1e-12))
      fail("joint " + std::to_string(i + 1) + " position " + format_double(t.q(i)) + " rad outside its limits");
    if (!within_limit(t.dq(i), limits_.dq_max(i)))
      fail("joint " + std::to_string(i + 1) + " speed " + format_double(t.dq(i)) + " rad/s above its limit");
  }
  if (limits_.ddq_max.size() == n)
    for (int i = 0; i < n; ++i) {
      const double room = std::min(t.q(i) - limits_.q_min(i), limits_.q_max(i) - t.q(i));
      if (!(t.dq(i) * t.dq(i) <= 2 * limits_.ddq_max(i) * std::max(0.0, room) * (1 + kLimitRelSlack) + 1e-18))
        fail("joint " + std::to_string(i + 1) + " at " + format_double(t.dq(i)) + " rad/s cannot stop within its limits");
    }
  Eigen::Isometry3d pose;
  Eigen::Matrix<double, 6, 1> twist;
  kin_.pose_and_twist(t.q, t.dq, pose, twist);
  const Eigen::Vector3d p = pose.translation();
  const Eigen::Vector3d v = twist.head<3>();
  const Eigen::Vector3d w = twist.tail<3>();
  if (!within_limit(v.norm(), limits_.speed_cap)) fail("tip speed " + format_double(v.norm()) + " m/s above the cap");
  if (!within_limit(w.norm(), limits_.rotation_cap))
    fail("tip rotation rate " + format_double(w.norm()) + " rad/s above the cap");
  if ((pose.linear().transpose() * v).z() < -1e-9 * v.norm()) fail("velocity points into the palm");

  const double vh = std::hypot(v.x(), v.y());
  flight::State x;
  x << 0.0, p.z() - target.z(), vh, v.z();
  const flight::Landing l = flight::fly_to_ground(flight_, x, 60.0);
  if (!l.landed || !(vh > 0)) {
    fail("never comes down to the box height");
    return INFINITY;
  }
  const Eigen::Vector3d land(p.x() + l.state[0] * v.x() / vh, p.y() + l.state[0] * v.y() / vh, target.z() + l.state[1]);
  return (land - target).norm();
}

}  // namespace throwkit::query
