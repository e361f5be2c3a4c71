#include "throwkit/sim/trajectory_check.hpp"

#include <cmath>

#include "throwkit/core/error.hpp"
#include "throwkit/core/format.hpp"


namespace throwkit::sim {

namespace {

std::string g6(double v) { return format_printf("%.6g", v); }

void check_state(const trajectory::ThrowTrajectory& tr, double t, const JointLimits& lim, const std::string& path,
                 std::size_t k, const RobotModel& robot) {
  constexpr double kTol = 1e-6;
  const trajectory::ArmState s = tr.at(t);
  for (int i = 0; i < tr.dof(); ++i) {
    // the message is built only for a refusal: this runs for every joint at every sample
    const auto where = [&] {
      return "throw " + std::to_string(k) + ": joint " + std::to_string(i + 1) + " (" +
             robot.joint_names()[static_cast<std::size_t>(i)] + ") at t = " + g6(t) + " s";
    };
    if (s.q[i] < lim.q_min[i] - kTol || s.q[i] > lim.q_max[i] + kTol)
      throw file_error(path, where() + " is at " + g6(s.q[i]) + " rad, outside its position limits [" +
                                 g6(lim.q_min[i]) + ", " + g6(lim.q_max[i]) + "] rad");
    if (std::abs(s.dq[i]) > lim.dq_max[i] + kTol)
      throw file_error(path, where() + " moves at " + g6(s.dq[i]) + " rad/s, beyond its velocity limit " +
                                 g6(lim.dq_max[i]) + " rad/s");
  }
}

}  // namespace

void check_trajectory_for_robot(const trajectory::TrajectoryFile& file, const RobotModel& robot,
                                const std::string& path, double step) {
  const trajectory::TrajectoryMeta& m = file.meta;
  if (m.robot_sha256 != robot.urdf_sha256())
    throw file_error(path, "planned for another robot: its URDF '" + m.robot + "' has SHA-256 " +
                               m.robot_sha256.substr(0, 12) + "..., the robot given has " +
                               robot.urdf_sha256().substr(0, 12) + "... (" + robot.urdf_path() + ")");
  if (m.base != robot.base_link() || m.tip != robot.tip_link())
    throw file_error(path, "planned for the chain " + m.base + " -> " + m.tip + ", the robot given has " +
                               robot.base_link() + " -> " + robot.tip_link());
  const JointLimits& lim = robot.limits();
  for (std::size_t k = 0; k < file.records.size(); ++k) {
    const trajectory::ThrowTrajectory& tr = file.records[k].tr;
    if (tr.dof() != robot.dof())
      throw file_error(path, "throw " + std::to_string(k) + " has " + std::to_string(tr.dof()) + " joints, the robot " +
                                 std::to_string(robot.dof()));
    const long n = static_cast<long>(std::ceil(tr.t_end / step));
    for (long i = 0; i <= n; ++i) check_state(tr, std::min(static_cast<double>(i) * step, tr.t_end), lim, path, k, robot);
    check_state(tr, tr.t_release, lim, path, k, robot);
  }
}

}  // namespace throwkit::sim
