// Every factor's Evaluate (residuals and Jacobians, support and interpolated points) must not
// touch the heap once its workspace exists: compiled with EIGEN_RUNTIME_NO_MALLOC together with
// the factor and kinematics sources (no_allocation_test), so any Eigen allocation while the
// guard is off aborts the test.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/factors/end_effector_factor.h>
#include <manipopt/factors/gp_prior_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/limit_factors.h>
#include <manipopt/factors/manipulability_factor.h>
#include <manipopt/factors/obstacle_factor.h>
#include <manipopt/factors/state_prior_factor.h>
#include "test_support.h"

namespace manipopt {
namespace {

TEST(NoAllocationTest, FactorEvaluation) {
  auto robot = std::make_shared<const RobotModel>(test::LoadRobot("ur10"));
  auto cache = std::make_shared<KinematicsCache>(robot);
  const EvaluationPoint support = EvaluationPoint::Support();
  const EvaluationPoint between = EvaluationPoint::Interpolated(0.3, 1.0);
  LimitHinge hinge;
  hinge.lower.assign(6, -0.2);
  hinge.upper.assign(6, 0.2);  // exceeded: the hinges are active
  const std::shared_ptr<const CollisionScene> scene =
      test::BallScene(*robot, test::LoadGeometry(*robot, "ur10"));
  ObstacleHinge obstacle;
  obstacle.epsilon = 0.2;

  std::vector<std::unique_ptr<ceres::CostFunction>> factors;
  factors.emplace_back(new GpPriorFactor(0.5, Eigen::MatrixXd::Identity(6, 6)));
  factors.emplace_back(
      new StatePriorFactor(Eigen::VectorXd::Zero(12), Eigen::VectorXd::Constant(12, 0.1)));
  const ManipulabilityCost cost{ManipulabilityRows::kAll, 0.35, 1e-3, 1e-4};
  for (const EvaluationPoint& point : {support, between}) {
    factors.emplace_back(new ManipulabilityFactor(cache, cache->AddSlot(), point, cost));
    factors.emplace_back(
        new EndEffectorPositionFactor(cache, cache->AddSlot(), point, {0.5, 0.2, 0.4}, 0.01));
    TipTarget pose;
    pose.position = {0.5, 0.2, 0.4};
    pose.orientation = Eigen::Quaterniond(0.3, 0.5, -0.2, 0.7).normalized();
    factors.emplace_back(new TipPathFactor(cache, {cache->AddSlot()}, {point}, {pose}, 0.01, 0.05));
    factors.emplace_back(new LimitFactor(LimitFactor::Quantity::kPosition, hinge, {point}));
    factors.emplace_back(new LimitFactor(LimitFactor::Quantity::kVelocity, hinge, {point}));
    factors.emplace_back(new ObstacleFactor(cache, {cache->AddSlot()}, {point}, scene, obstacle));
  }

  std::vector<std::vector<double>> states(2, std::vector<double>(12));
  for (int k = 0; k < 12; ++k) {
    states[0][k] = 0.4 + 0.1 * k;
    states[1][k] = -0.3 + 0.07 * k;
  }
  std::vector<double> residuals(64), jacobian0(64 * 12), jacobian1(64 * 12);
  double sum = 0.0;
  for (const auto& factor : factors) {
    const bool two = factor->parameter_block_sizes().size() == 2;
    const double* parameters[] = {states[0].data(), states[1].data()};
    double* jacobians[] = {jacobian0.data(), two ? jacobian1.data() : nullptr};
    ASSERT_LE(factor->num_residuals(), 64);
    ASSERT_TRUE(factor->Evaluate(parameters, residuals.data(), jacobians));  // warm-up
    for (int trial = 0; trial < 3; ++trial) {
      states[0][0] += 0.01;  // a new θ: the kinematics are recomputed
      Eigen::internal::set_is_malloc_allowed(false);
      const bool ok = factor->Evaluate(parameters, residuals.data(), jacobians);
      Eigen::internal::set_is_malloc_allowed(true);
      ASSERT_TRUE(ok);
      sum += residuals[0] + jacobian0[0];
    }
  }
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace manipopt
