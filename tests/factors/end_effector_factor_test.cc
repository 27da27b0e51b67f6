// EndEffectorPositionFactor: the tip position error and its Jacobian.
#include <manipopt/factors/end_effector_factor.h>

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <manipopt/factors/kinematics_cache.h>
#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

TEST(EndEffectorPositionFactorTest, ResidualAndJacobian) {
  auto cache = std::make_shared<KinematicsCache>(Ur10());
  const Eigen::Vector3d goal(0.6, 0.3, 0.5);
  const EndEffectorPositionFactor factor(cache, cache->AddSlot(), EvaluationPoint::Support(), goal,
                                         0.01);
  const Eigen::VectorXd q = Ur10Q(1.2);
  KinematicsData data(cache->model());
  ComputeForwardKinematics(cache->model(), q, &data);
  const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
  EXPECT_NEAR(r[1], (data.tip_pose.translation().y() - 0.3) / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))});
  ExpectJacobiansMatchNumeric(factor, {State(Ur10Q(1e-4), Eigen::VectorXd::Zero(6))});
}

}  // namespace
}  // namespace manipopt::test
