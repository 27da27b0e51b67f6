// ObstacleFactor: the obstacle and self-collision hinges, zero when clear, and their Jacobians
// on both sides of the hinge and in penetration, on support and interpolated states.
#include <manipopt/factors/obstacle_factor.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/kinematics/obstacle_geometry.h>

#include <manipopt/factors/kinematics_cache.h>
#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

class ObstacleFactorTest : public ::testing::Test {
 protected:
  // The scene with one sphere (radius 0.1) `gap` metres from the forearm's surface at q; or,
  // in its place, a mesh obstacle's convex piece (an irregular hull about as large) or a point
  // cloud's voxel boxes (a ball of points at resolution 0.02), nearly as far.
  std::shared_ptr<const CollisionScene> SceneWithGap(const Eigen::VectorXd& q, double gap,
                                                     const std::string& kind = "ball") {
    auto scene = std::make_shared<CollisionScene>();
    scene->bodies = BodiesFromUrdf(*robot_, LoadGeometry(*robot_, "ur10"));
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, q, &data);
    for (const RobotBody& body : scene->bodies) {
      if (body.name != "forearm_link/0") continue;  // the forearm tube's capsule
      const Eigen::Isometry3d pose = BodyPose(*robot_, data, body);
      // Off the capsule's middle, along its local x: clearance = offset − radius − 0.1.
      const double radius = body.geometry.shape.radius;
      const Eigen::Vector3d centre = pose * Eigen::Vector3d(radius + 0.1 + gap, 0.0, 0.05);
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = centre;
      std::vector<Eigen::Vector3d> points;
      for (int i = 0; i < 300; ++i) {  // a Fibonacci ball, squashed unevenly for the hull
        const double z = 1 - 2 * (i + 0.5) / 300, r = std::sqrt(1 - z * z), a = 2.39996 * i;
        points.push_back(0.1 * Eigen::Vector3d(r * std::cos(a), 0.8 * r * std::sin(a), 0.9 * z));
      }
      if (kind == "ball") {
        scene->obstacles.emplace_back("ball", Shape::Sphere(0.1), at);
      } else if (kind == "hull") {
        scene->obstacles.emplace_back(
            "hull", Shape::Convex(std::make_shared<const ConvexPolytope>(ConvexHull(points))), at);
      } else {
        for (const ObstaclePart& part : VoxelObstacleParts(points, 0.02)) {
          scene->obstacles.emplace_back("cloud", part.shape, at * part.offset, /*group=*/0);
        }
      }
    }
    scene->obstacle_tree = ObstacleTree(scene->obstacles);
    return scene;
  }
  int BodyIndex(const CollisionScene& scene, const std::string& name) {
    for (size_t b = 0; b < scene.bodies.size(); ++b) {
      if (scene.bodies[b].name == name) return static_cast<int>(b);
    }
    return -1;
  }

  // Each body's hinge max(0, ε − d)/σ against its nearest obstacle, from its clearance
  // computed apart from the factor.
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
  // Each body's hinge as the factor should hold it: (Σ h²)^½ over its kObstaclesPerBody
  // nearest obstacles within ε, h = (ε − d)/σ (by a full scan of every pair, apart from the
  // factor).
  std::vector<double> AllHinges(const CollisionScene& scene, const Eigen::VectorXd& q,
                                const ObstacleHinge& hinge) const {
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, q, &data);
    std::vector<double> hinges;
    for (const RobotBody& body : scene.bodies) {
      std::vector<double> distances;
      for (const Obstacle& o : scene.obstacles) {
        distances.push_back(
            ComputeSignedDistance(body.geometry, BodyPose(*robot_, data, body), o.geometry, o.pose)
                .distance);
      }
      std::sort(distances.begin(), distances.end());
      double squares = 0.0;
      for (size_t k = 0; k < distances.size() && k < size_t(kObstaclesPerBody); ++k) {
        const double h = std::max(0.0, hinge.epsilon - distances[k]) / hinge.sigma;
        squares += h * h;
      }
      hinges.push_back(std::sqrt(squares));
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
    EXPECT_NEAR(hinges[BodyIndex(*scene, "forearm_link/0")], expected, 1e-7) << "gap " << gap;
    ExpectRowsHoldTheHinges(r, AllHinges(*scene, q, hinge_));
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
    const std::vector<double> hinges = AllHinges(*scene, q, wide);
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

TEST_F(ObstacleFactorTest, JacobianAgainstMeshAndPointCloudObstaclesOnBothSidesOfTheHinge) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  for (const char* kind : {"hull", "cloud"}) {
    for (double gap : {0.12, 0.08, 0.02, -0.03, -0.12}) {
      const auto scene = SceneWithGap(q, gap, kind);
      auto cache = std::make_shared<KinematicsCache>(robot_);
      const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()}, scene,
                                  hinge_);
      SCOPED_TRACE(::testing::Message() << kind << " gap " << gap);
      ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
      // The hinge acts on the near side of ε and in penetration, and rests far from it.
      const std::vector<double> hinges = BodyHinges(*scene, q, hinge_);
      const double forearm = hinges[BodyIndex(*scene, "forearm_link/0")];
      if (gap >= 0.12) {
        EXPECT_EQ(forearm, 0.0);
      } else if (gap <= 0.02) {
        EXPECT_GT(forearm, 0.0);
      }
    }
  }
}

// A body between two walls: its hinge counts both walls within ε, so the gradient pushes the
// body away from both (against the nearer one alone it would push it into the farther one).
// The hinge is (h_near² + h_far²)^½, its Jacobian exact on both sides of both hinges.
TEST_F(ObstacleFactorTest, ABodyBetweenTwoWallsHasAHingeAgainstEach) {
  const Eigen::VectorXd q = Ur10Q(1.2);
  KinematicsData data(*robot_);
  ComputeForwardKinematics(*robot_, q, &data);
  auto bodies = BodiesFromUrdf(*robot_, LoadGeometry(*robot_, "ur10"));
  const auto forearm = std::find_if(bodies.begin(), bodies.end(),
                                    [](const RobotBody& b) { return b.name == "forearm_link/0"; });
  ASSERT_NE(forearm, bodies.end());
  const Eigen::Isometry3d pose = BodyPose(*robot_, data, *forearm);
  const double radius = forearm->geometry.shape.radius;
  // Two thin walls on either side of the forearm's capsule along its local x, their centres
  // `near` and `far` from its surface (the far wall beyond ε in the last case).
  for (const auto& [near, far] : std::vector<std::pair<double, double>>{
           {0.03, 0.06}, {-0.01, 0.04}, {0.02, 0.02}, {0.05, 0.15}}) {
    auto scene = std::make_shared<CollisionScene>();
    scene->bodies = {*forearm};
    for (const auto& [name, side, gap] : std::vector<std::tuple<const char*, double, double>>{
             {"near", 1.0, near}, {"far", -1.0, far}}) {
      // Tilted a little about the wall's normal's perpendicular, so that one end of the
      // capsule is nearest (parallel, every point of its core would be: a kink).
      Eigen::Isometry3d at = pose;
      at.linear() = pose.linear() * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY());
      at.translation() = pose * Eigen::Vector3d(side * (radius + gap + 0.005), 0.0, 0.0);
      scene->obstacles.emplace_back(name, Shape::Box(Eigen::Vector3d(0.01, 0.6, 1.0)), at);
    }
    scene->obstacle_tree = ObstacleTree(scene->obstacles);
    auto cache = std::make_shared<KinematicsCache>(robot_);
    const ObstacleFactor factor(cache, {cache->AddSlot()}, {EvaluationPoint::Support()}, scene,
                                hinge_);
    SCOPED_TRACE(::testing::Message() << "gaps " << near << ", " << far);
    const std::vector<double> r = Evaluate(factor, {State(q, Eigen::VectorXd::Zero(6))});
    ASSERT_EQ(r.size(), 1u);
    // Against a scan of both walls; and where both are within ε, more than the nearer alone.
    EXPECT_NEAR(r[0], AllHinges(*scene, q, hinge_)[0], 1e-7);
    const double nearer_alone = BodyHinges(*scene, q, hinge_)[0];
    if (far < 0.08) {
      EXPECT_GT(r[0], nearer_alone * 1.05);
    } else {
      EXPECT_NEAR(r[0], nearer_alone, 1e-9);
    }
    ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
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
  ObstacleHinge hinge_{0.02, 0.01, 0.1};  // the pairs take self_epsilon, not epsilon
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
      const double epsilon = hinge_.self_epsilon;
      EXPECT_NEAR(r[2], gap < epsilon ? (epsilon - gap) / hinge_.sigma : 0.0, 1e-6);
      SCOPED_TRACE(::testing::Message() << "elbow " << elbow << " gap " << gap);
      ExpectJacobiansMatchNumeric(factor, {State(q, Eigen::VectorXd::Zero(6))}, 1e-6);
    }
  }
}

}  // namespace
}  // namespace manipopt::test
