#include "throwkit/robot/ready_pose.hpp"

#include <cmath>

namespace throwkit {

Eigen::VectorXd ready_pose(const RobotModel& robot) {
  const JointLimits& l = robot.limits();
  if (robot.dof() == 7) {
    Eigen::VectorXd q(7);
    q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
    if ((q.array() >= l.q_min.array()).all() && (q.array() <= l.q_max.array()).all()) return q;
  }
  return 0.5 * (l.q_min + l.q_max);
}

}  // namespace throwkit
