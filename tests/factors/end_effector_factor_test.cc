// EndEffectorPositionFactor, EndEffectorPoseFactor and TipPathFactor: the tip errors and their
// Jacobians, at ordinary poses, near a rotation of π, at a singular configuration, with a free
// axis, on support and on interpolated points.
#include <manipopt/factors/end_effector_factor.h>

#include <cmath>
#include <memory>
#include <utility>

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

Eigen::Matrix3d Exp(const Eigen::Vector3d& phi) {
  return phi.norm() > 0 ? Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix()
                        : Eigen::Matrix3d::Identity();
}

TEST(RotationErrorTest, IsTheLogUpToPiAndItsJacobianIsTheInverseRightJacobian) {
  const Eigen::Matrix3d goal = Exp(Eigen::Vector3d(0.3, -0.2, 0.9));
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 0.7, -0.4).normalized();
  for (double angle : {0.0, 1e-6, 0.4, 2.0, M_PI - 1e-3, M_PI - 1e-7}) {
    const Eigen::Matrix3d rotation = goal * Exp(angle * axis);
    Eigen::Matrix3d jacobian;
    const Eigen::Vector3d phi = RotationError(rotation, goal, &jacobian);
    EXPECT_LT((phi - angle * axis).norm(), 1e-7) << angle;
    // dφ = J δ for a right perturbation R·exp([δ]×), by central differences.
    const double h = 1e-7;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d delta = h * Eigen::Vector3d::Unit(k);
      const Eigen::Vector3d numeric = (RotationError(rotation * Exp(delta), goal) -
                                       RotationError(rotation * Exp(-delta), goal)) /
                                      (2 * h);
      EXPECT_LT((numeric - jacobian.col(k)).norm(), 1e-5 * (1 + jacobian.norm())) << angle;
    }
  }
}

class EndEffectorPoseFactorTest : public ::testing::Test {
 protected:
  std::shared_ptr<KinematicsCache> cache_ = std::make_shared<KinematicsCache>(Ur10());
  // The goal: the tip pose at q, turned by `phi` (in the goal frame) and moved by 2 cm.
  std::pair<Eigen::Vector3d, Eigen::Quaterniond> GoalNear(const Eigen::VectorXd& q,
                                                          const Eigen::Vector3d& phi) const {
    KinematicsData data(cache_->model());
    ComputeForwardKinematics(cache_->model(), q, &data);
    const Eigen::Matrix3d goal = data.tip_pose.linear() * Exp(phi).transpose();
    return {data.tip_pose.translation() + Eigen::Vector3d(0.02, 0, 0), Eigen::Quaterniond(goal)};
  }
};

TEST_F(EndEffectorPoseFactorTest, ResidualIsPositionAndRotationLogWhitenedApart) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  const Eigen::Vector3d phi(0.1, -0.25, 0.2);
  const auto [position, orientation] = GoalNear(q, phi);
  const EndEffectorPoseFactor factor(cache_, cache_->AddSlot(), EvaluationPoint::Support(),
                                     position, orientation, FreeAxis::kNone, 0.01, 0.1);
  const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
  EXPECT_NEAR(r[0], -0.02 / 0.01, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r[3 + i], phi[i] / 0.1, 1e-9);
}

TEST_F(EndEffectorPoseFactorTest, JacobiansMatchOrdinaryNearPiSingularAndAtTheGoal) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.5, -0.3, 0.8).normalized();
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(6);
  for (double elbow : {1.2, 1e-4}) {  // ordinary, and the elbow-straight singularity
    const Eigen::VectorXd q = Ur10Q(elbow);
    // Up to 1 mrad from π: closer, the differencing steps would cross π, where φ flips to −φ
    // (the cost ½‖φ‖² does not jump).
    for (double angle : {0.0, 0.6, M_PI - 1e-2, M_PI - 1e-3}) {
      const auto [position, orientation] = GoalNear(q, angle * axis);
      for (FreeAxis free : {FreeAxis::kNone, FreeAxis::kZ, FreeAxis::kX}) {
        const EndEffectorPoseFactor factor(cache_, cache_->AddSlot(), EvaluationPoint::Support(),
                                           position, orientation, free, 0.01, 0.05);
        ExpectJacobiansMatchNumeric(factor, {State(q, rest)}, 1e-6);
      }
    }
  }
  // On an interpolated state between two support states.
  const auto [position, orientation] = GoalNear(Ur10Q(1.0), 0.4 * axis);
  const EndEffectorPoseFactor between(cache_, cache_->AddSlot(),
                                      EvaluationPoint::Interpolated(0.3, 1.0), position,
                                      orientation, FreeAxis::kNone, 0.01, 0.05);
  ExpectJacobiansMatchNumeric(
      between, {State(Ur10Q(1.2), Eigen::VectorXd::Constant(6, 0.1)), State(Ur10Q(0.8), rest)},
      1e-6);
}

TEST_F(EndEffectorPoseFactorTest, AFreeAxisIgnoresRotationAboutIt) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  // Turned about the tool's own z (in the goal frame): the z-free factor sees no rotation.
  const auto [position, orientation] = GoalNear(q, Eigen::Vector3d(0, 0, 1.3));
  const EndEffectorPoseFactor free_z(cache_, cache_->AddSlot(), EvaluationPoint::Support(),
                                     position, orientation, FreeAxis::kZ, 0.01, 0.05);
  const EndEffectorPoseFactor whole(cache_, cache_->AddSlot(), EvaluationPoint::Support(), position,
                                    orientation, FreeAxis::kNone, 0.01, 0.05);
  const std::vector<std::vector<double>> state = {State(q, Eigen::VectorXd::Zero(6))};
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(Evaluate(free_z, state)[i], 0.0, 1e-12);
  EXPECT_NEAR(Evaluate(whole, state)[5], 1.3 / 0.05, 1e-9);
  EXPECT_THROW(
      EndEffectorPoseFactor(cache_, cache_->AddSlot(), EvaluationPoint::Support(), position,
                            Eigen::Quaterniond(0, 0, 0, 0), FreeAxis::kNone, 0.01, 0.05),
      std::invalid_argument);
}

// TipPathFactor: one target per point, the residuals of the position or pose factor at each.
class TipPathFactorTest : public EndEffectorPoseFactorTest {
 protected:
  // The targets at the interval's points: the tip where `q` puts it, moved by a few mm per point
  // and, for a pose, turned by `angle` about a fixed axis.
  std::vector<TipTarget> Targets(const Eigen::VectorXd& q, int count, bool oriented,
                                 double angle) const {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.5, -0.3, 0.8).normalized();
    std::vector<TipTarget> targets;
    for (int k = 0; k < count; ++k) {
      const auto [position, orientation] = GoalNear(q, (angle + 0.05 * k) * axis);
      TipTarget target;
      target.position = position + Eigen::Vector3d(0, 0.003 * k, 0);
      if (oriented) target.orientation = orientation;
      targets.push_back(target);
    }
    return targets;
  }
};

TEST_F(TipPathFactorTest, ResidualsAreThoseOfThePositionAndPoseFactorsAtEachPoint) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  const std::vector<std::vector<double>> state = {State(q, Eigen::VectorXd::Zero(6))};
  for (bool oriented : {false, true}) {
    const TipTarget target = Targets(q, 1, oriented, 0.4).front();
    const TipPathFactor path(cache_, {cache_->AddSlot()}, {EvaluationPoint::Support()}, {target},
                             0.01, 0.05);
    const std::vector<double> r = Evaluate(path, state);
    if (oriented) {
      const EndEffectorPoseFactor pose(cache_, cache_->AddSlot(), EvaluationPoint::Support(),
                                       target.position, *target.orientation, FreeAxis::kNone, 0.01,
                                       0.05);
      EXPECT_EQ(r, Evaluate(pose, state));
    } else {
      const EndEffectorPositionFactor position(cache_, cache_->AddSlot(),
                                               EvaluationPoint::Support(), target.position, 0.01);
      EXPECT_EQ(r, Evaluate(position, state));
    }
  }
}

TEST_F(TipPathFactorTest, JacobiansMatchOnSupportAndInterpolatedPointsOrdinaryAndSingular) {
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(6);
  for (double elbow : {1.2, 1e-4}) {  // ordinary, and the elbow-straight singularity
    const Eigen::VectorXd q = Ur10Q(elbow);
    for (bool oriented : {false, true}) {
      for (double angle : {0.3, M_PI - 1e-2}) {
        std::vector<TipTarget> targets = Targets(q, 3, oriented, angle);
        const TipPathFactor support(cache_, {cache_->AddSlot()}, {EvaluationPoint::Support()},
                                    {targets.front()}, 0.01, 0.05);
        ExpectJacobiansMatchNumeric(support, {State(q, rest)}, 1e-6);
        // Three interpolated points of one interval, in one residual block.
        const TipPathFactor interval(
            cache_, {cache_->AddSlot(), cache_->AddSlot(), cache_->AddSlot()},
            {EvaluationPoint::Interpolated(0.25, 1.0), EvaluationPoint::Interpolated(0.5, 1.0),
             EvaluationPoint::Interpolated(0.75, 1.0)},
            targets, 0.01, 0.05);
        EXPECT_EQ(interval.num_residuals(), oriented ? 18 : 9);
        ExpectJacobiansMatchNumeric(
            interval,
            {State(q, Eigen::VectorXd::Constant(6, 0.1)), State(Ur10Q(elbow + 0.2), rest)}, 1e-6);
        if (!oriented) continue;
        for (TipTarget& target : targets) target.free_axis = FreeAxis::kZ;
        const TipPathFactor free_z(
            cache_, {cache_->AddSlot(), cache_->AddSlot(), cache_->AddSlot()},
            {EvaluationPoint::Interpolated(0.25, 1.0), EvaluationPoint::Interpolated(0.5, 1.0),
             EvaluationPoint::Interpolated(0.75, 1.0)},
            targets, 0.01, 0.05);
        ExpectJacobiansMatchNumeric(free_z, {State(q, rest), State(Ur10Q(elbow + 0.2), rest)},
                                    1e-6);
      }
    }
  }
}

TEST_F(TipPathFactorTest, RefusesMixedTargetsAndBadSigmas) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  std::vector<TipTarget> mixed = Targets(q, 2, true, 0.3);
  mixed[1].orientation.reset();
  const std::vector<EvaluationPoint> two = {EvaluationPoint::Interpolated(0.3, 1.0),
                                            EvaluationPoint::Interpolated(0.6, 1.0)};
  EXPECT_THROW(
      TipPathFactor(cache_, {cache_->AddSlot(), cache_->AddSlot()}, two, mixed, 0.01, 0.05),
      std::invalid_argument);
  const std::vector<TipTarget> fine = Targets(q, 2, false, 0.0);
  EXPECT_THROW(TipPathFactor(cache_, {cache_->AddSlot(), cache_->AddSlot()}, two, fine, 0.0, 0.05),
               std::invalid_argument);
  EXPECT_THROW(
      TipPathFactor(cache_, {cache_->AddSlot(), cache_->AddSlot()}, two, {fine[0]}, 0.01, 0.05),
      std::invalid_argument);
}

}  // namespace
}  // namespace manipopt::test
