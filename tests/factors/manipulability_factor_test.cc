// ManipulabilityFactor: the log-manipulability cost, its Jacobian at ordinary and near-singular
// points, on support and interpolated states, bundled points, and the shared kinematics.
#include <manipopt/factors/manipulability_factor.h>

#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include <manipopt/factors/end_effector_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/limit_factors.h>
#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

LimitHinge Hinge3() {
  LimitHinge h;
  h.lower.assign(6, -1.0);
  h.upper.assign(6, 1.0);
  h.sigma = 0.01;
  return h;
}

class ManipulabilityFactorTest : public ::testing::Test {
 protected:
  std::shared_ptr<KinematicsCache> cache_ = std::make_shared<KinematicsCache>(Ur10());
  ManipulabilityCost cost_{ManipulabilityRows::kAll, 0.35, 1e-3, 1e-4};
};

TEST_F(ManipulabilityFactorTest, ResidualIsTheLogCost) {
  const ManipulabilityFactor factor(cache_, cache_->AddSlot(), EvaluationPoint::Support(), cost_);
  const Eigen::VectorXd q = Ur10Q(1.5);
  KinematicsData data(cache_->model());
  ComputeForwardKinematics(cache_->model(), q, &data);
  const double m = Manipulability(data.jacobian, ManipulabilityRows::kAll);
  const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
  EXPECT_NEAR(r[0], std::log((0.35 + 1e-3) / (m + 1e-3)) / 1e-2, 1e-9);
}

TEST_F(ManipulabilityFactorTest, SupportJacobianAtOrdinaryAndNearSingularPoints) {
  std::mt19937 rng(20);
  for (ManipulabilityRows rows : {ManipulabilityRows::kAll, ManipulabilityRows::kTranslational,
                                  ManipulabilityRows::kRotational}) {
    ManipulabilityCost cost = cost_;
    cost.rows = rows;
    const ManipulabilityFactor factor(cache_, cache_->AddSlot(), EvaluationPoint::Support(), cost);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = test::RandomConfiguration(cache_->model(), &rng);
      ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Ones(6))});
    }
    for (double elbow : {1e-2, 1e-4}) {  // near-singular: m ~ 1e-3 and 1e-5
      ExpectJacobiansMatchNumeric(factor, {State(Ur10Q(elbow), Eigen::VectorXd::Zero(6))}, 1e-6);
    }
  }
}

TEST_F(ManipulabilityFactorTest, InterpolatedJacobianChainsThroughBothStates) {
  const ManipulabilityFactor factor(cache_, cache_->AddSlot(),
                                    EvaluationPoint::Interpolated(0.3, 1.0), cost_);
  std::mt19937 rng(21);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q0 = test::RandomConfiguration(cache_->model(), &rng);
    const Eigen::VectorXd q1 = test::RandomConfiguration(cache_->model(), &rng);
    ExpectJacobiansMatchNumeric(factor, {State(q0, 0.3 * Eigen::VectorXd::Ones(6)),
                                         State(q1, -0.2 * Eigen::VectorXd::Ones(6))});
  }
  // Both ends near the elbow singularity.
  ExpectJacobiansMatchNumeric(
      factor,
      {State(Ur10Q(1e-3), Eigen::VectorXd::Zero(6)), State(Ur10Q(-1e-3), Eigen::VectorXd::Zero(6))},
      1e-6);
}

TEST_F(ManipulabilityFactorTest, BundledPointsEqualSeparateFactors) {
  // One residual block for three interpolated points of an interval gives the residuals and
  // Jacobian rows of three single-point factors, and its Jacobian checks out numerically.
  std::vector<EvaluationPoint> points;
  std::vector<int> slots;
  for (double tau : {0.2, 0.5, 0.8}) {
    points.push_back(EvaluationPoint::Interpolated(tau, 1.0));
    slots.push_back(cache_->AddSlot());
  }
  const ManipulabilityFactor bundle(cache_, slots, points, cost_);
  ASSERT_EQ(bundle.num_residuals(), 3);
  std::mt19937 rng(22);
  const Eigen::VectorXd q0 = test::RandomConfiguration(cache_->model(), &rng);
  const Eigen::VectorXd q1 = test::RandomConfiguration(cache_->model(), &rng);
  const std::vector<std::vector<double>> blocks = {State(q0, 0.2 * Eigen::VectorXd::Ones(6)),
                                                   State(q1, -0.1 * Eigen::VectorXd::Ones(6))};
  const std::vector<double> together = Evaluate(bundle, blocks);
  for (int p = 0; p < 3; ++p) {
    const ManipulabilityFactor single(cache_, cache_->AddSlot(), points[p], cost_);
    EXPECT_NEAR(Evaluate(single, blocks)[0], together[p], 1e-12);
  }
  ExpectJacobiansMatchNumeric(bundle, blocks);
  const LimitFactor limits(LimitFactor::Quantity::kPosition, Hinge3(), points);
  const std::vector<std::vector<double>> outside = {std::vector<double>(12, 2.0),
                                                    std::vector<double>(12, -2.0)};
  EXPECT_EQ(limits.num_residuals(), 1);  // pooled (LimitFactorTest.PooledPoints)
  ExpectJacobiansMatchNumeric(limits, outside);
}

TEST_F(ManipulabilityFactorTest, FactorsOnOnePointShareItsKinematics) {
  const int slot = cache_->AddSlot();
  const ManipulabilityFactor a(cache_, slot, EvaluationPoint::Support(), cost_);
  const EndEffectorPositionFactor b(cache_, slot, EvaluationPoint::Support(),
                                    Eigen::Vector3d(0.5, 0.2, 0.4), 0.01);
  const std::vector<double> x = State(Ur10Q(1.0), Eigen::VectorXd::Zero(6));
  const long before = cache_->computations();
  Evaluate(a, {x});
  Evaluate(b, {x});
  Evaluate(a, {x});
  EXPECT_EQ(cache_->computations() - before, 1);
  std::vector<double> moved = x;
  moved[0] += 0.1;
  Evaluate(b, {moved});
  EXPECT_EQ(cache_->computations() - before, 2);  // a new θ is never served stale values
}

}  // namespace
}  // namespace manipopt::test
