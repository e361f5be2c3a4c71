#include "throwkit/robot/revolute_chain.hpp"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "throwkit/core/error.hpp"

namespace throwkit {

namespace {

Rigid from_kdl_frame(const KDL::Frame& f) {
  Rigid r;
  for (int i = 0; i < 3; ++i) {
    r.t(i) = f.p(i);
    for (int j = 0; j < 3; ++j) r.R(i, j) = f.M(i, j);
  }
  return r;
}

bool is_revolute(KDL::Joint::JointType t) {
  return t == KDL::Joint::RotAxis || t == KDL::Joint::RotX || t == KDL::Joint::RotY || t == KDL::Joint::RotZ;
}

double distance(const Rigid& a, const Rigid& b) {
  return std::max((a.R - b.R).cwiseAbs().maxCoeff(), (a.t - b.t).cwiseAbs().maxCoeff());
}

}  // namespace

RevoluteChain::RevoluteChain(std::vector<Rigid> links) : E_(std::move(links)) {
  if (E_.empty()) throw internal_error("RevoluteChain needs at least one link transform");
  if (dof() > kMaxDof) throw input_error("chain has " + std::to_string(dof()) + " joints, at most " +
                                         std::to_string(kMaxDof) + " are supported");
}

RevoluteChain RevoluteChain::from_kdl(const KDL::Chain& chain) {
  std::vector<Rigid> E;
  Rigid pre;  // fixed transform accumulated since the last joint
  for (const KDL::Segment& seg : chain.segments) {
    const KDL::Joint& joint = seg.getJoint();
    const Rigid F0 = from_kdl_frame(seg.pose(0.0));
    if (joint.getType() == KDL::Joint::Fixed) {
      pre = pre * F0;
      continue;
    }
    if (!is_revolute(joint.getType()))
      throw input_error("joint '" + joint.getName() + "' is " + joint.getTypeName() +
                        ", only revolute and fixed joints are supported");
    // seg.pose(q) = Rot(axis k through o, q) * seg.pose(0) = C Rz(q) C^-1 F0 with C = [R_k | o].
    const KDL::Vector kk = joint.JointAxis(), ko = joint.JointOrigin();
    const Eigen::Vector3d k = Eigen::Vector3d(kk.x(), kk.y(), kk.z()).normalized();
    Rigid C;
    C.R = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), k).toRotationMatrix();
    C.t = Eigen::Vector3d(ko.x(), ko.y(), ko.z());
    for (double q : {0.7, -2.1}) {
      const Rigid mine = C.rotz(std::cos(q), std::sin(q)) * (C.inverse() * F0);
      if (distance(mine, from_kdl_frame(seg.pose(q))) > 1e-9)
        throw internal_error("joint '" + joint.getName() +
                             "': KDL segment pose is not a rotation about its axis (scale or offset?)");
    }
    E.push_back(pre * C);
    pre = C.inverse() * F0;
  }
  E.push_back(pre);
  return RevoluteChain(std::move(E));
}

Rigid RevoluteChain::pose(const double* q) const {
  Rigid T = E_[0];
  const int n = dof();
  for (int i = 0; i < n; ++i) T = T.rotz(std::cos(q[i]), std::sin(q[i])) * E_[i + 1];
  return T;
}

void RevoluteChain::linear_jacobian(const double* q, Eigen::Vector3d& p,
                                    Eigen::Matrix<double, 3, Eigen::Dynamic>& Jv) const {
  const int n = dof();
  Eigen::Matrix<double, 3, kMaxDof> origin;  // joint origins; axes go into Jv first
  Rigid T = E_[0];
  for (int i = 0; i < n; ++i) {
    Jv.col(i) = T.R.col(2);
    origin.col(i) = T.t;
    T = T.rotz(std::cos(q[i]), std::sin(q[i])) * E_[i + 1];
  }
  p = T.t;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z = Jv.col(i);
    Jv.col(i) = z.cross(p - origin.col(i));
  }
}

void RevoluteChain::jacobian(const double* q, Rigid& tip, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const {
  double cs[2 * kMaxDof];
  for (int i = 0; i < dof(); ++i) cs[2 * i] = std::cos(q[i]), cs[2 * i + 1] = std::sin(q[i]);
  jacobian_cs(cs, tip, J);
}

void RevoluteChain::jacobian_cs(const double* cs, Rigid& tip, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const {
  const int n = dof();
  J.resize(6, n);
  Rigid T = E_[0];
  for (int i = 0; i < n; ++i) {
    J.block<3, 1>(3, i) = T.R.col(2);
    J.block<3, 1>(0, i) = T.t;  // origin for now
    T = T.rotz(cs[2 * i], cs[2 * i + 1]) * E_[i + 1];
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d z = J.block<3, 1>(3, i), o = J.block<3, 1>(0, i);
    J.block<3, 1>(0, i) = z.cross(T.t - o);
  }
  tip = T;
}

void RevoluteChain::jacobian(const double* q, Eigen::Vector3d& p, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) const {
  Rigid tip;
  jacobian(q, tip, J);
  p = tip.t;
}

void RevoluteChain::joint_axis(const double* q, int i, Eigen::Vector3d& point, Eigen::Vector3d& dir) const {
  Rigid T = E_[0];
  for (int j = 0; j < i; ++j) T = T.rotz(std::cos(q[j]), std::sin(q[j])) * E_[j + 1];
  point = T.t;
  dir = T.R.col(2);
}

RevoluteChain RevoluteChain::hold(const std::vector<bool>& moving, const double* q) const {
  const int n = dof();
  if (static_cast<int>(moving.size()) != n) throw internal_error("RevoluteChain::hold: wrong mask size");
  std::vector<Rigid> out;
  Rigid acc = E_[0];
  for (int i = 0; i < n; ++i) {
    if (moving[i]) {
      out.push_back(acc);
      acc = E_[i + 1];
    } else {
      acc = acc.rotz(std::cos(q[i]), std::sin(q[i])) * E_[i + 1];
    }
  }
  out.push_back(acc);
  return RevoluteChain(std::move(out));
}

}  // namespace throwkit
