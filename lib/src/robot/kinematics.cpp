// Kinematics: KDL recursive FK + Jacobian solvers.
#include "throwkit/robot/kinematics.hpp"

#include <cmath>
#include <string>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainfksolvervel_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "throwkit/core/error.hpp"

namespace throwkit {

namespace {

void check_size(const char* what, Eigen::Index got, int dof) {
  if (got != dof)
    throw internal_error(std::string(what) + ": q has " + std::to_string(got) + " entries, chain has " +
                         std::to_string(dof) + " joints");
}

Eigen::Isometry3d to_eigen(const KDL::Frame& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()(r) = f.p(r);
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = f.M(r, c);
  }
  return T;
}

}  // namespace

struct Kinematics::Impl {
  KDL::Chain chain;  // own copy: the solvers below keep a reference to it
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainFkSolverVel_recursive fk_vel;
  KDL::JntArray q;
  KDL::JntArrayVel qv;
  KDL::Frame frame;
  KDL::FrameVel frame_vel;
  KDL::Jacobian J;

  explicit Impl(const KDL::Chain& c)
      : chain(c), fk(chain), jac(chain), fk_vel(chain), q(chain.getNrOfJoints()), qv(chain.getNrOfJoints()),
        J(chain.getNrOfJoints()) {}

  int dof() const { return static_cast<int>(chain.getNrOfJoints()); }

  void forward(const Eigen::VectorXd& qin, const char* what) {
    check_size(what, qin.size(), dof());
    q.data = qin;
    const int rc = fk.JntToCart(q, frame);
    if (rc < 0) throw internal_error(std::string(what) + ": KDL FK failed: " + fk.strError(rc));
  }
};

Kinematics::Kinematics(const RobotModel& model) : impl_(std::make_unique<Impl>(model.chain())) {}
Kinematics::~Kinematics() = default;
Kinematics::Kinematics(Kinematics&&) noexcept = default;
Kinematics& Kinematics::operator=(Kinematics&&) noexcept = default;

int Kinematics::dof() const { return impl_->dof(); }

Eigen::Vector3d Kinematics::position(const Eigen::VectorXd& q) {
  impl_->forward(q, "Kinematics::position");
  const KDL::Vector& p = impl_->frame.p;
  return Eigen::Vector3d(p.x(), p.y(), p.z());
}

Eigen::Isometry3d Kinematics::pose(const Eigen::VectorXd& q) {
  impl_->forward(q, "Kinematics::pose");
  return to_eigen(impl_->frame);
}

void Kinematics::jacobian(const Eigen::VectorXd& q, Eigen::Matrix<double, 6, Eigen::Dynamic>& J) {
  Impl& k = *impl_;
  check_size("Kinematics::jacobian", q.size(), k.dof());
  k.q.data = q;
  const int rc = k.jac.JntToJac(k.q, k.J);
  if (rc < 0) throw internal_error(std::string("Kinematics::jacobian: KDL failed: ") + k.jac.strError(rc));
  J = k.J.data;
}

void Kinematics::pose_and_twist(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, Eigen::Isometry3d& pose,
                                Eigen::Matrix<double, 6, 1>& twist) {
  Impl& k = *impl_;
  check_size("Kinematics::pose_and_twist", q.size(), k.dof());
  check_size("Kinematics::pose_and_twist (dq)", dq.size(), k.dof());
  k.qv.q.data = q;
  k.qv.qdot.data = dq;
  const int rc = k.fk_vel.JntToCart(k.qv, k.frame_vel);
  if (rc < 0) throw internal_error(std::string("Kinematics::pose_and_twist: KDL failed: ") + k.fk_vel.strError(rc));
  pose = to_eigen(k.frame_vel.GetFrame());
  const KDL::Twist t = k.frame_vel.GetTwist();
  twist << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
}

}  // namespace throwkit
