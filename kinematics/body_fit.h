// Planning bodies fitted to a link's collision mesh: a few capsules and spheres whose union
// contains every point of the mesh's surface (conservative) with as little extra volume as the
// count allows (tight). The method and its measurements: docs/collision.md, "Bodies fitted to
// meshes".
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

/// The config's `collision.fit` keys.
struct FitOptions {
  int max_bodies = 4;         ///< per link
  double volume_ratio = 1.5;  ///< stop splitting once the bodies' volume is within this × mesh's
  double padding = 0.0;       ///< [m] added to every fitted radius
};

/// One fitted body: a sphere or a capsule (its core along the local z of `origin`).
struct FittedBody {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the mesh's frame
};

/// The bodies fitted to one mesh and how well they fit.
struct BodyFit {
  std::vector<FittedBody> bodies;
  /// The largest distance of a mesh vertex outside every body [m]: 0 when all are covered
  /// (rounding aside: at most 1e-9).
  double max_outside = 0.0;
  double mesh_volume = 0.0;    ///< [m³]: enclosed volume of a closed mesh, else its hull's
  bool mesh_closed = false;    ///< every edge shared by exactly two triangles
  double bodies_volume = 0.0;  ///< [m³]: of the bodies' union (estimated on a grid, ±3 %)
  /// bodies_volume / mesh_volume (the tightness; 1 would be exact).
  double volume_ratio() const { return mesh_volume > 0.0 ? bodies_volume / mesh_volume : 0.0; }
};

/// \brief Fits up to options.max_bodies spheres and capsules to the mesh (any triangles; in the
/// frame the bodies are wanted in). Deterministic. The mesh needs at least one triangle.
BodyFit FitBodies(const TriangleMesh& mesh, const FitOptions& options);

/// Signed distance from a point to a fitted body (negative inside).
double DistanceToBody(const FittedBody& body, const Eigen::Vector3d& point);

}  // namespace manipopt
