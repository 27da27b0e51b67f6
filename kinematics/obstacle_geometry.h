// Obstacles from files: a mesh (CAD) becomes the convex hulls of its connected pieces, a point
// cloud (a depth camera's) the boxes of its occupied voxels. Each part is an ordinary convex
// obstacle, so the signed distance, the factors and the broadphase treat them as any other
// (docs/collision.md, "Mesh and point-cloud obstacles").
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

/// One convex part of an obstacle, placed in the obstacle's frame.
struct ObstaclePart {
  Shape shape;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
};

/// The most parts one obstacle may have (voxels after merging, mesh pieces).
constexpr long kMaxObstacleParts = 200000;

/// \brief The convex hull of each connected piece of the mesh (a piece of one triangle gets a
/// hull 1 µm thick). A piece that is not convex is covered by its hull: conservative (the robot
/// is kept out of its concavities). Throws manipopt::Error for more than kMaxObstacleParts.
std::vector<ObstaclePart> MeshObstacleParts(const TriangleMesh& mesh);

/// \brief The occupied cells of a grid of `resolution` [m] over the points (cells aligned with
/// the cloud's frame, one corner at its origin), each containing its points; runs of occupied
/// cells along x are merged into one box. Throws manipopt::Error for more than
/// kMaxObstacleParts boxes or points too far out for the grid (beyond 1e3 m).
std::vector<ObstaclePart> VoxelObstacleParts(const std::vector<Eigen::Vector3d>& points,
                                             double resolution);

}  // namespace manipopt
