// Clearance along a motion between proved nodes (the bound is in the header).
#include "throwkit/scene/motion_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "throwkit/core/format.hpp"
#include "throwkit/core/value_error.hpp"

namespace throwkit::scene {

namespace {

// Below this step the proof gives up (a gap that shrinks to the clearance and stays there).
constexpr double kMinStep = 1e-6;
// Boxes farther than this beyond the clearance are bounded, not measured exactly.
constexpr double kExactWithin = 0.1;

// Where a check stands: the closest pair at instant t.
void note(ClearanceResult& r, double t, const std::string& a, const std::string& b, bool self, double gap) {
  r.t = t;
  r.a = a;
  r.b = b;
  r.self = self;
  r.min_gap = gap;
}

}  // namespace

double step_within(double slack, double A, double B) {
  if (!(slack > 0)) return 0;
  if (B <= 0) return A > 0 ? slack / A : std::numeric_limits<double>::infinity();
  return 2 * slack / (A + std::sqrt(A * A + 4 * B * slack));
}

ClearanceChecker::ClearanceChecker(const ArmShapes& shapes, Eigen::VectorXd ddq_max, double clearance)
    : shapes_(shapes), ddq_max_(std::move(ddq_max)), clearance_(clearance) {}

ClearanceChecker ClearanceChecker::for_arm(const RobotModel& robot, double link_radius, double ball_radius,
                                           const std::vector<NamedCapsule>& given, const Eigen::VectorXd& reference,
                                           double clearance, Eigen::VectorXd ddq_max) {
  ArmShapes shapes = ArmShapes::from_robot(robot, link_radius, ball_radius, given);
  shapes.set_reference(reference, clearance);
  return ClearanceChecker(shapes, std::move(ddq_max), clearance);
}

void require_clear_start(const ClearanceChecker& checker, const Eigen::VectorXd& start, const std::vector<Aabb>& world) {
  const ClearanceResult r = checker.check_pose(start.data(), world);
  if (!r.ok)
    throw ValueError("start_clearance", "the start pose puts " + r.a + " within " + format_double(checker.clearance()) +
                                            " m of " + r.b);
}

void ClearanceChecker::speed_bound(const double* dq, double& A, double& B) const {
  A = B = 0;
  const Eigen::VectorXd& reach = shapes_.reach();
  for (int i = 0; i < reach.size(); ++i) {
    A += reach(i) * std::abs(dq[i]);
    B += reach(i) * ddq_max_(i);
  }
}

ClearanceResult ClearanceChecker::check_arm(const MotionFn& motion, double t0, double t1,
                                            const std::vector<Aabb>& world, double t_release) const {
  const int n = shapes_.dof();
  std::vector<double> q(static_cast<size_t>(n)), dq(static_cast<size_t>(n));
  std::vector<Capsule> caps;
  const std::vector<ArmShape>& shapes = shapes_.shapes();
  ClearanceResult res;
  const double c = clearance_;
  for (double t = t0;;) {
    motion(t, q.data(), dq.data());
    shapes_.place(q.data(), caps);
    ++res.nodes;
    // the slack in distance before the bound could reach the clearance, and the closest pair
    double slack = std::numeric_limits<double>::infinity();
    double node_min = std::numeric_limits<double>::infinity();
    std::string a, b;
    bool self = false;
    for (size_t i = 0; i < shapes.size(); ++i) {
      if (shapes[i].ball && t >= t_release) continue;
      for (const Aabb& w : world) {
        if (w.mount && shapes_.on_mount(static_cast<int>(i))) continue;
        const double g = gap(caps[i], w, c + kExactWithin);
        if (g < node_min) {
          node_min = g;
          a = shapes[i].name;
          b = w.name;
          self = false;
        }
        slack = std::min(slack, g - c);
      }
    }
    for (const auto& [i, j] : shapes_.self_pairs()) {
      const double g = gap(caps[static_cast<size_t>(i)], caps[static_cast<size_t>(j)]);
      if (g < node_min) {
        node_min = g;
        a = shapes[static_cast<size_t>(i)].name;
        b = shapes[static_cast<size_t>(j)].name;
        self = true;
      }
      slack = std::min(slack, (g - c) / 2);  // both shapes move
    }
    if (node_min < res.min_gap || slack < 0) note(res, t, a, b, self, node_min);
    if (slack < 0) {
      res.ok = false;
      return res;
    }
    if (t >= t1) return res;
    double A, B;
    speed_bound(dq.data(), A, B);
    const double h = step_within(slack, A, B);
    if (h < kMinStep || res.nodes >= max_nodes_) {
      res.ok = false;
      res.unproved = true;
      note(res, t, a, b, res.self, res.min_gap);
      return res;
    }
    t = std::min(t + h, t1);
  }
}

ClearanceResult ClearanceChecker::check_pose(const double* q, const std::vector<Aabb>& world) const {
  const int n = shapes_.dof();
  // at rest the bound never moves a shape: one node proves it (t_release 0: the ball left out)
  return check_arm([&](double, double* qq, double* v) {
    for (int i = 0; i < n; ++i) {
      qq[i] = q[i];
      v[i] = 0;
    }
  }, 0, 0, world, 0);
}

ClearanceResult ClearanceChecker::check_ball(const MotionFn& motion, double t_release, double t_land,
                                             const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, double gravity,
                                             double r, double clear_within, const std::vector<Aabb>& world) const {
  const int n = shapes_.dof();
  std::vector<double> q(static_cast<size_t>(n)), dq(static_cast<size_t>(n));
  std::vector<Capsule> caps;
  const std::vector<ArmShape>& shapes = shapes_.shapes();
  const double c = clearance_;
  ClearanceResult res;
  std::vector<char> near(shapes.size(), 0);
  bool cleared = false;
  for (double t = t_release;;) {
    const double s = t - t_release;
    Capsule ball;
    ball.a = ball.b = p0 + v0 * s - 0.5 * gravity * s * s * Eigen::Vector3d::UnitZ();
    ball.r = r;
    motion(t, q.data(), dq.data());
    shapes_.place(q.data(), caps);
    ++res.nodes;
    double slack = std::numeric_limits<double>::infinity(), near_min = std::numeric_limits<double>::infinity();
    double node_min = std::numeric_limits<double>::infinity();
    std::string a;
    for (size_t i = 0; i < shapes.size(); ++i) {
      if (shapes[i].ball) continue;
      const double g = gap(caps[i], ball);
      if (res.nodes == 1 && g < c) near[i] = 1;
      if (near[i] && !cleared) {
        near_min = std::min(near_min, g);
        continue;
      }
      if (g < node_min) {
        node_min = g;
        a = shapes[i].name;
      }
      slack = std::min(slack, g - c);
    }
    // the world: the ball may not touch it (no clearance: the BRT's flight is exact)
    for (const Aabb& w : world) {
      const double g = gap(ball, w, kExactWithin);
      if (g < node_min) {
        node_min = g;
        a = w.name;
      }
      slack = std::min(slack, g);
    }
    if (!cleared && near_min >= c) cleared = true;
    if (node_min < res.min_gap) note(res, t, a, "ball", false, node_min);
    if (slack < 0 || (!cleared && s > clear_within)) {
      res.ok = false;
      note(res, t, slack < 0 ? a : "the hand", "ball", false, slack < 0 ? res.min_gap : near_min);
      return res;
    }
    if (t >= t_land) return res;
    double A, B;
    speed_bound(dq.data(), A, B);
    // the ball's own speed over the step: |v0 - g s e_z| + g h
    A += (v0 - gravity * s * Eigen::Vector3d::UnitZ()).norm();
    B += gravity;
    double h = step_within(slack, A, B);
    if (!cleared) h = std::min(h, 1e-3);  // the near shapes are watched at 1 ms until the ball is clear
    if (h < kMinStep || res.nodes >= max_nodes_) {
      res.ok = false;
      res.unproved = true;
      note(res, t, a, "ball", false, res.min_gap);
      return res;
    }
    t = std::min(t + h, t_land);
  }
}

}  // namespace throwkit::scene
