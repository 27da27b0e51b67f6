// Manipulability indices against published check values, and their analytic gradients against
// finite differences at ordinary, near-singular and exactly singular configurations.
#include <manipopt/kinematics/manipulability.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/QR>

#include <gtest/gtest.h>

#include "test_support.h"

namespace manipopt {
namespace {

using Eigen::VectorXd;

constexpr ManipulabilityRows kAllRowSets[] = {
    ManipulabilityRows::kAll, ManipulabilityRows::kTranslational, ManipulabilityRows::kRotational};

double IndexAt(const RobotModel& model, const VectorXd& q, ManipulabilityRows rows) {
  KinematicsData data(model);
  ComputeForwardKinematics(model, q, &data);
  return Manipulability(data.jacobian, rows);
}

JointVector GradientAt(const RobotModel& model, const VectorXd& q, ManipulabilityRows rows,
                       double* index) {
  KinematicsData data(model);
  ComputeForwardKinematics(model, q, &data);  // the gradient needs no ∂J
  JointVector gradient;
  *index = ManipulabilityWithGradient(data, rows, &gradient);
  return gradient;
}

VectorXd CentralDifference(const RobotModel& model, const VectorXd& q, ManipulabilityRows rows,
                           double h) {
  VectorXd g(q.size());
  for (int j = 0; j < q.size(); ++j) {
    VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    g[j] = (IndexAt(model, qp, rows) - IndexAt(model, qm, rows)) / (2 * h);
  }
  return g;
}

TEST(ManipulabilityTest, PandaReadyPoseCheckValues) {
  // roboticstoolbox-python's values for qr with the TCP 0.1034 m beyond the flange.
  const RobotModel panda = test::LoadRobot("panda", "panda_hand_tcp");
  VectorXd qr(7);
  qr << 0, -0.3, 0, -2.2, 0, 2.0, M_PI / 4;
  KinematicsData data(panda);
  ComputeForwardKinematics(panda, qr, &data);
  EXPECT_NEAR(Manipulability(data.jacobian, ManipulabilityRows::kAll), 0.0837515, 5e-7);
  EXPECT_NEAR(Manipulability(data.jacobian, ManipulabilityRows::kTranslational), 0.143840, 5e-6);
  const SingularValues sigma = ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll);
  EXPECT_NEAR(sigma[5], 0.209013, 5e-6);
  // The full-row index does not depend on the tool point.
  const RobotModel flange = test::LoadRobot("panda");
  EXPECT_NEAR(IndexAt(flange, qr, ManipulabilityRows::kAll), 0.0837515, 5e-7);
}

TEST(ManipulabilityTest, IndexIsProductOfSingularValuesOnEveryPath) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  std::mt19937 rng(10);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorXd q = test::RandomConfiguration(ur10, &rng);
    for (ManipulabilityRows rows : kAllRowSets) {
      double with_gradient = 0.0;
      GradientAt(ur10, q, rows, &with_gradient);
      const double svd = IndexAt(ur10, q, rows);
      EXPECT_NEAR(with_gradient, svd, 1e-9 * svd);
    }
  }
}

TEST(ManipulabilityTest, FewerJointsThanRowsUsesTheSmallerGram) {
  // n = 3 < 6 rows: the index generalises to √det(JᵀJ), the product of the n singular values.
  const RobotModel planar = test::LoadRobot("planar3");
  VectorXd q(3);
  q << 0.3, 0.8, -0.5;
  KinematicsData data(planar);
  ComputeForwardKinematics(planar, q, &data);
  const Eigen::MatrixXd j = data.jacobian;
  const double expected = std::sqrt((j.transpose() * j).determinant());
  EXPECT_GT(expected, 0.01);
  EXPECT_NEAR(Manipulability(data.jacobian, ManipulabilityRows::kAll), expected, 1e-14);
  // Its translational rows have rank 2 (no motion along z): that index is exactly 0.
  EXPECT_NEAR(Manipulability(data.jacobian, ManipulabilityRows::kTranslational), 0.0, 1e-15);
}

class GradientTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GradientTest, MatchesFiniteDifferencesAtRandomConfigurations) {
  const RobotModel model = test::LoadRobot(GetParam());
  std::mt19937 rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const VectorXd q = test::RandomConfiguration(model, &rng);
    for (ManipulabilityRows rows : kAllRowSets) {
      double m = 0.0;
      const VectorXd analytic = GradientAt(model, q, rows, &m);
      const VectorXd numeric = CentralDifference(model, q, rows, 1e-6);
      EXPECT_LT((analytic - numeric).norm(), 1e-7 * std::max(1.0, numeric.norm()))
          << ToString(rows) << " at q = " << q.transpose();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, GradientTest,
                         ::testing::Values("ur10", "panda", "iiwa14", "planar3", "prismatic"));

// UR10 configurations: elbow straight (q3 = 0) is one singularity, wrist 2 at 0 (q5 = 0,
// wrist 1 and wrist 3 axes parallel) another.
VectorXd Ur10Configuration(double elbow, double wrist2) {
  VectorXd q(6);
  q << 0.4, -1.1, elbow, -1.3, wrist2, 0.7;
  return q;
}

TEST(GradientNearSingularityTest, MatchesFiniteDifferencesWhereIndexIsTiny) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  for (double offset : {1e-4, 1e-6, 1e-7}) {
    const VectorXd q = Ur10Configuration(offset, 1.2);  // elbow almost straight
    double m = 0.0;
    const VectorXd analytic = GradientAt(ur10, q, ManipulabilityRows::kAll, &m);
    // The step must be far smaller than the distance to the singularity.
    const VectorXd numeric = CentralDifference(ur10, q, ManipulabilityRows::kAll, offset * 1e-3);
    EXPECT_LT(m, offset < 1e-5 ? 1e-6 : 1e-3);
    EXPECT_TRUE(analytic.allFinite());
    EXPECT_LT((analytic - numeric).norm(), 1e-5 * numeric.norm()) << "offset " << offset;
  }
}

TEST(GradientNearSingularityTest, AccurateAcrossTheInverseToSvdSwitch) {
  // Approaching the elbow singularity crosses from the square (inverse) to the SVD path; both
  // the index (against the SVD product) and the gradient (against finite differences) stay
  // accurate.
  const RobotModel ur10 = test::LoadRobot("ur10");
  for (double offset = 0.3; offset > 1e-6; offset *= 0.5) {
    const VectorXd q = Ur10Configuration(offset, 1.2);
    double m = 0.0;
    const VectorXd analytic = GradientAt(ur10, q, ManipulabilityRows::kAll, &m);
    KinematicsData data(ur10);
    ComputeForwardKinematics(ur10, q, &data);
    EXPECT_NEAR(m, ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll).prod(), 1e-9 * m)
        << "offset " << offset;
    const VectorXd numeric = CentralDifference(ur10, q, ManipulabilityRows::kAll, offset * 1e-4);
    EXPECT_LT((analytic - numeric).norm(), 1e-5 * numeric.norm()) << "offset " << offset;
  }
}

TEST(GradientNearSingularityTest, ExactSimpleSingularityGivesTheOneSidedSlope) {
  // At a simple singularity m ≈ |a·δq| has a kink: the analytic gradient is finite, no NaN,
  // and |∂m/∂q_j| equals the one-sided slopes on either side.
  const RobotModel ur10 = test::LoadRobot("ur10");
  const VectorXd q = Ur10Configuration(0.0, 1.2);
  double m = 1.0;
  const VectorXd analytic = GradientAt(ur10, q, ManipulabilityRows::kAll, &m);
  ASSERT_TRUE(analytic.allFinite());
  EXPECT_LT(m, 1e-12);
  EXPECT_GT(analytic.norm(), 1e-3);  // not stuck: the log factor can leave this point
  constexpr double h = 1e-7;
  for (int j = 0; j < 6; ++j) {
    VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    const double forward = (IndexAt(ur10, qp, ManipulabilityRows::kAll) - m) / h;
    const double backward = (m - IndexAt(ur10, qm, ManipulabilityRows::kAll)) / h;
    EXPECT_NEAR(std::abs(analytic[j]), std::abs(forward), 1e-5) << "joint " << j;
    EXPECT_NEAR(std::abs(analytic[j]), std::abs(backward), 1e-5) << "joint " << j;
  }
}

TEST(GradientNearSingularityTest, DoubleSingularityHasZeroGradient) {
  // Elbow straight and wrist 2 at 0 at once: the two singularities share one singular
  // direction (σ_min ∝ δ_elbow·δ_wrist, the other σ stay finite), so m is second order and
  // ∇m = 0, as where two σ vanish together.
  const RobotModel ur10 = test::LoadRobot("ur10");
  const VectorXd q = Ur10Configuration(0.0, 0.0);
  for (ManipulabilityRows rows : {ManipulabilityRows::kAll}) {
    double m = 1.0;
    const VectorXd analytic = GradientAt(ur10, q, rows, &m);
    ASSERT_TRUE(analytic.allFinite());
    EXPECT_LT(m, 1e-15);
    EXPECT_LT(analytic.norm(), 1e-12);
    // Second order: doubling a step along the elbow and wrist quadruples m.
    VectorXd step = VectorXd::Zero(6);
    step[2] = 1e-3;
    step[4] = 1e-3;
    const double m1 = IndexAt(ur10, q + step, rows);
    const double m2 = IndexAt(ur10, q + 2 * step, rows);
    EXPECT_NEAR(m2 / m1, 4.0, 0.01);
  }
}

TEST(GradientNearSingularityTest, TranslationalAndRotationalAtSingularitiesAreFinite) {
  const RobotModel panda = test::LoadRobot("panda");
  VectorXd q = VectorXd::Zero(7);  // Panda straight up: joints 1, 3, 5, 7 aligned
  for (ManipulabilityRows rows : kAllRowSets) {
    double m = 1.0;
    const VectorXd gradient = GradientAt(panda, q, rows, &m);
    EXPECT_TRUE(gradient.allFinite()) << ToString(rows);
    EXPECT_TRUE(std::isfinite(m));
  }
}

TEST(SmallestSingularValueTest, MatchesTheSvdOnBothPaths) {
  for (const char* stem : {"ur10", "panda", "planar3"}) {
    const RobotModel model = test::LoadRobot(stem);
    KinematicsData data(model);
    std::mt19937 rng(12);
    std::vector<VectorXd> configurations;
    for (int i = 0; i < 20; ++i) configurations.push_back(test::RandomConfiguration(model, &rng));
    configurations.push_back(VectorXd::Zero(model.num_joints()));  // singular for all three
    for (const VectorXd& q : configurations) {
      ComputeForwardKinematics(model, q, &data);
      const SingularValues sigma = ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll);
      EXPECT_NEAR(SmallestSingularValue(data.jacobian), sigma[sigma.size() - 1], 1e-9) << stem;
    }
  }
}

// The fast path (Laguerre's method on the tridiagonal Gram matrix) against the SVD, relative to
// σ_min, on matrices built to be hard for it: equal singular values (a six-fold root of the
// characteristic polynomial), two nearly equal smallest ones, a wide spread of scales, and
// conditions stepping across the switch to the SVD.
TEST(SmallestSingularValueTest, MatchesTheSvdOnClusteredAndSpreadSpectra) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  const std::vector<std::vector<double>> spectra = {
      {1, 1, 1, 1, 1, 1},           {3, 2, 1.5, 1, 0.2, 0.2 * (1 + 1e-9)},
      {1e3, 1e2, 10, 1, 0.1, 0.01}, {1, 1, 1, 1, 1e-2, 1e-2},
      {2, 1, 1, 1, 1, 1e-3},        {1, 0.5, 0.3, 0.2, 0.1, 1e-4},
      {5, 4, 3, 2, 1, 1.2e-3},      {1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-5}};
  for (int columns : {6, 7}) {
    for (const std::vector<double>& spectrum : spectra) {
      Eigen::MatrixXd u = Eigen::MatrixXd::NullaryExpr(6, 6, [&] { return normal(rng); });
      Eigen::MatrixXd v =
          Eigen::MatrixXd::NullaryExpr(columns, columns, [&] { return normal(rng); });
      u = Eigen::HouseholderQR<Eigen::MatrixXd>(u).householderQ();
      v = Eigen::HouseholderQR<Eigen::MatrixXd>(v).householderQ();
      Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(6, columns);
      for (int k = 0; k < 6; ++k) sigma(k, k) = spectrum[k];
      const Jacobian j = u * sigma * v.transpose();
      const double expected = *std::min_element(spectrum.begin(), spectrum.end());
      EXPECT_NEAR(SmallestSingularValue(j), expected, 1e-9 * expected)
          << columns << " columns, smallest " << expected;
      Twist twist;
      twist << 0.01, -0.004, 0.002, 0.0, 0.01, 0.003;
      const SigmaMinAndJointSpeed both = ComputeSigmaMinAndJointSpeed(j, twist);
      EXPECT_EQ(both.sigma_min, SmallestSingularValue(j));
      EXPECT_EQ(both.joint_speed, JointSpeedForTipTwist(j, twist));
      const Eigen::MatrixXd dense = j;
      const double speed =
          dense.completeOrthogonalDecomposition().solve(twist).lpNorm<Eigen::Infinity>();
      EXPECT_NEAR(both.joint_speed, speed, 1e-7 * speed);
    }
  }
}

TEST(SmallestSingularValueTest, ApproachingTheElbowSingularityStaysRelativelyExact) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  KinematicsData data(ur10);
  for (double offset = 1.0; offset > 1e-9; offset *= 0.1) {
    ComputeForwardKinematics(ur10, Ur10Configuration(offset, 1.2), &data);
    const SingularValues sigma = ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll);
    const double expected = sigma[sigma.size() - 1];
    EXPECT_NEAR(SmallestSingularValue(data.jacobian), expected, 1e-8 * expected)
        << "offset " << offset;
  }
}

TEST(InverseConditionTest, RangesFromZeroToOne) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  KinematicsData data(ur10);
  ComputeForwardKinematics(ur10, Ur10Configuration(0.0, 1.2), &data);
  EXPECT_LT(InverseCondition(data.jacobian, ManipulabilityRows::kAll), 1e-12);
  ComputeForwardKinematics(ur10, Ur10Configuration(1.5, 1.2), &data);
  const double dexterous = InverseCondition(data.jacobian, ManipulabilityRows::kAll);
  EXPECT_GT(dexterous, 0.05);
  EXPECT_LE(dexterous, 1.0);
}

TEST(JointSpeedTest, MatchesPseudoInverseAndFlagsImpossibleMotions) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  KinematicsData data(ur10);
  ComputeForwardKinematics(ur10, Ur10Configuration(1.5, 1.2), &data);
  Twist twist = Twist::Zero();
  twist[0] = 0.01;
  const Eigen::MatrixXd j = data.jacobian;
  const VectorXd expected = j.completeOrthogonalDecomposition().solve(twist);
  EXPECT_NEAR(JointSpeedForTipTwist(data.jacobian, twist), expected.lpNorm<Eigen::Infinity>(),
              1e-12);
  // Near the elbow singularity the same motion needs far larger speeds.
  ComputeForwardKinematics(ur10, Ur10Configuration(1e-5, 1.2), &data);
  EXPECT_GT(JointSpeedForTipTwist(data.jacobian, twist), 100.0);
  // A planar arm cannot move its tip along z at all.
  const RobotModel planar = test::LoadRobot("planar3");
  KinematicsData planar_data(planar);
  ComputeForwardKinematics(planar, Eigen::Vector3d(0.3, 0.8, -0.5), &planar_data);
  Twist up = Twist::Zero();
  up[2] = 0.01;
  EXPECT_TRUE(std::isinf(JointSpeedForTipTwist(planar_data.jacobian, up)));
}

TEST(JointSpeedTest, CholeskyAndSvdPathsAgreeWithThePseudoInverse) {
  // Approaching the elbow singularity moves from the Cholesky path to the SVD path; the
  // 7-joint Panda takes the Cholesky path with a wide J.
  Twist twist;
  twist << 0.01, -0.004, 0.002, 0.0, 0.01, 0.0;
  const RobotModel ur10 = test::LoadRobot("ur10");
  KinematicsData data(ur10);
  for (double offset = 0.5; offset > 1e-5; offset *= 0.3) {
    ComputeForwardKinematics(ur10, Ur10Configuration(offset, 1.2), &data);
    const Eigen::MatrixXd j = data.jacobian;
    const double expected =
        j.completeOrthogonalDecomposition().solve(twist).lpNorm<Eigen::Infinity>();
    EXPECT_NEAR(JointSpeedForTipTwist(data.jacobian, twist), expected, 1e-7 * expected)
        << "offset " << offset;
  }
  const RobotModel panda = test::LoadRobot("panda");
  KinematicsData panda_data(panda);
  std::mt19937 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    ComputeForwardKinematics(panda, test::RandomConfiguration(panda, &rng), &panda_data);
    const Eigen::MatrixXd j = panda_data.jacobian;
    const double expected =
        j.completeOrthogonalDecomposition().solve(twist).lpNorm<Eigen::Infinity>();
    EXPECT_NEAR(JointSpeedForTipTwist(panda_data.jacobian, twist), expected, 1e-9 * expected);
  }
}

TEST(ManipulabilityRowsTest, RoundTripsNames) {
  for (ManipulabilityRows rows : kAllRowSets) {
    ManipulabilityRows parsed = ManipulabilityRows::kAll;
    EXPECT_TRUE(ParseManipulabilityRows(ToString(rows), &parsed));
    EXPECT_EQ(parsed, rows);
  }
  ManipulabilityRows unused;
  EXPECT_FALSE(ParseManipulabilityRows("diagonal", &unused));
}

}  // namespace
}  // namespace manipopt
