// Bodies fitted to meshes: conservative on random meshes (every vertex and every surface
// point inside their union), tight on shapes whose best cover is known, deterministic; and the
// dense check's mesh clearance never below the fitted bodies'.
#include <manipopt/kinematics/body_fit.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {
namespace {

using Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;

TriangleMesh HullMesh(const std::vector<Vector3d>& points) {
  const ConvexPolytope hull = ConvexHull(points);
  return TriangleMesh{hull.vertices, hull.triangles};
}

TriangleMesh Join(const TriangleMesh& a, const TriangleMesh& b) {
  TriangleMesh out = a;
  const int offset = static_cast<int>(a.vertices.size());
  out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (std::array<int, 3> t : b.triangles) {
    for (int& v : t) v += offset;
    out.triangles.push_back(t);
  }
  return out;
}

// Closed cylinder along z, centred, with `segments` sides.
TriangleMesh Cylinder(double radius, double length, int segments) {
  std::vector<Vector3d> points;
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    for (double z : {-0.5 * length, 0.5 * length})
      points.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
  }
  return HullMesh(points);
}

double LeastDistance(const BodyFit& fit, const Vector3d& p) {
  double least = INFINITY;
  for (const FittedBody& b : fit.bodies) least = std::min(least, DistanceToBody(b, p));
  return least;
}

TEST(BodyFitTest, EveryVertexAndSurfacePointOfRandomMeshesIsCovered) {
  std::mt19937 rng(11);
  UniformReal u(-1.0, 1.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 24; ++trial) {
    // Convex blobs, elongated ones, and non-convex unions of two (an L or a T), turned at random.
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(kPi * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    auto blob = [&](const Vector3d& centre, const Vector3d& extent) {
      std::vector<Vector3d> points;
      for (int i = 0; i < 60; ++i) {
        points.push_back(rotation *
                         (centre + extent.cwiseProduct(Vector3d(u(rng), u(rng), u(rng)))));
      }
      return HullMesh(points);
    };
    TriangleMesh mesh =
        blob(Vector3d::Zero(), Vector3d(0.05 + 0.3 * unit(rng), 0.05 + 0.1 * unit(rng), 0.05));
    if (trial % 2)
      mesh = Join(mesh, blob(Vector3d(0.3, 0.2, 0), Vector3d(0.05, 0.3 * unit(rng) + 0.05, 0.04)));
    FitOptions options;
    options.max_bodies = 1 + trial % 5;
    const BodyFit fit = FitBodies(mesh, options);
    ASSERT_GE(fit.bodies.size(), 1u);
    EXPECT_LE(static_cast<int>(fit.bodies.size()), options.max_bodies);
    EXPECT_LE(fit.max_outside, 1e-9) << "trial " << trial;
    for (const Vector3d& v : mesh.vertices)
      EXPECT_LE(LeastDistance(fit, v), 1e-9) << "trial " << trial;
    // Points on the triangles, not only their corners: split triangles stay covered.
    for (const std::array<int, 3>& t : mesh.triangles) {
      for (int s = 0; s < 5; ++s) {
        double a = unit(rng), b = unit(rng);
        if (a + b > 1) a = 1 - a, b = 1 - b;
        const Vector3d p = mesh.vertices[t[0]] + a * (mesh.vertices[t[1]] - mesh.vertices[t[0]]) +
                           b * (mesh.vertices[t[2]] - mesh.vertices[t[0]]);
        EXPECT_LE(LeastDistance(fit, p), 1e-9) << "trial " << trial;
      }
    }
    for (const FittedBody& body : fit.bodies) {
      EXPECT_TRUE(body.shape.kind == Shape::Kind::kSphere ||
                  body.shape.kind == Shape::Kind::kCapsule);
    }
  }
}

TEST(BodyFitTest, ACylinderGetsTheCapsuleAroundItAndASphereTheSphere) {
  const BodyFit rod = FitBodies(Cylinder(0.05, 0.4, 64), FitOptions());
  ASSERT_EQ(rod.bodies.size(), 1u);
  EXPECT_EQ(rod.bodies[0].shape.kind, Shape::Kind::kCapsule);
  // The least capsule round a cylinder is a little wider than it, with a shorter core.
  EXPECT_GE(rod.bodies[0].shape.radius, 0.05 - 1e-9);
  EXPECT_LT(rod.bodies[0].shape.radius, 0.06);
  EXPECT_NEAR(rod.bodies[0].shape.length, 0.4, 0.03);
  EXPECT_NEAR(std::abs(rod.bodies[0].origin.linear().col(2).z()), 1.0, 1e-9);
  // At most the capsule of the cylinder's own radius: 1 + 4r / (3L) of its volume (the grid
  // estimate within 3 %).
  EXPECT_LT(rod.volume_ratio(), 1.0 + 4 * 0.05 / (3 * 0.4) + 0.03);
  EXPECT_GT(rod.volume_ratio(), 1.0);
  EXPECT_TRUE(rod.mesh_closed);

  std::vector<Vector3d> sphere_points;
  for (int i = 0; i < 400; ++i) {  // a Fibonacci sphere
    const double z = 1 - 2 * (i + 0.5) / 400, r = std::sqrt(1 - z * z),
                 a = i * kPi * (3 - std::sqrt(5.0));
    sphere_points.push_back(0.1 * Vector3d(r * std::cos(a), r * std::sin(a), z) +
                            Vector3d(0.3, -0.2, 0.1));
  }
  const BodyFit ball = FitBodies(HullMesh(sphere_points), FitOptions());
  ASSERT_EQ(ball.bodies.size(), 1u);
  EXPECT_NEAR(ball.bodies[0].shape.radius, 0.1, 2e-3);
  EXPECT_LT((ball.bodies[0].origin.translation() - Vector3d(0.3, -0.2, 0.1)).norm(), 2e-3);
  EXPECT_NEAR(ball.volume_ratio(), 1.0, 0.05);
}

TEST(BodyFitTest, AnLShapeGetsABodyPerArmWithinTwiceItsVolume) {
  auto box = [](const Vector3d& lo, const Vector3d& hi) {
    std::vector<Vector3d> corners;
    for (int k = 0; k < 8; ++k)
      corners.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                           k & 4 ? hi.z() : lo.z());
    return HullMesh(corners);
  };
  const TriangleMesh l_shape = Join(box(Vector3d(0, 0, 0), Vector3d(0.6, 0.08, 0.08)),
                                    box(Vector3d(0, 0, 0), Vector3d(0.08, 0.5, 0.08)));
  FitOptions one;
  one.max_bodies = 1;
  const BodyFit single = FitBodies(l_shape, one);
  const BodyFit several = FitBodies(l_shape, FitOptions());
  EXPECT_EQ(single.bodies.size(), 1u);
  EXPECT_GE(several.bodies.size(), 2u);
  EXPECT_LT(several.bodies_volume, 0.5 * single.bodies_volume);
  EXPECT_LT(several.volume_ratio(), 2.0);
  EXPECT_LE(several.max_outside, 1e-9);
  // Deterministic: the same fit, bit for bit.
  const BodyFit again = FitBodies(l_shape, FitOptions());
  ASSERT_EQ(again.bodies.size(), several.bodies.size());
  for (size_t k = 0; k < again.bodies.size(); ++k) {
    EXPECT_EQ(again.bodies[k].shape.radius, several.bodies[k].shape.radius);
    EXPECT_EQ(again.bodies[k].shape.length, several.bodies[k].shape.length);
    EXPECT_TRUE(again.bodies[k].origin.matrix() == several.bodies[k].origin.matrix());
  }
  // Padding grows every radius.
  FitOptions padded;
  padded.padding = 0.01;
  const BodyFit grown = FitBodies(l_shape, padded);
  ASSERT_EQ(grown.bodies.size(), several.bodies.size());
  for (size_t k = 0; k < grown.bodies.size(); ++k) {
    EXPECT_NEAR(grown.bodies[k].shape.radius, several.bodies[k].shape.radius + 0.01, 1e-12);
  }
}

}  // namespace
}  // namespace manipopt

namespace manipopt {
namespace {

// The example arm (configs/robots/example_arm_description), its meshes found through
// GeometryOptions' package paths.
std::string ExampleArmUrdf() {
  return std::string(MANIPOPT_SOURCE_DIR) +
         "/configs/robots/example_arm_description/urdf/example_arm.urdf";
}

RobotModel ExampleArm() { return RobotModel::FromUrdfFile(ExampleArmUrdf()); }

RobotGeometry ExampleArmGeometry(const RobotModel& arm) {
  GeometryOptions options;
  options.packages.package_paths = {std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots"};
  return RobotGeometry::FromUrdfFile(arm, ExampleArmUrdf(), options);
}

TEST(MeshClearanceTest, TheMeshesAreNeverNearerThanTheBodiesFittedToThem) {
  const RobotModel arm = ExampleArm();
  const RobotGeometry geometry = ExampleArmGeometry(arm);
  const std::vector<RobotBody> bodies = BodiesFromUrdf(arm, geometry);
  const std::vector<RobotMesh> meshes = MeshesFromUrdf(arm, geometry);
  ASSERT_EQ(meshes.size(), 4u);  // the base plate does not move
  std::mt19937 rng(4);
  UniformReal u(-1.0, 1.0);
  KinematicsData data(arm);
  int clear = 0, touching = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Eigen::VectorXd q(4);
    for (int j = 0; j < 4; ++j) q[j] = 2.5 * u(rng);
    ComputeForwardKinematics(arm, q, &data);
    // The ball near a vertex of one of the links: clear of it, touching it or inside.
    const RobotMesh& near = meshes[trial % meshes.size()];
    const Vector3d vertex = near.mesh->vertices[(trial * 7) % near.mesh->vertices.size()];
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() =
        LinkPose(arm, data, near.link) * vertex + 0.12 * Vector3d(u(rng), u(rng), u(rng));
    const std::vector<Obstacle> obstacles = {Obstacle("ball", Shape::Sphere(0.08), at)};
    int body, mesh, obstacle;
    const double by_bodies = LeastClearance(arm, data, bodies, obstacles, &body, &obstacle);
    const double by_meshes = LeastMeshClearance(arm, data, meshes, obstacles, &mesh, &obstacle);
    EXPECT_GE(by_meshes, by_bodies - 1e-6) << "trial " << trial;
    // Exact where clear: a mesh's distance is its nearest vertex's or nearer.
    if (by_meshes > 0) {
      ++clear;
      double vertex = INFINITY;
      for (const RobotMesh& m : meshes) {
        for (const Vector3d& v : m.mesh->vertices) {
          vertex =
              std::min(vertex, (LinkPose(arm, data, m.link) * v - at.translation()).norm() - 0.08);
        }
      }
      EXPECT_LE(by_meshes, vertex + 1e-9);
    } else {
      ++touching;
      EXPECT_LE(by_bodies, 0.0);
    }
  }
  EXPECT_GT(clear, 5);
  EXPECT_GT(touching, 5);
}

}  // namespace
}  // namespace manipopt
