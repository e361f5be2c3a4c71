// The maximum of a function of one variable inside a bracket: three points xa < xb < xc with
// f(xb) >= f(xa), f(xc). Parabolic steps (the vertex of the parabola through the three points)
// converge fast on a smooth maximum; a golden-section step of the larger side replaces the
// vertex when it is unusable or the bracket has not halved in two steps (a kink, where the
// parabola keeps landing on one side). Used by the trajectory planner's peak search and by the
// approach family's search for touching roots.
#pragma once

#include <cmath>

namespace throwkit {

//! Three points around a maximum: xa < xb < xc, fb >= fa, fb >= fc.
struct Bracket {
  double xa = 0, xb = 0, xc = 0;
  double fa = 0, fb = 0, fc = 0;
};

//! Narrows `b` around a maximum of f until it is narrower than `tol`, the three values are equal
//! (flat), `stop(fb)` holds, or after max_steps evaluations. b.xb, b.fb end at the best point
//! evaluated. A vertex that lands within tol / 2 of the middle is not trusted alone: the point
//! tol / 2 from the middle on that side is evaluated instead.
template <class F, class Stop>
void narrow_to_max(Bracket& b, F&& f, double tol, int max_steps, Stop&& stop) {
  constexpr double kGolden = 0.381966011250105;  // 2 - the golden ratio
  double width[2] = {2 * (b.xc - b.xa), 2 * (b.xc - b.xa)};  // the bracket two steps and one step ago
  for (int k = 0; k < max_steps && b.xc - b.xa > tol && !stop(b.fb); ++k) {
    if (b.fa == b.fb && b.fb == b.fc) break;  // flat: every point is a maximum
    const double p = (b.xb - b.xa) * (b.fb - b.fc), r = (b.xb - b.xc) * (b.fb - b.fa);
    const double den = 2 * (p - r);
    double x = den != 0 ? b.xb - ((b.xb - b.xa) * p - (b.xb - b.xc) * r) / den : b.xb;
    const double gap = tol / 4;
    const bool vertex = den != 0 && x > b.xa + gap && x < b.xc - gap && b.xc - b.xa <= width[0] / 2;
    const double left = b.xb - b.xa, right = b.xc - b.xb;
    const double golden = left > right ? b.xb - kGolden * left : b.xb + kGolden * right;
    if (!vertex) {
      x = golden;
    } else if (std::abs(x - b.xb) < tol / 2) {
      // the parabola says the middle is the maximum: test that tol / 2 away on the vertex's side
      // (the other side when that one is too close to the bracket's end), which either closes the
      // bracket to about tol or finds higher ground (a kink the parabola cannot see)
      const double dir = x >= b.xb ? 1 : -1, room = dir > 0 ? right : left, other = dir > 0 ? left : right;
      x = room > tol / 2 + gap ? b.xb + dir * tol / 2 : other > tol / 2 + gap ? b.xb - dir * tol / 2 : golden;
    }
    width[0] = width[1], width[1] = b.xc - b.xa;
    const double fx = f(x);
    if (fx >= b.fb) {
      (x < b.xb ? b.xc : b.xa) = b.xb;
      (x < b.xb ? b.fc : b.fa) = b.fb;
      b.xb = x, b.fb = fx;
    } else {
      (x < b.xb ? b.xa : b.xc) = x;
      (x < b.xb ? b.fa : b.fc) = fx;
    }
  }
}

}  // namespace throwkit
