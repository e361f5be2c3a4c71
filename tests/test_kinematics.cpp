// Kinematics and RevoluteChain against independent references: the Panda's published modified-DH
// table, a hand-written twin of a general test chain, and finite differences for the Jacobian.
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "throwkit/core/error.hpp"
#include "throwkit/robot/kinematics.hpp"
#include "throwkit/robot/revolute_chain.hpp"
#include "throwkit/robot/robot.hpp"

using throwkit::Kinematics;
using throwkit::RevoluteChain;
using throwkit::RobotModel;

namespace {

const std::string kPanda = std::string(THROWKIT_SHARE_DIR) + "/robots/panda.urdf";
const std::string kTwisted = std::string(THROWKIT_TEST_DIR) + "/data/twisted_chain.ok.urdf";
constexpr int kConfigs = 2000;
constexpr double kPi = 3.14159265358979323846;

RobotModel load_panda() { return RobotModel::load(kPanda, "panda_link0", "panda_grasptarget"); }

Eigen::VectorXd random_q(const RobotModel& m, std::mt19937_64& rng) {
  Eigen::VectorXd q(m.dof());
  for (int i = 0; i < m.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(m.limits().q_min[i], m.limits().q_max[i])(rng);
  return q;
}

Eigen::Matrix4d rot_x(double a) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}
Eigen::Matrix4d rot_z(double a) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}
Eigen::Matrix4d trans(double x, double y, double z) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 3) << x, y, z;
  return T;
}

// Franka's published modified (Craig) DH table, T_i = RotX(alpha) TransX(a) RotZ(theta) TransZ(d),
// then the flange (d = 0.107), the hand's -45 deg about z and the tool point TOOL_Z along the hand z.
// The FR3 has the same table: franka_description's robots/fr3/kinematics.yaml gives the same
// joint origins as the Panda's (docs/robot.md#the-shipped-fr3).
Eigen::Matrix4d franka_dh_fk(const Eigen::VectorXd& q, double tool_z) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) T = T * rot_x(alpha[i]) * trans(a[i], 0, 0) * rot_z(q[i]) * trans(0, 0, d[i]);
  return T * trans(0, 0, 0.107) * rot_z(-kPi / 4) * trans(0, 0, tool_z);
}
// Panda: the 0.105 m grasp target; FR3: the Franka Hand's TCP, 0.1034 m (franka_description).
Eigen::Matrix4d panda_dh_fk(const Eigen::VectorXd& q) { return franka_dh_fk(q, 0.105); }
Eigen::Matrix4d fr3_dh_fk(const Eigen::VectorXd& q) { return franka_dh_fk(q, 0.1034); }

const std::string kFr3 = std::string(THROWKIT_SHARE_DIR) + "/robots/fr3.urdf";
RobotModel load_fr3() { return RobotModel::load(kFr3, "fr3_link0", "fr3_hand_tcp"); }

// URDF <origin xyz rpy>: translation, then R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix4d origin(double x, double y, double z, double r, double p, double yaw) {
  Eigen::Matrix4d T = trans(x, y, z);
  T.block<3, 3>(0, 0) = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(r, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
  return T;
}
Eigen::Matrix4d rot_axis(double x, double y, double z, double q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(q, Eigen::Vector3d(x, y, z).normalized()).toRotationMatrix();
  return T;
}

// Twin of tests/data/twisted_chain.ok.urdf (world -> tip), written from its numbers.
Eigen::Matrix4d twisted_fk(const Eigen::VectorXd& q) {
  return origin(0.1, -0.2, 0.3, 0.1, 0.2, 0.3) *                            // mount (fixed)
         origin(0, 0.05, 0.2, 0, 0, 0.5) * rot_axis(1, 0, 0, q[0]) *        // j1
         origin(0.3, 0, 0, -0.7, 0.4, 0) * rot_axis(0, 0.6, 0.8, q[1]) *    // j2
         origin(0, 0.25, -0.1, 1.2, 0, -0.3) *                              // elbow_offset (fixed)
         origin(0.1, 0.1, 0.1, 0.3, -0.2, 0.1) * rot_axis(1, 1, 1, q[2]) *  // j3
         origin(0.05, 0, 0.15, 0, 0.5, 0);                                  // tool (fixed)
}

// Rotation vector of R (log map) [rad].
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

void check_fk_against(const RobotModel& m, Eigen::Matrix4d (*reference)(const Eigen::VectorXd&),
                      unsigned seed) {
  Kinematics kin(m);
  const RevoluteChain fast = RevoluteChain::from_kdl(m.chain());
  std::mt19937_64 rng(seed);
  double worst_p = 0, worst_r = 0, worst_fast = 0;
  for (int n = 0; n < kConfigs; ++n) {
    const Eigen::VectorXd q = random_q(m, rng);
    const Eigen::Matrix4d ref = reference(q);
    const Eigen::Isometry3d T = kin.pose(q);
    worst_p = std::max(worst_p, (T.translation() - ref.block<3, 1>(0, 3)).norm());
    worst_r = std::max(worst_r, (T.linear() - ref.block<3, 3>(0, 0)).cwiseAbs().maxCoeff());
    worst_fast = std::max(worst_fast, (fast.position(q.data()) - ref.block<3, 1>(0, 3)).norm());
    ASSERT_EQ(kin.position(q), T.translation()) << "position() and pose() disagree";
  }
  EXPECT_LE(worst_p, 1e-9);
  EXPECT_LE(worst_r, 1e-9);
  EXPECT_LE(worst_fast, 1e-9);
}

void check_jacobian_fd(const RobotModel& m, unsigned seed) {
  Kinematics kin(m);
  std::mt19937_64 rng(seed);
  const double h = 1e-6;  // [rad]; truncation ~h^2, rounding ~1e-16/h, both far below 1e-6
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  double worst = 0;
  for (int n = 0; n < kConfigs; ++n) {
    const Eigen::VectorXd q = random_q(m, rng);
    kin.jacobian(q, J);
    ASSERT_EQ(J.cols(), m.dof());
    for (int i = 0; i < m.dof(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Tp = kin.pose(qp), Tm = kin.pose(qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      // dR/dt = [w]x R in the base frame: Rp Rm^T = exp([w]x 2h).
      const Eigen::Vector3d w = rotation_log(Tp.linear() * Tm.linear().transpose()) / (2 * h);
      worst = std::max(worst, (J.col(i).head<3>() - v).cwiseAbs().maxCoeff());
      worst = std::max(worst, (J.col(i).tail<3>() - w).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LE(worst, 1e-6);
}

}  // namespace

TEST(Kinematics, PandaFkMatchesPublishedDhTable) { check_fk_against(load_panda(), panda_dh_fk, 1); }

TEST(Kinematics, TwistedChainFkMatchesHandWrittenTwin) {
  check_fk_against(RobotModel::load(kTwisted, "world", "tip"), twisted_fk, 2);
}

TEST(Kinematics, PandaJacobianMatchesFiniteDifferences) { check_jacobian_fd(load_panda(), 3); }

TEST(Kinematics, TwistedChainJacobianMatchesFiniteDifferences) {
  check_jacobian_fd(RobotModel::load(kTwisted, "world", "tip"), 4);
}

// pose_and_twist (KDL's velocity recursion) against pose() and J dq (the Jacobian, itself
// checked against finite differences above).
TEST(Kinematics, PoseAndTwistMatchPoseAndJacobian) {
  for (const RobotModel& m : {load_panda(), load_fr3()}) {
    Kinematics kin(m);
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> speed(-2.5, 2.5);
    Eigen::Matrix<double, 6, Eigen::Dynamic> J;
    double worst_pose = 0, worst_twist = 0;
    for (int n = 0; n < kConfigs; ++n) {
      const Eigen::VectorXd q = random_q(m, rng);
      Eigen::VectorXd dq(m.dof());
      for (int i = 0; i < m.dof(); ++i) dq(i) = speed(rng);
      Eigen::Isometry3d T;
      Eigen::Matrix<double, 6, 1> twist;
      kin.pose_and_twist(q, dq, T, twist);
      kin.jacobian(q, J);
      worst_pose = std::max(worst_pose, (T.matrix() - kin.pose(q).matrix()).cwiseAbs().maxCoeff());
      worst_twist = std::max(worst_twist, (twist - J * dq).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst_pose, 1e-12);
    EXPECT_LE(worst_twist, 1e-12);
  }
}

TEST(Kinematics, PandaZeroPoseKnownPoint) {
  // At q = 0 the arm is a vertical stack with a 0.088 m offset at joint 7:
  // x = 0.0825 - 0.0825 + 0.088, z = 0.333 + 0.316 + 0.384 - 0.107 - 0.105 (tool points down).
  Kinematics kin(load_panda());
  const Eigen::Vector3d p = kin.position(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(p.x(), 0.088, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.333 + 0.316 + 0.384 - 0.107 - 0.105, 1e-12);
}

TEST(Kinematics, Fr3FkMatchesPublishedDhTable) { check_fk_against(load_fr3(), fr3_dh_fk, 5); }

TEST(Kinematics, Fr3FkAtNamedConfigurations) {
  Kinematics kin(load_fr3());
  // q = 0 (joint 6 outside the FR3's limits, but FK is defined): the vertical stack, tool down.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  Eigen::Vector3d p = kin.position(q);
  EXPECT_NEAR(p.x(), 0.088, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.333 + 0.316 + 0.384 - 0.107 - 0.1034, 1e-12);
  // Franka's usual "ready" pose (0, -pi/4, 0, -3pi/4, 0, pi/2, pi/4) and two more inside the
  // FR3's limits, against the DH product written out independently of the URDF.
  const double qs[3][7] = {{0, -kPi / 4, 0, -3 * kPi / 4, 0, kPi / 2, kPi / 4},
                           {0.5, 0.3, -0.4, -1.8, 0.7, 2.0, -1.0},
                           {-2.7, 1.7, 2.9, -0.16, -2.8, 4.5, 3.0}};
  for (const auto& row : qs) {
    for (int i = 0; i < 7; ++i) q[i] = row[i];
    const Eigen::Matrix4d ref = fr3_dh_fk(q);
    const Eigen::Isometry3d T = kin.pose(q);
    EXPECT_LE((T.translation() - ref.block<3, 1>(0, 3)).norm(), 1e-12);
    EXPECT_LE((T.linear() - ref.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Ready pose: the TCP in front of the base, tool pointing straight down.
  for (int i = 0; i < 7; ++i) q[i] = qs[0][i];
  const Eigen::Isometry3d T = kin.pose(q);
  EXPECT_NEAR(T.translation().y(), 0.0, 1e-12);
  EXPECT_GT(T.translation().x(), 0.2);
  EXPECT_NEAR(T.linear()(2, 2), -1.0, 1e-12);
}

TEST(Kinematics, Fr3JacobianMatchesFiniteDifferences) { check_jacobian_fd(load_fr3(), 6); }

TEST(Kinematics, RevoluteChainMatchesKdl) {
  const RobotModel m = load_panda();
  Kinematics kin(m);
  const RevoluteChain fast = RevoluteChain::from_kdl(m.chain());
  EXPECT_EQ(fast.dof(), 7);
  std::mt19937_64 rng(5);
  double worst = 0;
  for (int n = 0; n < kConfigs; ++n) {
    const Eigen::VectorXd q = random_q(m, rng);
    worst = std::max(worst, (fast.position(q.data()) - kin.position(q)).norm());
  }
  EXPECT_LE(worst, 1e-12);
}

TEST(Kinematics, OutlivesModelAndMoves) {
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.3);
  Eigen::Vector3d expected;
  {
    Kinematics a(load_panda());  // the model is a temporary
    expected = a.position(q);
    Kinematics b(std::move(a));
    EXPECT_EQ(b.position(q), expected);
  }
  EXPECT_LE((expected - panda_dh_fk(q).block<3, 1>(0, 3)).norm(), 1e-9);
}

TEST(Kinematics, WrongSizeIsInternalError) {
  Kinematics kin(load_panda());
  Eigen::Matrix<double, 6, Eigen::Dynamic> J;
  const Eigen::VectorXd q6 = Eigen::VectorXd::Zero(6);
  for (int which = 0; which < 3; ++which) {
    try {
      if (which == 0) kin.position(q6);
      if (which == 1) kin.pose(q6);
      if (which == 2) kin.jacobian(q6, J);
      ADD_FAILURE() << "no error for case " << which;
    } catch (const throwkit::Error& e) {
      EXPECT_EQ(e.code(), throwkit::Exit::internal);
      EXPECT_NE(std::string(e.what()).find("q has 6 entries, chain has 7"), std::string::npos) << e.what();
    }
  }
}
