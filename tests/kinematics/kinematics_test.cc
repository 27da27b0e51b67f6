// Forward kinematics against independent DH computations from the published parameters, and
// the Jacobian, its derivatives and point Jacobians against finite differences.
#include <manipopt/kinematics/kinematics.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include "test_support.h"

namespace manipopt {
namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

Isometry3d Rz(double a) { return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitZ())); }
Isometry3d Rx(double a) { return Isometry3d(Eigen::AngleAxisd(a, Vector3d::UnitX())); }
Isometry3d Tz(double d) { return Isometry3d(Eigen::Translation3d(0, 0, d)); }
Isometry3d Tx(double a) { return Isometry3d(Eigen::Translation3d(a, 0, 0)); }

// Standard DH: Rz(θ) Tz(d) Tx(a) Rx(α).
Isometry3d StandardDh(const VectorXd& q, const double* d, const double* a, const double* alpha) {
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < q.size(); ++i) t = t * Rz(q[i]) * Tz(d[i]) * Tx(a[i]) * Rx(alpha[i]);
  return t;
}

Isometry3d Ur10Dh(const VectorXd& q) {
  const double d[] = {0.1273, 0, 0, 0.163941, 0.1157, 0.0922};
  const double a[] = {0, -0.612, -0.5723, 0, 0, 0};
  const double alpha[] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  return Rz(M_PI) * StandardDh(q, d, a, alpha);
}

Isometry3d IiwaDh(const VectorXd& q) {
  const double d[] = {0.36, 0, 0.42, 0, 0.4, 0, 0.126};
  const double a[] = {0, 0, 0, 0, 0, 0, 0};
  const double alpha[] = {-M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, M_PI / 2, 0};
  return StandardDh(q, d, a, alpha);
}

// Modified (Craig) DH: Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i) Tz(d_i); then the flange.
Isometry3d PandaFlangeDh(const VectorXd& q) {
  const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Isometry3d t = Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) t = t * Rx(alpha[i]) * Tx(a[i]) * Rz(q[i]) * Tz(d[i]);
  return t * Tz(0.107);
}

void ExpectPoseNear(const Isometry3d& actual, const Isometry3d& expected, double tolerance) {
  EXPECT_LT((actual.translation() - expected.translation()).norm(), tolerance);
  EXPECT_LT((actual.linear() - expected.linear()).norm(), tolerance);
}

Isometry3d Fk(const RobotModel& model, const VectorXd& q) {
  KinematicsData data(model);
  ComputeForwardKinematics(model, q, &data);
  return data.tip_pose;
}

TEST(ForwardKinematicsTest, MatchesDhForBundledRobots) {
  std::mt19937 rng(1);
  const RobotModel ur10 = test::LoadRobot("ur10");
  const RobotModel iiwa = test::LoadRobot("iiwa14");
  const RobotModel panda = test::LoadRobot("panda");
  const RobotModel panda_tcp = test::LoadRobot("panda", "panda_hand_tcp");
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd q6 = test::RandomConfiguration(ur10, &rng);
    ExpectPoseNear(Fk(ur10, q6), Ur10Dh(q6), 1e-12);
    const VectorXd q7 = test::RandomConfiguration(iiwa, &rng);
    ExpectPoseNear(Fk(iiwa, q7), IiwaDh(q7), 1e-12);
    const VectorXd qp = test::RandomConfiguration(panda, &rng);
    ExpectPoseNear(Fk(panda, qp), PandaFlangeDh(qp), 1e-12);
    ExpectPoseNear(Fk(panda_tcp, qp), PandaFlangeDh(qp) * Rz(-M_PI / 4) * Tz(0.1034), 1e-12);
  }
}

TEST(ForwardKinematicsTest, Ur10AtZeroIsStretchedAlongBaseX) {
  // With the π yaw at the base, the zero pose points the arm along +x of base_link, with
  // the tool at (−(a2 + a3) = 1.1843 m out, d4 + d6 aside, d1 − d5 = 0.0116 m up).
  const Isometry3d tip = Fk(test::LoadRobot("ur10"), VectorXd::Zero(6));
  EXPECT_NEAR(tip.translation().x(), 1.1843, 1e-12);
  EXPECT_NEAR(tip.translation().y(), 0.163941 + 0.0922, 1e-12);
  EXPECT_NEAR(tip.translation().z(), 0.1273 - 0.1157, 1e-12);
}

TEST(ForwardKinematicsTest, PlanarArmClosedForm) {
  const RobotModel planar = test::LoadRobot("planar3");
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::RandomConfiguration(planar, &rng);
    const double a1 = q[0], a2 = q[0] + q[1], a3 = q[0] + q[1] + q[2];
    const Vector3d expected(0.5 * (std::cos(a1) + std::cos(a2) + std::cos(a3)),
                            0.5 * (std::sin(a1) + std::sin(a2) + std::sin(a3)), 0.0);
    EXPECT_LT((Fk(planar, q).translation() - expected).norm(), 1e-14);
  }
}

TEST(ForwardKinematicsTest, WrongSizeThrows) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  KinematicsData data(ur10);
  EXPECT_THROW(ComputeForwardKinematics(ur10, VectorXd::Zero(5), &data), Error);
}

// Angular difference of two rotations as a world-frame rotation vector.
Vector3d RotationDifference(const Matrix3d& after, const Matrix3d& before) {
  const Eigen::AngleAxisd aa(after * before.transpose());
  return aa.angle() * aa.axis();
}

class JacobianTest : public ::testing::TestWithParam<std::string> {
 protected:
  RobotModel Model() const { return test::LoadRobot(GetParam()); }
};

TEST_P(JacobianTest, JacobianMatchesFiniteDifferencesOfFk) {
  const RobotModel model = Model();
  KinematicsData data(model), plus(model), minus(model);
  std::mt19937 rng(3);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::RandomConfiguration(model, &rng);
    ComputeForwardKinematics(model, q, &data);
    for (int j = 0; j < model.num_joints(); ++j) {
      VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      ComputeForwardKinematics(model, qp, &plus);
      ComputeForwardKinematics(model, qm, &minus);
      const Vector3d v = (plus.tip_pose.translation() - minus.tip_pose.translation()) / (2 * h);
      const Vector3d w =
          RotationDifference(plus.tip_pose.linear(), minus.tip_pose.linear()) / (2 * h);
      EXPECT_LT((data.jacobian.col(j).head<3>() - v).norm(), 1e-8) << "joint " << j;
      EXPECT_LT((data.jacobian.col(j).tail<3>() - w).norm(), 1e-8) << "joint " << j;
    }
  }
}

TEST_P(JacobianTest, DerivativesMatchFiniteDifferencesOfJacobian) {
  const RobotModel model = Model();
  KinematicsData data(model), plus(model), minus(model);
  std::mt19937 rng(4);
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::RandomConfiguration(model, &rng);
    ComputeForwardKinematics(model, q, &data);
    ComputeJacobianDerivatives(model, &data);
    for (int j = 0; j < model.num_joints(); ++j) {
      VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      ComputeForwardKinematics(model, qp, &plus);
      ComputeForwardKinematics(model, qm, &minus);
      const Jacobian numeric = (plus.jacobian - minus.jacobian) / (2 * h);
      EXPECT_LT((data.jacobian_derivatives[j] - numeric).norm(), 1e-8) << "joint " << j;
    }
  }
}

TEST_P(JacobianTest, PointJacobianMatchesFiniteDifferences) {
  const RobotModel model = Model();
  KinematicsData data(model), moved(model);
  std::mt19937 rng(5);
  constexpr double h = 1e-6;
  const Vector3d local(0.03, -0.02, 0.05);  // a point fixed in each link's frame
  for (int link = 0; link < static_cast<int>(model.links().size()); ++link) {
    const VectorXd q = test::RandomConfiguration(model, &rng);
    ComputeForwardKinematics(model, q, &data);
    PointJacobian analytic;
    ComputePointJacobian(model, data, link, LinkPose(model, data, link) * local, &analytic);
    for (int j = 0; j < model.num_joints(); ++j) {
      VectorXd qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      ComputeForwardKinematics(model, qp, &moved);
      const Vector3d p_plus = LinkPose(model, moved, link) * local;
      ComputeForwardKinematics(model, qm, &moved);
      const Vector3d p_minus = LinkPose(model, moved, link) * local;
      EXPECT_LT((analytic.col(j) - (p_plus - p_minus) / (2 * h)).norm(), 1e-8)
          << "link " << model.links()[link].name << " joint " << j;
    }
  }
}

TEST_P(JacobianTest, TipPointJacobianEqualsTranslationalRows) {
  const RobotModel model = Model();
  KinematicsData data(model);
  std::mt19937 rng(6);
  ComputeForwardKinematics(model, test::RandomConfiguration(model, &rng), &data);
  PointJacobian tip;
  const int last = static_cast<int>(model.links().size()) - 1;
  ComputePointJacobian(model, data, last, data.tip_pose.translation(), &tip);
  EXPECT_LT((tip - data.jacobian.topRows<3>()).norm(), 1e-14);
}

INSTANTIATE_TEST_SUITE_P(Robots, JacobianTest,
                         ::testing::Values("ur10", "panda", "iiwa14", "planar3", "prismatic"));

}  // namespace
}  // namespace manipopt
