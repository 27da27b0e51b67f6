// RobotGeometry: the collision geometry of a chain's links as the URDF gives it, kept beside the
// kinematic model (as Pinocchio keeps its GeometryModel beside its Model): FK, Jacobians and the
// factors never read it; the collision scene is made from it (kinematics/collision_model.h).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

/// \brief A collision body of a link, from a URDF <collision> element: a sphere stays a
/// sphere, a cylinder becomes the capsule around it, and a box the capsule around it along its
/// longest side (robot bodies are spheres and capsules; docs/collision.md). Meshes give no body:
/// LinkGeometry::skipped records them, and a problem with collision checking refuses a link
/// that has any unless the config replaces or ignores it (docs/collision.md).
struct CollisionPrimitive {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
};

/// The collision geometry of one link of the chain.
struct LinkGeometry {
  std::vector<CollisionPrimitive> collisions;
  /// <collision> elements that gave no body, each described for the user (e.g. "mesh
  /// 'meshes/upper_arm.stl' (line 40)").
  std::vector<std::string> skipped;
};

/// One LinkGeometry per link of the chain, in RobotModel::links() order.
struct RobotGeometry {
  std::vector<LinkGeometry> links;
};

}  // namespace manipopt
