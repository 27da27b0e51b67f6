// The ceres::CostFunction contract every factor keeps: any subset of Jacobian blocks may be
// asked for (Ceres passes null for constant blocks), and each requested block equals the one a
// full evaluation gives; and every constructor refuses arguments it cannot work with.
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Evaluates with only the blocks in `wanted` requested; returns residuals and the Jacobians
// (empty for blocks not requested).
struct Evaluation {
  std::vector<double> residuals;
  std::vector<std::vector<double>> jacobians;
};
Evaluation EvaluateWith(const ceres::CostFunction& cost,
                        const std::vector<std::vector<double>>& blocks,
                        const std::vector<bool>& wanted) {
  Evaluation e;
  e.residuals.assign(cost.num_residuals(), 0.0);
  std::vector<const double*> parameters;
  std::vector<double*> jacobians;
  e.jacobians.resize(blocks.size());
  for (size_t b = 0; b < blocks.size(); ++b) {
    parameters.push_back(blocks[b].data());
    if (wanted[b]) e.jacobians[b].assign(cost.num_residuals() * blocks[b].size(), kNaN);
    jacobians.push_back(wanted[b] ? e.jacobians[b].data() : nullptr);
  }
  EXPECT_TRUE(cost.Evaluate(parameters.data(), e.residuals.data(), jacobians.data()));
  return e;
}

void ExpectAnySubsetOfJacobiansMatches(const ceres::CostFunction& cost,
                                       const std::vector<std::vector<double>>& blocks) {
  const size_t count = blocks.size();
  const Evaluation full = EvaluateWith(cost, blocks, std::vector<bool>(count, true));
  for (unsigned mask = 0; mask < (1u << count); ++mask) {
    std::vector<bool> wanted(count);
    for (size_t b = 0; b < count; ++b) wanted[b] = mask & (1u << b);
    const Evaluation partial = EvaluateWith(cost, blocks, wanted);
    EXPECT_EQ(partial.residuals, full.residuals) << "mask " << mask;
    for (size_t b = 0; b < count; ++b) {
      if (wanted[b]) {
        EXPECT_EQ(partial.jacobians[b], full.jacobians[b]) << "mask " << mask;
      }
    }
  }
  // And no Jacobian at all (jacobians == nullptr).
  std::vector<double> residuals(cost.num_residuals());
  std::vector<const double*> parameters;
  for (const auto& block : blocks) parameters.push_back(block.data());
  ASSERT_TRUE(cost.Evaluate(parameters.data(), residuals.data(), nullptr));
  EXPECT_EQ(residuals, full.residuals);
}

std::vector<double> State(double position, double velocity, int n = 6) {
  std::vector<double> x(2 * n);
  for (int j = 0; j < n; ++j) {
    x[j] = position + 0.1 * j;
    x[n + j] = velocity - 0.05 * j;
  }
  return x;
}

class FactorContractTest : public ::testing::Test {
 protected:
  std::shared_ptr<const RobotModel> robot_ =
      std::make_shared<const RobotModel>(test::LoadRobot("ur10"));
  std::shared_ptr<KinematicsCache> cache_ = std::make_shared<KinematicsCache>(robot_);
  ManipulabilityCost cost_{ManipulabilityRows::kAll, 0.35, 1e-3, 1e-4};
  // A point between two states (two parameter blocks) and the states themselves.
  EvaluationPoint between_ = EvaluationPoint::Interpolated(0.3, 1.0);
  std::vector<std::vector<double>> two_ = {State(0.4, 0.3), State(-0.2, -0.4)};

  LimitHinge Hinge(double bound) const {
    LimitHinge hinge;
    hinge.lower.assign(6, -bound);
    hinge.upper.assign(6, bound);
    hinge.sigma = 0.01;
    return hinge;
  }
  std::shared_ptr<const CollisionScene> Scene() const {
    return test::BallScene(*robot_, test::LoadGeometry(*robot_, "ur10"));
  }
};

TEST_F(FactorContractTest, EveryFactorServesAnySubsetOfJacobianBlocks) {
  ExpectAnySubsetOfJacobiansMatches(GpPriorFactor(0.5, 2.0 * Eigen::MatrixXd::Identity(6, 6)),
                                    two_);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(12), sigma = Eigen::VectorXd::Constant(12, 0.1);
  ExpectAnySubsetOfJacobiansMatches(StatePriorFactor(mean, sigma), {two_[0]});
  ExpectAnySubsetOfJacobiansMatches(
      ManipulabilityFactor(cache_, cache_->AddSlot(), between_, cost_), two_);
  ExpectAnySubsetOfJacobiansMatches(
      ManipulabilityFactor(cache_, cache_->AddSlot(), EvaluationPoint::Support(), cost_),
      {two_[0]});
  ExpectAnySubsetOfJacobiansMatches(
      EndEffectorPositionFactor(cache_, cache_->AddSlot(), between_, {0.5, 0.2, 0.4}, 0.01), two_);
  // Hinges active (bounds of ±0.3 rad and ±0.2 rad/s are exceeded by the states).
  for (LimitFactor::Quantity quantity :
       {LimitFactor::Quantity::kPosition, LimitFactor::Quantity::kVelocity}) {
    ExpectAnySubsetOfJacobiansMatches(LimitFactor(quantity, Hinge(0.2), {between_}), two_);
  }
  ExpectAnySubsetOfJacobiansMatches(AccelerationLimitFactor(Hinge(0.2), 0.5), two_);
  ExpectAnySubsetOfJacobiansMatches(
      EndEffectorPoseFactor(cache_, cache_->AddSlot(), between_, {0.5, 0.2, 0.4},
                            Eigen::Quaterniond(0.3, 0.5, -0.2, 0.7), FreeAxis::kNone, 0.01, 0.05),
      two_);
  TipTarget pose;
  pose.position = {0.5, 0.2, 0.4};
  pose.orientation = Eigen::Quaterniond(0.3, 0.5, -0.2, 0.7).normalized();
  ExpectAnySubsetOfJacobiansMatches(
      TipPathFactor(cache_, {cache_->AddSlot()}, {between_}, {pose}, 0.01, 0.05), two_);
  ObstacleHinge hinge;
  hinge.epsilon = 0.2;
  hinge.sigma = 0.01;
  ExpectAnySubsetOfJacobiansMatches(
      ObstacleFactor(cache_, {cache_->AddSlot()}, {between_}, Scene(), hinge), two_);
}

TEST_F(FactorContractTest, ConstructorsRefuseWhatTheyCannotUse) {
  const Eigen::MatrixXd qc = Eigen::MatrixXd::Identity(6, 6);
  EXPECT_THROW(GpPriorFactor(0.0, qc), std::invalid_argument);
  EXPECT_THROW(GpPriorFactor(-1.0, qc), std::invalid_argument);
  EXPECT_THROW(GpPriorFactor(kNaN, qc), std::invalid_argument);
  EXPECT_THROW(GpPriorFactor(0.5, Eigen::MatrixXd()), std::invalid_argument);
  EXPECT_THROW(GpPriorFactor(0.5, Eigen::MatrixXd::Identity(6, 5)), std::invalid_argument);
  EXPECT_THROW(GpPriorFactor(0.5, -qc), std::invalid_argument);  // not positive definite
  Eigen::MatrixXd asymmetric = qc;
  asymmetric(0, 1) = 0.5;
  EXPECT_THROW(GpPriorFactor(0.5, asymmetric), std::invalid_argument);

  const int slot = cache_->AddSlot();
  const EvaluationPoint support = EvaluationPoint::Support();
  const Eigen::Vector3d goal(0.5, 0.2, 0.4);
  for (double sigma : {0.0, -0.01, kNaN, std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(EndEffectorPositionFactor(cache_, slot, support, goal, sigma),
                 std::invalid_argument);
  }
  EXPECT_THROW(EndEffectorPositionFactor(cache_, slot, support, {kNaN, 0, 0}, 0.01),
               std::invalid_argument);
  EXPECT_THROW(EndEffectorPositionFactor(nullptr, 0, support, goal, 0.01), std::invalid_argument);
  EXPECT_THROW(EndEffectorPositionFactor(cache_, 1000, support, goal, 0.01), std::invalid_argument);

  for (auto broken :
       {&ManipulabilityCost::covariance, &ManipulabilityCost::m_max, &ManipulabilityCost::c}) {
    ManipulabilityCost cost = cost_;
    cost.*broken = 0.0;
    EXPECT_THROW(ManipulabilityFactor(cache_, slot, support, cost), std::invalid_argument);
    cost.*broken = kNaN;
    EXPECT_THROW(ManipulabilityFactor(cache_, slot, support, cost), std::invalid_argument);
  }
  EXPECT_THROW(ManipulabilityFactor(nullptr, 0, support, cost_), std::invalid_argument);
  EXPECT_THROW(ManipulabilityFactor(cache_, -1, support, cost_), std::invalid_argument);

  LimitHinge hinge = Hinge(1.0);
  hinge.sigma = 0.0;
  EXPECT_THROW(LimitFactor(LimitFactor::Quantity::kPosition, hinge, {support}),
               std::invalid_argument);
  hinge = Hinge(1.0);
  hinge.upper.pop_back();
  EXPECT_THROW(LimitFactor(LimitFactor::Quantity::kPosition, hinge, {support}),
               std::invalid_argument);

  ObstacleHinge obstacle;
  obstacle.sigma = 0.01;
  EXPECT_THROW(ObstacleFactor(cache_, {slot}, {support}, nullptr, obstacle), std::invalid_argument);
  EXPECT_THROW(ObstacleFactor(nullptr, {slot}, {support}, Scene(), obstacle),
               std::invalid_argument);
  obstacle.sigma = 0.0;
  EXPECT_THROW(ObstacleFactor(cache_, {slot}, {support}, Scene(), obstacle), std::invalid_argument);

  EXPECT_THROW(StatePriorFactor(Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4)),
               std::invalid_argument);
}

}  // namespace
}  // namespace manipopt
