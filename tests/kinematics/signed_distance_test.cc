// Signed distances against closed forms, in and out of penetration, and the direction of
// increasing distance against finite differences, for every shape pair the planner uses.
#include <manipopt/kinematics/signed_distance.h>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/collision_model.h>

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

namespace manipopt {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d At(const Vector3d& p, const Eigen::AngleAxisd& r = Eigen::AngleAxisd::Identity()) {
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = p;
  pose.linear() = r.toRotationMatrix();
  return pose;
}

double Distance(const Shape& body, const Isometry3d& pa, const Shape& obstacle,
                const Isometry3d& pb) {
  return ComputeSignedDistance(BodyGeometry(body), pa, Geometry(obstacle), pb).distance;
}

// Closed forms.
// A point's signed distance to an axis-aligned box centred at the origin.
double PointToBox(const Vector3d& p, const Vector3d& half) {
  const Vector3d q = p.cwiseAbs() - half;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

// Closest distance between segments [p0, p1] and [q0, q1], by dense search (a test oracle).
double SegmentToSegment(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0,
                        const Vector3d& q1) {
  double best = INFINITY;
  for (int i = 0; i <= 400; ++i) {
    const Vector3d p = p0 + (p1 - p0) * (i / 400.0);
    // For fixed p the closest point on the other segment is a clamped projection.
    const Vector3d d = q1 - q0;
    const double t = std::clamp((p - q0).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p - (q0 + t * d)).norm());
  }
  return best;
}

TEST(SignedDistanceTest, SphereSphereInAndOut) {
  const Shape a = Shape::Sphere(0.2), b = Shape::Sphere(0.3);
  for (double gap : {0.4, 0.01, -0.05, -0.2}) {
    const Vector3d c(0.5 + gap, 0.0, 0.0);
    EXPECT_NEAR(Distance(a, At(c), b, At(Vector3d::Zero())), c.norm() - 0.5, 1e-6) << gap;
  }
}

TEST(SignedDistanceTest, SphereBoxInAndOut) {
  const Shape box = Shape::Box(Vector3d(0.8, 0.6, 0.4));
  const Vector3d half(0.4, 0.3, 0.2);
  const double r = 0.1;
  // Above the face, near an edge, near a corner, and penetrating the face (centre outside and
  // inside the box).
  for (const Vector3d& c :
       {Vector3d(0.1, 0.0, 0.5), Vector3d(0.5, 0.0, 0.3), Vector3d(0.45, 0.35, 0.25),
        Vector3d(0.0, 0.1, 0.25), Vector3d(0.0, 0.1, 0.15)}) {
    const double expected = PointToBox(c, half) - r;
    EXPECT_NEAR(Distance(Shape::Sphere(r), At(c), box, At(Vector3d::Zero())), expected, 1e-6)
        << c.transpose();
  }
}

TEST(SignedDistanceTest, CapsuleBoxInAndOut) {
  const Shape box = Shape::Box(Vector3d(1.0, 1.0, 0.2));  // a table top, z ∈ [−0.1, 0.1]
  const double r = 0.05;
  const Shape capsule = Shape::Capsule(r, 0.6);
  // Lying flat above the top: its lowest line is at height z − r.
  for (double z : {0.5, 0.16, 0.12, 0.08}) {
    const Isometry3d pose =
        At(Vector3d(0.1, 0.0, z), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));
    EXPECT_NEAR(Distance(capsule, pose, box, At(Vector3d::Zero())), z - 0.1 - r, 1e-6) << z;
  }
  // Tilted: the lower end point is the closest.
  const Eigen::AngleAxisd tilt(0.5, Vector3d::UnitX());
  const Isometry3d pose = At(Vector3d(0.0, 0.0, 0.5), tilt);
  const Vector3d lower_end = pose * Vector3d(0, 0, -0.3);
  const Vector3d upper_end = pose * Vector3d(0, 0, 0.3);
  const double expected = std::min(lower_end.z(), upper_end.z()) - 0.1 - r;
  EXPECT_NEAR(Distance(capsule, pose, box, At(Vector3d::Zero())), expected, 1e-6);
}

TEST(SignedDistanceTest, CapsuleCapsuleInAndOut) {
  const double ra = 0.05, rb = 0.08;
  const Shape a = Shape::Capsule(ra, 0.5), b = Shape::Capsule(rb, 0.7);
  std::mt19937 rng(3);
  UniformReal u(-1.0, 1.0);
  int penetrating = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Isometry3d pa =
        At(Vector3d(u(rng), u(rng), u(rng)) * 0.3,
           Eigen::AngleAxisd(3 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()));
    const Isometry3d pb =
        At(Vector3d::Zero(),
           Eigen::AngleAxisd(3 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized()));
    const double axes = SegmentToSegment(pa * Vector3d(0, 0, -0.25), pa * Vector3d(0, 0, 0.25),
                                         pb * Vector3d(0, 0, -0.35), pb * Vector3d(0, 0, 0.35));
    const double expected = axes - ra - rb;
    penetrating += expected < 0;
    EXPECT_NEAR(Distance(a, pa, b, pb), expected, 2e-4) << "trial " << trial;
  }
  EXPECT_GT(penetrating, 3);
  EXPECT_LT(penetrating, 27);
}

// The direction of increasing distance: d(body moved by h·e) − d(body) ≈ h·⟨direction, e⟩.
void ExpectDirectionMatchesFiniteDifferences(const Shape& a, const Isometry3d& pa, const Shape& b,
                                             const Isometry3d& pb) {
  const BodyGeometry body(a);
  const Geometry obstacle(b);
  const SignedDistance d = ComputeSignedDistance(body, pa, obstacle, pb);
  const double h = 1e-6;
  Vector3d numeric;
  for (int k = 0; k < 3; ++k) {
    Isometry3d plus = pa, minus = pa;
    plus.translation()[k] += h;
    minus.translation()[k] -= h;
    numeric[k] = (ComputeSignedDistance(body, plus, obstacle, pb).distance -
                  ComputeSignedDistance(body, minus, obstacle, pb).distance) /
                 (2 * h);
  }
  EXPECT_NEAR((d.direction - numeric).norm(), 0.0, 1e-5)
      << ToString(a.kind) << "–" << ToString(b.kind) << " d = " << d.distance << " analytic "
      << d.direction.transpose() << " numeric " << numeric.transpose();
}

// A convex polytope obstacle (a mesh piece): an irregular hull about 0.5 × 0.4 × 0.4 m.
Shape IrregularHull() {
  std::vector<Vector3d> points;
  for (int i = 0; i < 40; ++i) {
    const double z = 1 - 2 * (i + 0.5) / 40, r = std::sqrt(1 - z * z), a = 2.39996 * i;
    points.emplace_back(0.25 * r * std::cos(a) + 0.03 * z, 0.2 * r * std::sin(a), 0.2 * z);
  }
  return Shape::Convex(std::make_shared<const ConvexPolytope>(ConvexHull(points)));
}

// The hull of a box's corners: a convex polytope that must behave exactly as the box.
Shape BoxHull(const Vector3d& size) {
  std::vector<Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.push_back(0.5 *
                      size.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
  }
  return Shape::Convex(std::make_shared<const ConvexPolytope>(ConvexHull(corners)));
}

TEST(SignedDistanceTest, ABoxsHullHasTheBoxsDistanceInAndOut) {
  const Vector3d size(0.8, 0.6, 0.4);
  const Shape box = Shape::Box(size), hull = BoxHull(size);
  std::mt19937 rng(9);
  UniformReal u(-0.7, 0.7);
  for (const Shape& body : {Shape::Sphere(0.1), Shape::Capsule(0.06, 0.4)}) {
    for (int trial = 0; trial < 100; ++trial) {
      const Isometry3d pose =
          At(Vector3d(u(rng), u(rng), u(rng)),
             Eigen::AngleAxisd(3 * u(rng), Vector3d(u(rng), u(rng), 1).normalized()));
      EXPECT_NEAR(Distance(body, pose, hull, At(Vector3d::Zero())),
                  Distance(body, pose, box, At(Vector3d::Zero())), 1e-6)
          << ToString(body.kind) << " trial " << trial;
    }
  }
}

TEST(SignedDistanceTest, DirectionMatchesFiniteDifferencesInAndOut) {
  const Eigen::AngleAxisd tilt(0.4, Vector3d(1, 1, 0).normalized());
  for (const Shape& body : {Shape::Sphere(0.1), Shape::Capsule(0.06, 0.4)}) {
    for (const Shape& obstacle : {Shape::Box(Vector3d(0.8, 0.6, 0.4)), Shape::Cylinder(0.2, 0.6),
                                  Shape::Capsule(0.1, 0.5), Shape::Sphere(0.25), IrregularHull()}) {
      // Clear, near, penetrating, and with the core inside the obstacle.
      for (double z : {0.6, 0.35, 0.25, 0.1}) {
        ExpectDirectionMatchesFiniteDifferences(body, At(Vector3d(0.07, 0.05, z), tilt), obstacle,
                                                At(Vector3d::Zero()));
      }
    }
  }
}

TEST(SignedDistanceTest, DeepPenetrationIsExactAndNeverAborts) {
  // Cores deep inside every obstacle kind: the closed forms, not FCL's EPA (which aborts).
  // The oracle: the minimum of the point distance over dense samples of the core.
  std::mt19937 rng(5);
  UniformReal u(-1.0, 1.0);
  const Shape capsule = Shape::Capsule(0.05, 0.3);
  for (const Shape& obstacle : {Shape::Box(Vector3d(0.8, 0.6, 0.4)), Shape::Cylinder(0.3, 0.6),
                                Shape::Capsule(0.2, 0.5), Shape::Sphere(0.3), IrregularHull()}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Vector3d c = 0.1 * Vector3d(u(rng), u(rng), u(rng));  // inside every obstacle
      const Isometry3d pose =
          At(c, Eigen::AngleAxisd(3 * u(rng), Vector3d(u(rng), u(rng), 1).normalized()));
      double oracle = INFINITY;
      Vector3d unused;
      for (int i = 0; i <= 2000; ++i) {
        const Vector3d p = pose * Vector3d(0, 0, -0.15 + 0.3 * i / 2000.0);
        oracle = std::min(oracle, PointSignedDistance(obstacle, p, &unused));
      }
      const double d = Distance(capsule, pose, obstacle, At(Vector3d::Zero()));
      EXPECT_LT(d, 0.0);
      // The search finds the minimum; the samples miss it by up to a step (1.5e-4) at a kink.
      EXPECT_LE(d, oracle - 0.05 + 1e-12) << ToString(obstacle.kind) << " trial " << trial;
      EXPECT_GT(d, oracle - 0.05 - 1.5e-4) << ToString(obstacle.kind) << " trial " << trial;
      Vector3d sphere_unused;
      EXPECT_NEAR(Distance(Shape::Sphere(0.05), At(c), obstacle, At(Vector3d::Zero())),
                  PointSignedDistance(obstacle, c, &sphere_unused) - 0.05, 1e-12);
    }
  }
}

TEST(PointSignedDistanceTest, GradientMatchesFiniteDifferencesInsideAndOutside) {
  std::mt19937 rng(6);
  UniformReal u(-0.5, 0.5);
  for (const Shape& shape : {Shape::Box(Vector3d(0.8, 0.6, 0.4)), Shape::Cylinder(0.2, 0.6),
                             Shape::Capsule(0.2, 0.5), Shape::Sphere(0.25)}) {
    int inside = 0;
    for (int trial = 0; trial < 100; ++trial) {
      const Vector3d p(u(rng), u(rng), u(rng));
      Vector3d gradient, unused;
      const double d = PointSignedDistance(shape, p, &gradient);
      inside += d < 0;
      Vector3d numeric;
      for (int k = 0; k < 3; ++k) {
        Vector3d e = Vector3d::Zero();
        e[k] = 1e-7;
        numeric[k] = (PointSignedDistance(shape, p + e, &unused) -
                      PointSignedDistance(shape, p - e, &unused)) /
                     2e-7;
      }
      EXPECT_NEAR((gradient - numeric).norm(), 0.0, 1e-5)
          << ToString(shape.kind) << " at " << p.transpose();
    }
    EXPECT_GT(inside, 3) << ToString(shape.kind);
  }
}

TEST(SignedDistanceTest, ExtremeAndDegenerateInputsGiveFiniteResults) {
  // Sizes across the config's whole range, poses on top of each other, cores on faces, edges
  // and axes: every query returns finite values (no FCL assertion, no NaN).
  std::mt19937 rng(8);
  UniformReal u(-1.0, 1.0);
  UniformReal exponent(-6.0, 3.0);
  auto size = [&] { return std::pow(10.0, exponent(rng)); };
  for (int trial = 0; trial < 400; ++trial) {
    const Shape body = trial % 2 ? Shape::Sphere(size()) : Shape::Capsule(size(), size());
    Shape obstacle;
    switch (trial % 4) {
      case 0:
        obstacle = Shape::Box(Vector3d(size(), size(), size()));
        break;
      case 1:
        obstacle = Shape::Cylinder(size(), size());
        break;
      case 2:
        obstacle = Shape::Capsule(size(), size());
        break;
      default:
        obstacle = Shape::Sphere(size());
        break;
    }
    const double scale = trial % 3 == 0 ? 0.0 : size();  // coincident origins a third of the time
    const Isometry3d pa = At(scale * Vector3d(u(rng), u(rng), u(rng)),
                             Eigen::AngleAxisd(trial % 5 == 0 ? 0.0 : 3 * u(rng),
                                               Vector3d(u(rng), u(rng), 1).normalized()));
    const SignedDistance d =
        ComputeSignedDistance(BodyGeometry(body), pa, Geometry(obstacle), At(Vector3d::Zero()));
    ASSERT_TRUE(std::isfinite(d.distance)) << "trial " << trial;
    ASSERT_TRUE(d.point.allFinite() && d.direction.allFinite()) << "trial " << trial;
    ASSERT_LE(d.direction.norm(), 1.0 + 1e-9);
    Vector3d other;
    const SignedDistance pair = ComputeBodyDistance(BodyGeometry(body), pa, BodyGeometry(body),
                                                    At(Vector3d::Zero()), &other);
    ASSERT_TRUE(std::isfinite(pair.distance) && pair.direction.allFinite()) << "trial " << trial;
  }
}

// The broadphase's bound: never above the exact distance (else a pair within range would be
// skipped), exact for spheres, exact for a capsule lying along a box face.
TEST(DistanceLowerBoundTest, NeverAboveTheDistanceAndExactWhereItShouldBe) {
  std::mt19937 rng(7);
  UniformReal position(-0.8, 0.8), angle(-M_PI, M_PI);
  int tight = 0, samples = 0;
  for (const Shape& body : {Shape::Sphere(0.1), Shape::Capsule(0.06, 0.4)}) {
    const RobotBody robot_body("body", 0, Isometry3d::Identity(), body);
    for (const Shape& shape : {Shape::Box(Vector3d(0.8, 0.6, 0.4)), Shape::Cylinder(0.2, 0.6),
                               Shape::Capsule(0.1, 0.5), Shape::Sphere(0.25)}) {
      const Obstacle obstacle(
          "o", shape, At(Vector3d(0.1, -0.2, 0.05), Eigen::AngleAxisd(0.3, Vector3d::UnitX())));
      for (int k = 0; k < 400; ++k) {  // clear, near and penetrating poses
        const Isometry3d pose = At(
            Vector3d(position(rng), position(rng), position(rng)),
            Eigen::AngleAxisd(angle(rng), Vector3d(position(rng), position(rng), 1).normalized()));
        const double exact =
            ComputeSignedDistance(robot_body.geometry, pose, obstacle.geometry, obstacle.pose)
                .distance;
        const double bound = DistanceLowerBound(robot_body, pose, obstacle);
        ASSERT_LE(bound, exact + 1e-12) << ToString(body.kind) << "–" << ToString(shape.kind);
        if (body.kind == Shape::Kind::kSphere) {
          EXPECT_NEAR(bound, exact, 1e-8);
        }
        tight += exact - bound < 0.02;
        ++samples;
      }
    }
  }
  // Mostly tight, or it would not spare many exact queries.
  EXPECT_GT(tight, samples * 3 / 4);
  // A capsule 0.1 m above a box face and parallel to it.
  const RobotBody capsule("capsule", 0, Isometry3d::Identity(), Shape::Capsule(0.05, 0.4));
  const Obstacle table("table", Shape::Box(Vector3d(1.0, 1.0, 0.1)), At(Vector3d::Zero()));
  const Isometry3d above =
      At(Vector3d(0.1, 0.0, 0.05 + 0.05 + 0.1), Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()));
  EXPECT_NEAR(DistanceLowerBound(capsule, above, table), 0.1, 1e-8);
}

TEST(ShapeTest, NamesRoundTripAndBoundingRadiusCoversTheShape) {
  for (Shape::Kind k :
       {Shape::Kind::kSphere, Shape::Kind::kBox, Shape::Kind::kCylinder, Shape::Kind::kCapsule}) {
    Shape::Kind parsed;
    ASSERT_TRUE(ParseShapeKind(ToString(k), &parsed));
    EXPECT_EQ(parsed, k);
  }
  Shape::Kind parsed;
  EXPECT_FALSE(ParseShapeKind("mesh", &parsed));
  EXPECT_DOUBLE_EQ(Shape::Capsule(0.1, 0.6).BoundingRadius(), 0.4);
  EXPECT_DOUBLE_EQ(Shape::Box(Vector3d(2, 2, 1)).BoundingRadius(), 1.5);
  EXPECT_THROW(BodyGeometry(Shape::Box(Vector3d(1, 1, 1))), std::invalid_argument);
}

}  // namespace
}  // namespace manipopt
