// Every factor's analytic Jacobian against numerical differentiation: at ordinary points, near
// singular configurations, and on both sides of each hinge; plus what each residual means.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include <manipopt/factors/end_effector_factor.h>
#include <manipopt/factors/gp_prior_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/limit_factors.h>
#include <manipopt/factors/manipulability_factor.h>
#include <manipopt/factors/obstacle_factor.h>
#include <manipopt/factors/state_prior_factor.h>
#include "factors/factor_test_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using test::ExpectJacobiansMatchNumeric;

std::vector<double> State(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  std::vector<double> x(q.data(), q.data() + q.size());
  x.insert(x.end(), v.data(), v.data() + v.size());
  return x;
}

std::vector<double> Evaluate(const ceres::CostFunction& cost,
                             const std::vector<std::vector<double>>& blocks) {
  std::vector<const double*> pointers;
  for (const auto& b : blocks) pointers.push_back(b.data());
  std::vector<double> r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(pointers.data(), r.data(), nullptr));
  return r;
}

std::shared_ptr<const RobotModel> Ur10() {
  return std::make_shared<const RobotModel>(test::LoadRobot("ur10"));
}

Eigen::VectorXd Ur10Q(double elbow) {
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, elbow, -1.3, 1.2, 0.7;
  return q;
}

TEST(GpPriorFactorTest, ResidualIsWhitenedErrorAndJacobiansMatch) {
  const Eigen::MatrixXd qc = 1e5 * Eigen::MatrixXd::Identity(3, 3);
  const GpPriorFactor factor(0.1, qc);
  const std::vector<double> x1 = {2, -5, 7, -1, 2, -9}, x2 = {-8, 4, -8, 3, -4, 7};
  const std::vector<double> r = Evaluate(factor, {x1, x2});
  double cost = 0.0;
  for (double ri : r) cost += 0.5 * ri * ri;
  EXPECT_NEAR(cost, 2.44252e6 / 1e5, 1e-4);
  ExpectJacobiansMatchNumeric(factor, {x1, x2});
}

TEST(StatePriorFactorTest, ConstrainsOnlyGivenComponents) {
  Eigen::VectorXd mean(4), sigma(4);
  mean << 1, 2, 0, 0;
  sigma << 0.1, 0.1, INFINITY, 0.5;  // position both joints, velocity of joint 2 only
  const StatePriorFactor factor(mean, sigma);
  EXPECT_EQ(factor.num_residuals(), 3);
  const std::vector<double> x = {1.5, 2.0, 9.0, -1.0};
  const std::vector<double> r = Evaluate(factor, {x});
  EXPECT_NEAR(r[0], 5.0, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], -2.0, 1e-12);
  ExpectJacobiansMatchNumeric(factor, {x});
}

// Limits for six joints, tight enough that ±2 rad violates them.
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

LimitHinge Hinge() {
  LimitHinge h;
  h.lower = {-1.0, -2.0, -INFINITY};
  h.upper = {1.0, 0.5, INFINITY};
  h.margin = 0.1;
  h.sigma = 0.01;
  return h;
}

TEST(LimitFactorTest, JointHingeOnBothSidesAndInside) {
  const LimitFactor factor(LimitFactor::Quantity::kPosition, Hinge(), {EvaluationPoint::Support()});
  // Joint 1 below lo+μ, joint 2 above hi−μ, joint 3 unlimited.
  // One residual: ‖c‖/σ, so the cost is Σ_j ½c_j²/σ² as with one residual per joint.
  EXPECT_EQ(factor.num_residuals(), 1);
  const std::vector<double> outside = {-0.95, 0.45, 100.0, 5, 5, 5};
  std::vector<double> r = Evaluate(factor, {outside});
  EXPECT_NEAR(r[0], std::hypot(0.05, 0.05) / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {outside});
  const std::vector<double> below_only = {-0.95, 0.0, 0.0, 5, 5, 5};
  EXPECT_NEAR(Evaluate(factor, {below_only})[0], 0.05 / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {below_only});
  const std::vector<double> above_only = {0.0, 0.45, 0.0, 5, 5, 5};
  EXPECT_NEAR(Evaluate(factor, {above_only})[0], 0.05 / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {above_only});
  const std::vector<double> inside = {0.2, -1.0, 3.0, 5, 5, 5};
  r = Evaluate(factor, {inside});
  EXPECT_EQ(r[0], 0.0);
  ExpectJacobiansMatchNumeric(factor, {inside});
  const std::vector<double> far_below = {-3.0, -5.0, 0.0, 0, 0, 0};
  ExpectJacobiansMatchNumeric(factor, {far_below});
}

TEST(LimitFactorTest, VelocityHingeOnBothSidesAndInterpolated) {
  const LimitFactor support(LimitFactor::Quantity::kVelocity, Hinge(),
                            {EvaluationPoint::Support()});
  const std::vector<double> fast = {0, 0, 0, 1.5, -2.5, 7.0};
  const std::vector<double> r = Evaluate(support, {fast});
  EXPECT_NEAR(r[0], std::hypot(0.6, 0.6) / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(support, {fast});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, 0.2, -0.3, 1.0}});

  const LimitFactor interpolated(LimitFactor::Quantity::kVelocity, Hinge(),
                                 {EvaluationPoint::Interpolated(0.4, 1.0)});
  const LimitFactor joint_interpolated(LimitFactor::Quantity::kPosition, Hinge(),
                                       {EvaluationPoint::Interpolated(0.4, 1.0)});
  const std::vector<double> x0 = {-2.0, 1.0, 0.0, 3.0, -1.0, 0.0};
  const std::vector<double> x1 = {2.0, 0.0, 1.0, -3.0, 2.0, 0.5};
  ExpectJacobiansMatchNumeric(interpolated, {x0, x1});
  ExpectJacobiansMatchNumeric(joint_interpolated, {x0, x1});
  const std::vector<double> slow0 = {0.1, 0.1, 0.0, 0.1, 0.1, 0.0};
  ExpectJacobiansMatchNumeric(interpolated, {slow0, slow0});
}

TEST(LimitFactorTest, PooledPointsKeepThePerPointCost) {
  // Joint limits pool an interval's points into one residual R, with ½R² = Σ_p ½r_p² of
  // single-point factors. Three interpolated points of a rest-to-rest interval θ: 0 → P on
  // joint 1 (limits ±0.9 with the margin): inside (R = 0), one point over, all three below.
  std::vector<EvaluationPoint> points;
  for (double tau : {0.2, 0.5, 0.8}) points.push_back(EvaluationPoint::Interpolated(tau, 1.0));
  const LimitFactor pooled(LimitFactor::Quantity::kPosition, Hinge(), points);
  ASSERT_EQ(pooled.num_residuals(), 1);
  const std::vector<int> expected_active = {0, 1, 3};
  const std::vector<double> ends = {0.5, 1.5, -10.0};
  for (size_t k = 0; k < ends.size(); ++k) {
    const std::vector<std::vector<double>> blocks = {std::vector<double>(6, 0.0),
                                                     {ends[k], 0.0, 0.0, 0.0, 0.0, 0.0}};
    double squares = 0.0;
    int active = 0;
    for (const EvaluationPoint& p : points) {
      const double r =
          Evaluate(LimitFactor(LimitFactor::Quantity::kPosition, Hinge(), {p}), blocks)[0];
      squares += r * r;
      active += r > 0.0;
    }
    EXPECT_EQ(active, expected_active[k]);
    EXPECT_NEAR(Evaluate(pooled, blocks)[0], std::sqrt(squares), 1e-9 * (1.0 + squares));
    ExpectJacobiansMatchNumeric(pooled, blocks);
  }
  // Speed limits keep one row per point.
  EXPECT_EQ(LimitFactor(LimitFactor::Quantity::kVelocity, Hinge(), points).num_residuals(), 3);
}

// Obstacle hinge: a sphere placed beside the forearm capsule at a chosen clearance.
class ObstacleFactorTest : public ::testing::Test {
 protected:
  // The scene with one sphere (radius 0.1) `gap` metres from the forearm's surface at q.
  std::shared_ptr<const CollisionScene> SceneWithGap(const Eigen::VectorXd& q, double gap) {
    auto scene = std::make_shared<CollisionScene>();
    scene->bodies = BodiesFromUrdf(*robot_);
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, q, &data);
    for (const RobotBody& body : scene->bodies) {
      if (body.name != "forearm_link") continue;
      const Eigen::Isometry3d pose = BodyPose(*robot_, data, body);
      // Off the capsule's middle, along its local x: clearance = offset − 0.06 − 0.1.
      const Eigen::Vector3d centre = pose * Eigen::Vector3d(0.06 + 0.1 + gap, 0.0, 0.05);
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = centre;
      scene->obstacles.emplace_back("ball", Shape::Sphere(0.1), at);
    }
    return scene;
  }
  int BodyIndex(const CollisionScene& scene, const std::string& name) {
    for (size_t b = 0; b < scene.bodies.size(); ++b) {
      if (scene.bodies[b].name == name) return static_cast<int>(b);
    }
    return -1;
  }

  // Each body's hinge max(0, ε − d)/σ, from its clearance computed apart from the factor.
  std::vector<double> BodyHinges(const CollisionScene& scene, const Eigen::VectorXd& q,
                                 const ObstacleHinge& hinge) const {
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, q, &data);
    std::vector<BodyClearance> clearances;
    ComputeClearances(*robot_, data, scene.bodies, scene.obstacles, hinge.epsilon, &clearances);
    std::vector<double> hinges;
    for (const BodyClearance& c : clearances) {
      hinges.push_back(std::max(0.0, hinge.epsilon - c.distance) / hinge.sigma);
    }
    return hinges;
  }
  // Rows = the largest hinges, largest first, then the rest pooled as (Σ h²)^½.
  static void ExpectRowsHoldTheHinges(const std::vector<double>& rows, std::vector<double> hinges) {
    ASSERT_EQ(rows.size(), static_cast<size_t>(kObstacleRowsPerPoint));
    std::sort(hinges.begin(), hinges.end(), std::greater<double>());
    double rest = 0.0;
    for (size_t k = kObstacleRowsPerPoint - 1; k < hinges.size(); ++k)
      rest += hinges[k] * hinges[k];
    for (int k = 0; k + 1 < kObstacleRowsPerPoint; ++k) {
      EXPECT_NEAR(rows[k], hinges[k], 1e-7 * (1.0 + hinges[k]));
    }
    EXPECT_NEAR(rows.back(), std::sqrt(rest), 1e-7 * (1.0 + std::sqrt(rest)));
  }

  std::shared_ptr<const RobotModel> robot_ = Ur10();
  ObstacleHinge hinge_{0.1, 0.01};
};

TEST_F(ObstacleFactorTest, HingeIsZeroWhenClearAndLinearInside) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  for (double gap : {0.3, 0.05, -0.03, -0.12}) {  // clear, inside ε, penetrating, core inside
    auto cache = std::make_shared<KinematicsCache>(robot_);
    const auto scene = SceneWithGap(q, gap);
    const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()}, scene,
                                hinge_);
    // The UR10's seven bodies in three rows: the two largest hinges, then the rest pooled.
    ASSERT_EQ(factor.num_residuals(), kObstacleRowsPerPoint);
    const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
    const std::vector<double> hinges = BodyHinges(*scene, q, hinge_);
    const double expected = gap < hinge_.epsilon ? (hinge_.epsilon - gap) / hinge_.sigma : 0.0;
    EXPECT_NEAR(hinges[BodyIndex(*scene, "forearm_link")], expected, 1e-7) << "gap " << gap;
    ExpectRowsHoldTheHinges(r, hinges);
  }
}

// More hinges act than there are rows (ε = 1.5 m reaches every body): the pooled row keeps the
// cost, and its Jacobian is still the exact derivative.
TEST_F(ObstacleFactorTest, PooledRowKeepsCostAndGradientWhenManyHingesAct) {
  const ObstacleHinge wide{1.5, 0.01};
  for (double elbow : {1.2, 1e-4}) {
    const Eigen::VectorXd q = Ur10Q(elbow);
    auto cache = std::make_shared<KinematicsCache>(robot_);
    const auto scene = SceneWithGap(q, 0.02);
    const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()}, scene,
                                wide);
    const std::vector<double> hinges = BodyHinges(*scene, q, wide);
    ASSERT_GE(std::count_if(hinges.begin(), hinges.end(), [](double h) { return h > 0.0; }),
              kObstacleRowsPerPoint + 2);
    SCOPED_TRACE(::testing::Message() << "elbow " << elbow);
    ExpectRowsHoldTheHinges(Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))}), hinges);
    ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
  }
}

TEST_F(ObstacleFactorTest, SupportJacobianOnBothSidesOfTheHingeAndInPenetration) {
  for (double elbow : {1.2, 1e-4}) {  // ordinary and near-singular
    const Eigen::VectorXd q = Ur10Q(elbow);
    for (double gap : {0.12, 0.08, 0.02, -0.03, -0.12}) {
      auto cache = std::make_shared<KinematicsCache>(robot_);
      const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()},
                                  SceneWithGap(q, gap), hinge_);
      SCOPED_TRACE(::testing::Message() << "elbow " << elbow << " gap " << gap);
      ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
    }
  }
}

TEST_F(ObstacleFactorTest, InterpolatedJacobianChainsThroughBothStates) {
  const Eigen::VectorXd q0 = Ur10Q(1.2), v0 = Eigen::VectorXd::Constant(6, 0.1);
  const Eigen::VectorXd q1 = q0 + Eigen::VectorXd::Constant(6, 0.05), v1 = v0;
  const double dt = 1.0;
  // The ball sits at the clearance of the middle point; the points around it straddle ε.
  Eigen::VectorXd middle(6);
  const HermiteWeights w = ComputeHermiteWeights(0.5 * dt, dt);
  for (int j = 0; j < 6; ++j) {
    middle[j] =
        w.lambda(0, 0) * q0[j] + w.lambda(0, 1) * v0[j] + w.psi(0, 0) * q1[j] + w.psi(0, 1) * v1[j];
  }
  auto cache = std::make_shared<KinematicsCache>(robot_);
  std::vector<int> slots;
  std::vector<EvaluationPoint> points;
  for (double tau : {0.2, 0.5, 0.8}) {
    slots.push_back(cache->AddSlot());
    points.push_back(EvaluationPoint::Interpolated(tau * dt, dt));
  }
  const ObstacleFactor factor(cache, slots, points, SceneWithGap(middle, 0.05), hinge_);
  const std::vector<std::vector<double>> blocks = {State(q0, v0), State(q1, v1)};
  const std::vector<double> r = Evaluate(factor, blocks);
  EXPECT_GT(*std::max_element(r.begin(), r.end()), 0.0);
  ExpectJacobiansMatchNumeric(factor, blocks, 1e-6);
}

// Self-collision: a sphere on the wrist and a capsule on the upper arm, with the elbow folded so
// that they come close; the sphere's radius sets the gap.
class SelfCollisionFactorTest : public ::testing::Test {
 protected:
  Eigen::VectorXd Folded(double elbow) const {
    Eigen::VectorXd q(6);
    q << 0.3, -1.0, elbow, -1.0, 1.2, 0.4;
    return q;
  }
  // The scene whose wrist sphere is `gap` from the upper-arm capsule at q (radius 0.075).
  std::shared_ptr<const CollisionScene> SceneWithGap(const Eigen::VectorXd& q, double gap) {
    const int upper_arm = robot_->LinkIndex("upper_arm_link"),
              wrist = robot_->LinkIndex("wrist_3_link");
    Eigen::Isometry3d along = Eigen::Isometry3d::Identity();
    along.translation() << -0.306, 0, 0;
    along.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const RobotBody arm("upper_arm", upper_arm, along, Shape::Capsule(0.075, 0.612));
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, q, &data);
    Eigen::Vector3d unused;
    const RobotBody probe("probe", wrist, Eigen::Isometry3d::Identity(), Shape::Sphere(0.0));
    const double core = ComputeBodyDistance(probe.geometry, BodyPose(*robot_, data, probe),
                                            arm.geometry, BodyPose(*robot_, data, arm), &unused)
                            .distance +
                        0.075;
    auto scene = std::make_shared<CollisionScene>();
    scene->bodies = {arm, RobotBody("wrist", wrist, Eigen::Isometry3d::Identity(),
                                    Shape::Sphere(core - 0.075 - gap))};
    scene->self_pairs = {{0, 1}};
    return scene;
  }
  std::shared_ptr<const RobotModel> robot_ = Ur10();
  ObstacleHinge hinge_{0.1, 0.01};
};

TEST_F(SelfCollisionFactorTest, HingeOnThePairDistanceAndItsJacobian) {
  for (double elbow : {2.6, 2.8}) {
    const Eigen::VectorXd q = Folded(elbow);
    for (double gap : {0.15, 0.06, -0.02}) {  // beyond ε, inside it, penetrating
      auto cache = std::make_shared<KinematicsCache>(robot_);
      const auto scene = SceneWithGap(q, gap);
      ASSERT_GT(scene->bodies[1].geometry.shape.radius, 0.05) << "the fold brings them close";
      const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()}, scene,
                                  hinge_);
      ASSERT_EQ(factor.num_residuals(), 3);  // two bodies (no obstacles) and one pair
      const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
      EXPECT_EQ(r[0], 0.0);
      EXPECT_EQ(r[1], 0.0);
      EXPECT_NEAR(r[2], gap < hinge_.epsilon ? (hinge_.epsilon - gap) / hinge_.sigma : 0.0, 1e-6);
      SCOPED_TRACE(::testing::Message() << "elbow " << elbow << " gap " << gap);
      ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
    }
  }
}

}  // namespace
}  // namespace manipopt
