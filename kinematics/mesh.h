// Triangle meshes: reading them (STL, OBJ, COLLADA, PLY through assimp), their volume, their
// connected pieces and their convex hulls (Qhull). What robot bodies are fitted to
// (kinematics/body_fit.h) and what mesh obstacles are made of (docs/collision.md).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace manipopt {

/// \brief Vertices and triangles (indices into `vertices`, counter-clockwise seen from outside
/// for a closed mesh).
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;

  /// The mesh with every vertex mapped by `transform` (scale first: v ↦ transform·(scale∘v)).
  TriangleMesh Transformed(const Eigen::Isometry3d& transform,
                           const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) const;
};

/// \brief Reads a mesh file through assimp: every triangle of every mesh in the file, with the
/// file's node transforms and unit scale applied (COLLADA's up axis is ignored, as ROS does:
/// the file's z is z). Vertices at the same position are merged. Throws manipopt::Error naming
/// `path` when the file is missing, too large, unreadable, has no triangles or a non-finite
/// coordinate; `what` names the file's role in the message ("mesh", "obstacle mesh").
TriangleMesh ReadMesh(const std::string& path, const std::string& what = "mesh");

/// The same from the file's contents (for tests and fuzzing): `name`'s extension gives the
/// format, and names the source in errors.
TriangleMesh ParseMesh(const std::string& contents, const std::string& name,
                       const std::string& what = "mesh");

/// \brief The volume a closed mesh encloses (divergence theorem): the sum over its connected
/// pieces of each one's |signed volume| (so that pieces wound either way count), overlaps
/// counted twice. Meaningless for an open mesh.
double EnclosedVolume(const TriangleMesh& mesh);

/// \brief A convex polytope: its hull vertices, outward triangles and face planes
/// (normals[k]·x ≤ offsets[k] inside, unit normals).
struct ConvexPolytope {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  double volume = 0.0;

  /// Signed distance of a point (negative inside, minus the depth to the nearest face) and its
  /// gradient: inside, the nearest face's normal; outside, the unit vector from the nearest
  /// surface point.
  double SignedDistance(const Eigen::Vector3d& point, Eigen::Vector3d* gradient) const;
};

/// \brief The convex hull of `points` (Qhull). Flat or collinear sets get a hull of zero
/// thickness. Throws manipopt::Error for fewer than 4 distinct points or non-finite ones.
ConvexPolytope ConvexHull(const std::vector<Eigen::Vector3d>& points);

/// \brief The mesh's connected pieces (triangles sharing a vertex), each as the list of its
/// vertex positions, in order of their first triangle.
std::vector<std::vector<Eigen::Vector3d>> ConnectedPieces(const TriangleMesh& mesh);

}  // namespace manipopt
