// Test helper: the shipped Panda's ready pose, the start of every planned test throw.
#pragma once

#include <cmath>

#include <Eigen/Core>

inline Eigen::VectorXd panda_ready_pose() {
  Eigen::VectorXd q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}
