// Forward recursion along the chain (the joint origins each lie on their own axis, so they move
// with both neighbouring links), and the derivative bounds by Leibniz's rule with the triangle
// inequality on every cross product.
#include "throwkit/robot/tip_motion.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace throwkit {

TipMotionModel::TipMotionModel(const RevoluteChain& chain) : chain_(chain) {
  for (int i = 0; i < chain_.dof(); ++i) length_.push_back(chain_.links()[static_cast<std::size_t>(i) + 1].t.norm());
}

TipMotion TipMotionModel::at(const double* q, const double* dq, const double* ddq, const double* dddq,
                             TipJacobian* jac) const {
  const std::vector<Rigid>& E = chain_.links();
  TipMotion m;  // v, a, j: of the current joint origin; w, dw, ddw: of the link after the joints so far
  Rigid T = E[0];
  if (jac) jac->resize(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d z = T.R.col(2), o = T.t;
    if (jac) jac->col(i) << o, z;  // the origin for now
    // the axis turns with the link before joint i: z' = w x z, z'' = dw x z + w x (w x z)
    const Eigen::Vector3d dz = m.w.cross(z), ddz = m.dw.cross(z) + m.w.cross(dz);
    m.ddw += 2 * dz * ddq[i] + ddz * dq[i];
    if (dddq) m.ddw += z * dddq[i];
    m.dw += z * ddq[i] + dz * dq[i];
    m.w += z * dq[i];
    T = T.rotz(std::cos(q[i]), std::sin(q[i])) * E[static_cast<std::size_t>(i) + 1];
    const Eigen::Vector3d d = T.t - o;  // fixed in the link after joint i: d' = w x d
    const Eigen::Vector3d wd = m.w.cross(d);
    m.j += m.ddw.cross(d) + 2 * m.dw.cross(wd) + m.w.cross(m.dw.cross(d)) + m.w.cross(m.w.cross(wd));
    m.a += m.dw.cross(d) + m.w.cross(wd);
    m.v += wd;
  }
  if (jac)
    for (int i = 0; i < dof(); ++i) {
      const Eigen::Vector3d z = jac->col(i).tail<3>(), o = jac->col(i).head<3>();
      jac->col(i).head<3>() = z.cross(T.t - o);
    }
  return m;
}

TipDerivativeBounds TipMotionModel::derivative_bounds(const double* d1, const double* d2, const double* d3) const {
  static constexpr double C[4][4] = {{1, 0, 0, 0}, {1, 1, 0, 0}, {1, 2, 1, 0}, {1, 3, 3, 1}};  // binomials
  TipDerivativeBounds out;
  double W[4] = {};  // |w^(k)| of the link after the joints so far, k = 0..3
  for (int i = 0; i < dof(); ++i) {
    const double Q[5] = {0, d1[i], d2[i], d3[i], 0};  // |q^(k)|; q^(4) = 0 between jerk changes
    double Z[4] = {1, 0, 0, 0};                        // |z^(k)|, z' = w x z (w before joint i)
    for (int k = 1; k < 4; ++k)
      for (int m = 0; m < k; ++m) Z[k] += C[k - 1][m] * W[m] * Z[k - 1 - m];
    for (int k = 3; k >= 0; --k)  // w_after = w_before + z q': (z q')^(k) by Leibniz
      for (int m = 0; m <= k; ++m) W[k] += C[k][m] * Z[m] * Q[k - m + 1];
    double D[5] = {length_[static_cast<std::size_t>(i)], 0, 0, 0, 0};  // |d^(k)|, d' = w x d
    for (int k = 1; k < 5; ++k)
      for (int m = 0; m < k; ++m) D[k] += C[k - 1][m] * W[m] * D[k - 1 - m];
    for (int k = 1; k < 5; ++k) out.linear[k] += D[k];  // tip = o_0 + sum of the d's, o_0 fixed
  }
  for (int k = 1; k < 5; ++k) out.angular[k] = W[k - 1];
  return out;
}

}  // namespace throwkit
