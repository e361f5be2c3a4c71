// Forward recursion along the chain (the joint origins each lie on their own axis, so they move
// with both neighbouring links), and the derivative bounds by Leibniz's rule with the triangle
// inequality on every cross product.
#include "throwkit/robot/tip_motion.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace throwkit {

TipMotionModel::TipMotionModel(const RevoluteChain& chain) : chain_(chain) {
  for (int i = 0; i < chain_.dof(); ++i) length_.push_back(chain_.links()[static_cast<std::size_t>(i) + 1].t.norm());
  reach_.assign(length_.size(), 0);
  for (std::size_t i = length_.size(); i-- > 0;) reach_[i] = length_[i] + (i + 1 < length_.size() ? reach_[i + 1] : 0);
}

TipMotion TipMotionModel::at(const double* q, const double* dq, const double* ddq, const double* dddq,
                             TipJacobian* jac) const {
  return motion<true>(q, dq, ddq, dddq, jac);
}

TipMotion TipMotionModel::twist_rate(const double* q, const double* dq, const double* ddq) const {
  return motion<false>(q, dq, ddq, nullptr, nullptr);
}

template <bool kJerk>
TipMotion TipMotionModel::motion(const double* q, const double* dq, const double* ddq, const double* dddq,
                                 TipJacobian* jac) const {
  const std::vector<Rigid>& E = chain_.links();
  TipMotion m;  // v, a, j: of the current joint origin; w, dw, ddw: of the link after the joints so far
  Rigid T = E[0];
  if (jac) jac->resize(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d z = T.R.col(2), o = T.t;
    if (jac) jac->col(i) << o, z;  // the origin for now
    // the axis turns with the link before joint i: z' = w x z, z'' = dw x z + w x (w x z)
    const Eigen::Vector3d dz = m.w.cross(z);
    if constexpr (kJerk) {
      const Eigen::Vector3d ddz = m.dw.cross(z) + m.w.cross(dz);
      m.ddw += 2 * dz * ddq[i] + ddz * dq[i];
      if (dddq) m.ddw += z * dddq[i];
    }
    m.dw += z * ddq[i] + dz * dq[i];
    m.w += z * dq[i];
    T = T.rotz(std::cos(q[i]), std::sin(q[i])) * E[static_cast<std::size_t>(i) + 1];
    const Eigen::Vector3d d = T.t - o;  // fixed in the link after joint i: d' = w x d
    const Eigen::Vector3d wd = m.w.cross(d), dwd = m.dw.cross(d), wwd = m.w.cross(wd);
    if constexpr (kJerk) m.j += m.ddw.cross(d) + 2 * m.dw.cross(wd) + m.w.cross(dwd + wwd);
    m.a += dwd + wwd;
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
  // Leibniz's rule, written out: z' = w x z (w of the link before the joint), w gains z q' at
  // each joint, a link's offset d has d' = w x d (w after the joint) and |d| fixed; the tip is
  // the base origin plus the sum of the offsets. q^(4) = 0 between jerk changes.
  TipDerivativeBounds out;
  double W0 = 0, W1 = 0, W2 = 0, W3 = 0;  // |w^(k)| of the link after the joints so far
  double L1 = 0, L2 = 0, L3 = 0, L4 = 0;
  double W2r = 0, L3r = 0;  // W2 and L3 without the joint jerks' terms z q⃛
  for (int i = 0; i < dof(); ++i) {
    const double Z1 = W0, Z2 = W1 + W0 * W0, Z3 = W2 + 2 * W1 * Z1 + W0 * Z2;  // |z^(k)|
    const double q1 = d1[i], q2 = d2[i], q3 = d3[i];
    W3 += 3 * Z1 * q3 + 3 * Z2 * q2 + Z3 * q1;
    W2r += 2 * Z1 * q2 + Z2 * q1;
    W2 += q3 + 2 * Z1 * q2 + Z2 * q1;
    W1 += q2 + Z1 * q1;
    W0 += q1;
    const double l = length_[static_cast<std::size_t>(i)];  // |d^(k)| / |d|:
    const double D1 = W0, D2 = W0 * D1 + W1, D3 = W0 * D2 + 2 * W1 * D1 + W2;
    const double D4 = W0 * D3 + 3 * W1 * D2 + 3 * W2 * D1 + W3;
    L1 += l * D1, L2 += l * D2, L3 += l * D3, L4 += l * D4;
    L3r += l * (W0 * D2 + 2 * W1 * D1 + W2r);
  }
  out.linear[1] = L1, out.linear[2] = L2, out.linear[3] = L3, out.linear[4] = L4;
  out.angular[1] = W0, out.angular[2] = W1, out.angular[3] = W2, out.angular[4] = W3;
  out.linear_rest3 = L3r, out.angular_rest3 = W2r;
  return out;
}

}  // namespace throwkit
