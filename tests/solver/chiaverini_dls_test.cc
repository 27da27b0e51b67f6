// The Chiaverini DLS baseline: its pseudo-inverse against the formula's limits, and the
// controller reaching targets within the speed limit, from ordinary and singular starts.
#include <manipopt/solver/baselines/chiaverini_dls.h>

#include <cmath>

#include <gtest/gtest.h>

#include <manipopt/kinematics/kinematics.h>
#include "test_support.h"

namespace manipopt {
namespace {

TEST(ChiaveriniDlsTest, PseudoInverseIsExactAwayFromSingularitiesAndBoundedAtThem) {
  DlsOptions options;
  Eigen::MatrixXd j(3, 6);
  j << 1, 0, 0.3, 0, 0.2, 0, 0, 1, 0, 0.4, 0, 0.1, 0.2, 0, 1, 0, 0.5, 0.3;
  // Well conditioned, β = 0: the Moore–Penrose pseudo-inverse.
  const Eigen::MatrixXd pinv = j.completeOrthogonalDecomposition().pseudoInverse();
  EXPECT_LT((FilteredDampedPseudoInverse(j, options) - pinv).norm(), 1e-12);
  // A rank-deficient block: finite, and bounded by 1/(2λ_max) in the lost direction's gain.
  Eigen::MatrixXd singular = j;
  singular.row(2) = singular.row(0);
  const Eigen::MatrixXd damped = FilteredDampedPseudoInverse(singular, options);
  EXPECT_TRUE(damped.allFinite());
  EXPECT_LE(damped.norm(), 1e3);
  // Just below ε the filter damps, just above it does not: the gain is continuous across.
  Eigen::MatrixXd near = j;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd s = svd.singularValues();
  for (double target : {options.epsilon * 1.0001, options.epsilon * 0.9999}) {
    s[2] = target;
    near = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
    const Eigen::VectorXd gain = svd.matrixV().col(2).transpose() *
                                 FilteredDampedPseudoInverse(near, options) *
                                 Eigen::MatrixXd(svd.matrixU()).col(2);
    EXPECT_NEAR(std::abs(gain[0]), 1.0 / options.epsilon, 0.01 / options.epsilon) << target;
  }
}

TEST(ChiaveriniDlsTest, ReachesTargetsWithinTheSpeedLimitFromOrdinaryAndSingularStarts) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(6, M_PI / 3);
  Eigen::VectorXd ordinary(6), singular(6);
  ordinary << 0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4;
  singular << 0.3, -1.2, 0.0, -1.9, -1.5707963, 0.4;  // elbow straight
  const DlsOptions options;
  for (const Eigen::VectorXd& start : {ordinary, singular}) {
    const ControllerRun run =
        RunChiaveriniDls(ur10, start, Eigen::Vector3d(0.5, 0.6, 0.4), v_max, options);
    EXPECT_TRUE(run.reached) << "tip error " << run.tip_error;
    EXPECT_EQ(run.positions.size(), run.velocities.size());
    for (const Eigen::VectorXd& v : run.velocities) {
      ASSERT_TRUE(v.allFinite());
      ASSERT_LE(v.lpNorm<Eigen::Infinity>(), M_PI / 3 + 1e-12);
    }
    for (const Eigen::VectorXd& q : run.positions) ASSERT_TRUE(ur10.WithinLimits(q));
    // Deterministic.
    const ControllerRun again =
        RunChiaveriniDls(ur10, start, Eigen::Vector3d(0.5, 0.6, 0.4), v_max, options);
    EXPECT_EQ(again.positions.back(), run.positions.back());
  }
  // An unreachable target uses up the budget and says so.
  DlsOptions short_budget = options;
  short_budget.loop.max_steps = 50;
  const ControllerRun far =
      RunChiaveriniDls(ur10, ordinary, Eigen::Vector3d(3, 0, 0.5), v_max, short_budget);
  EXPECT_FALSE(far.reached);
  EXPECT_EQ(far.positions.size(), 51u);
}

}  // namespace
}  // namespace manipopt
