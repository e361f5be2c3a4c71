// Release acceleration: a projection of the tip's acceleration onto the allowed set, then the
// least joint acceleration that produces it (an active-set minimum-norm solve over the joints).
#include "throwkit/trajectory/release_acceleration.hpp"

#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "throwkit/core/format.hpp"

namespace throwkit::trajectory {

namespace {

std::string g3(double v) { return format_printf("%.3g", v); }

// The point of {|x| <= r} nearest to p.
Eigen::Vector3d into_ball(const Eigen::Vector3d& p, double r) {
  const double n = p.norm();
  return n <= r ? p : Eigen::Vector3d(p * (r / n));
}

// The point of {|x| <= r, u . x <= 0} nearest to p (u a unit vector).
Eigen::Vector3d into_ball_behind(const Eigen::Vector3d& p, double r, const Eigen::Vector3d& u) {
  const double along = u.dot(p);
  const Eigen::Vector3d half = along > 0 ? Eigen::Vector3d(p - along * u) : p;  // onto the half-space
  if (half.norm() <= r) return half;
  const Eigen::Vector3d ball = into_ball(p, r);
  if (u.dot(ball) <= 0) return ball;
  return into_ball(half, r);  // onto the circle where the sphere meets the plane
}

// The smallest |y| with M y = b, lo <= y <= hi (active set: the worst bound breaker is fixed at
// its bound and the rest solved again); the least-squares residual remains when no y exists.
Eigen::VectorXd min_norm_within(const Eigen::MatrixXd& M, const Eigen::VectorXd& b, const Eigen::VectorXd& lo,
                                const Eigen::VectorXd& hi) {
  const int n = static_cast<int>(M.cols());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  std::vector<bool> fixed(static_cast<size_t>(n), false);
  for (int round = 0; round <= n; ++round) {
    Eigen::VectorXd rhs = b;
    Eigen::MatrixXd Mf = M;
    for (int i = 0; i < n; ++i)
      if (fixed[static_cast<size_t>(i)]) {
        rhs -= M.col(i) * y[i];
        Mf.col(i).setZero();
      }
    // y_free = Mf^T (Mf Mf^T + eps I)^-1 rhs; the tiny damping keeps a rank-deficient Mf solvable
    Eigen::MatrixXd G = Mf * Mf.transpose();
    G.diagonal().array() += 1e-12 * (1 + G.diagonal().maxCoeff());
    const Eigen::VectorXd yf = Mf.transpose() * G.ldlt().solve(rhs);
    int worst = -1;
    double worst_by = 0;
    for (int i = 0; i < n; ++i) {
      if (fixed[static_cast<size_t>(i)]) continue;
      y[i] = yf[i];
      const double by = std::max(y[i] - hi[i], lo[i] - y[i]);
      if (by > worst_by) worst_by = by, worst = i;
    }
    if (worst < 0) break;
    y[worst] = std::min(hi[worst], std::max(lo[worst], y[worst]));
    fixed[static_cast<size_t>(worst)] = true;
  }
  return y;
}

}  // namespace

ReleaseAcceleration choose_release_acceleration(const TipMotionModel& tip, const ArmLimits& L,
                                                const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                                bool release_condition) {
  const int n = static_cast<int>(q.size());
  ReleaseAcceleration out;
  out.ddq = Eigen::VectorXd::Zero(n);
  TipJacobian J(6, n);
  const TipMotion m0 = tip.at(q.data(), dq.data(), out.ddq.data(), nullptr, &J);
  const double speed = m0.v.norm();
  const Eigen::Vector3d u = speed > 0 ? Eigen::Vector3d(m0.v / speed) : Eigen::Vector3d::Zero();
  const auto fits = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& dw, double share) {
    return a.norm() <= share * L.cart_a && dw.norm() <= share * L.rot_a &&
           (!release_condition || u.dot(a) <= 1e-9 * (1 + a.norm()));
  };
  out.a = m0.a, out.dw = m0.dw, out.along = u.dot(m0.a);
  out.a_own = m0.a.norm(), out.dw_own = m0.dw.norm();
  if (fits(m0.a, m0.dw, 1)) return out;  // q̈ = 0 already holds: today's release
  out.limits_fix = m0.a.norm() > L.cart_a || m0.dw.norm() > L.rot_a;

  // joint accelerations in units of their limits: y = ddq / ddq_max
  Eigen::VectorXd lo(n), hi(n);
  for (int i = 0; i < n; ++i) {
    lo[i] = -kReleaseJointShare, hi[i] = kReleaseJointShare;
    if (dq[i] >= 0.95 * L.dq_max[i]) hi[i] = 0;  // already near its speed limit: no further
    if (dq[i] <= -0.95 * L.dq_max[i]) lo[i] = 0;
  }
  const Eigen::MatrixXd Js = J * L.ddq_max.asDiagonal();
  for (const double share : {kReleaseCartShare, kReleaseCartShareMax})
    for (const bool rotation : {false, true}) {
      const Eigen::Vector3d a_goal = release_condition && speed > 0
                                         ? into_ball_behind(m0.a, share * L.cart_a, u)
                                         : into_ball(m0.a, share * L.cart_a);
      const Eigen::Vector3d dw_goal = into_ball(m0.dw, share * L.rot_a);
      // the translation alone first (the rotation follows as it may), then both
      const int rows = rotation ? 6 : 3;
      Eigen::VectorXd b(rows);
      b.head<3>() = a_goal - m0.a;
      if (rotation) b.tail<3>() = dw_goal - m0.dw;
      const Eigen::VectorXd y = min_norm_within(Js.topRows(rows), b, lo, hi);
      const Eigen::VectorXd ddq = L.ddq_max.cwiseProduct(y);
      const TipMotion m = tip.twist_rate(q.data(), dq.data(), ddq.data());
      if (fits(m.a, m.dw, 1)) {
        out.ddq = ddq;
        out.a = m.a, out.dw = m.dw, out.along = u.dot(m.a);
        return out;
      }
    }
  const bool lin = m0.a.norm() > L.cart_a;
  const bool rot = m0.dw.norm() > L.rot_a;
  out.failure = std::string("no release joint acceleration within ") + g3(100 * kReleaseJointShare) +
                " % of the joint limits brings the tip's " +
                (lin ? "acceleration " + g3(m0.a.norm()) + " m/s^2 under its limit " + g3(L.cart_a)
                 : rot ? "rotational acceleration " + g3(m0.dw.norm()) + " rad/s^2 under its limit " + g3(L.rot_a)
                       : "acceleration along the release direction " + g3(out.along) + " m/s^2 to <= 0");
  return out;
}

}  // namespace throwkit::trajectory
