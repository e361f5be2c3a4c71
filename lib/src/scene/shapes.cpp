// Capsule and box distances. The segment-segment distance is the classic clamped closed form
// (closest points of the two infinite lines, clamped to the segments and re-projected); the
// segment-box distance has no short closed form, but the distance from a point moving along a
// segment to a convex set is a convex function of the segment parameter, so a golden-section
// search finds its minimum.
#include "throwkit/scene/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace throwkit::scene {

double point_box_distance(const Eigen::Vector3d& p, const Aabb& box) {
  const Eigen::Vector3d d = (box.lo - p).cwiseMax(p - box.hi).cwiseMax(0.0);
  return d.norm();
}

double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                const Eigen::Vector3d& q1) {
  const Eigen::Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), b = u.dot(v), c = v.squaredNorm(), d = u.dot(w), e = v.dot(w);
  constexpr double kTiny = 1e-18;
  double s = 0, t = 0;
  if (a <= kTiny && c <= kTiny) return w.norm();
  if (a <= kTiny) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c <= kTiny) {
    s = std::clamp(-d / a, 0.0, 1.0);
  } else {
    const double den = a * c - b * b;
    s = den > kTiny * a * c ? std::clamp((b * e - c * d) / den, 0.0, 1.0) : 0.0;
    t = (b * s + e) / c;
    if (t < 0) {
      t = 0;
      s = std::clamp(-d / a, 0.0, 1.0);
    } else if (t > 1) {
      t = 1;
      s = std::clamp((b - d) / a, 0.0, 1.0);
    }
  }
  return (w + s * u - t * v).norm();
}

double segment_box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Aabb& box) {
  const Eigen::Vector3d u = b - a;
  const auto f = [&](double s) { return point_box_distance(a + s * u, box); };
  const double len = u.norm();
  if (len < 1e-12) return f(0);
  // golden-section search on [0, 1] down to 1e-9 m along the segment; a zero ends it at once
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0, hi = 1;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  double best = std::min({f(0), f(1), f1, f2});
  while ((hi - lo) * len > 1e-9 && best > 0) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
      best = std::min(best, f1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
      best = std::min(best, f2);
    }
  }
  return best;
}

double gap(const Capsule& c, const Capsule& d) { return segment_segment_distance(c.a, c.b, d.a, d.b) - c.r - d.r; }

double gap(const Capsule& c, const Aabb& box, double enough) {
  const Eigen::Vector3d mid = 0.5 * (c.a + c.b);
  const double bound = point_box_distance(mid, box) - 0.5 * (c.b - c.a).norm() - c.r;
  if (bound > enough) return bound;
  return segment_box_distance(c.a, c.b, box) - c.r;
}

}  // namespace throwkit::scene
