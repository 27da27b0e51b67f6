// Obstacles from files: voxel boxes contain their points and merge along x; a mesh's pieces
// become one convex part each, with exact distances.
#include <manipopt/kinematics/obstacle_geometry.h>

#include <random>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/core/random.h>

namespace manipopt {
namespace {

using Eigen::Vector3d;

double DistanceToParts(const std::vector<ObstaclePart>& parts, const Vector3d& p) {
  double least = INFINITY;
  Vector3d unused;
  for (const ObstaclePart& part : parts) {
    least = std::min(least, PointSignedDistance(part.shape, part.offset.inverse() * p, &unused));
  }
  return least;
}

TEST(VoxelObstaclePartsTest, BoxesContainEveryPointAndRunsMerge) {
  std::mt19937 rng(2);
  UniformReal u(-0.5, 0.5);
  std::vector<Vector3d> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(u(rng), u(rng), 0.1 * u(rng));
  const double resolution = 0.02;
  const std::vector<ObstaclePart> parts = VoxelObstacleParts(points, resolution);
  for (const Vector3d& p : points) EXPECT_LE(DistanceToParts(parts, p), 1e-12) << p.transpose();
  double cells = 0;
  for (const ObstaclePart& part : parts) {
    EXPECT_EQ(part.shape.kind, Shape::Kind::kBox);
    EXPECT_DOUBLE_EQ(part.shape.size.y(), resolution);
    EXPECT_DOUBLE_EQ(part.shape.size.z(), resolution);
    cells += part.shape.size.x() / resolution;
  }
  EXPECT_LT(parts.size(), cells);  // some runs were merged
  // A full row of cells along x is one box.
  std::vector<Vector3d> row;
  for (int i = 0; i < 50; ++i) row.emplace_back(0.01 + 0.02 * i, 0.01, 0.01);
  const std::vector<ObstaclePart> one = VoxelObstacleParts(row, resolution);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].shape.size.x(), 1.0, 1e-12);
  EXPECT_LT((one[0].offset.translation() - Vector3d(0.5, 0.01, 0.01)).norm(), 1e-12);
  EXPECT_THROW(VoxelObstacleParts({Vector3d(2e3, 0, 0)}, resolution), Error);
}

TEST(MeshObstaclePartsTest, EachPieceIsItsHullAndALoneTriangleGetsThickness) {
  TriangleMesh mesh;
  // Two tetrahedra apart and a lone triangle.
  for (const Vector3d& offset : {Vector3d(0, 0, 0), Vector3d(2, 0, 0)}) {
    const int first = static_cast<int>(mesh.vertices.size());
    for (const Vector3d& v :
         {Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)}) {
      mesh.vertices.push_back(v + offset);
    }
    for (const std::array<int, 3>& t :
         {std::array<int, 3>{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
      mesh.triangles.push_back({first + t[0], first + t[1], first + t[2]});
    }
  }
  const int first = static_cast<int>(mesh.vertices.size());
  for (const Vector3d& v : {Vector3d(0, 5, 0), Vector3d(1, 5, 0), Vector3d(0, 6, 0)})
    mesh.vertices.push_back(v);
  mesh.triangles.push_back({first, first + 1, first + 2});
  const std::vector<ObstaclePart> parts = MeshObstacleParts(mesh);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_NEAR(parts[0].shape.convex->volume, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(DistanceToParts(parts, Vector3d(1.5, 0, 0)), 0.5, 1e-12);     // between the two
  EXPECT_NEAR(DistanceToParts(parts, Vector3d(0.2, 5.2, 0.3)), 0.3, 2e-6);  // above the triangle
  EXPECT_LT(DistanceToParts(parts, Vector3d(0.1, 0.1, 0.1)), 0.0);
}

}  // namespace
}  // namespace manipopt
