// RobotGeometry: the collision geometry of a chain's links as the URDF gives it, kept beside the
// kinematic model (as Pinocchio keeps its GeometryModel beside its Model): FK, Jacobians and the
// factors never read it; the collision scene is made from it (kinematics/collision_model.h).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <manipopt/kinematics/body_fit.h>
#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/resource_locator.h>
#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

/// \brief A collision body of a link, from a URDF <collision> element: a sphere stays a
/// sphere, a cylinder becomes the capsule around it, and a box the capsule around it along its
/// longest side (robot bodies are spheres and capsules; docs/collision.md). A link's meshes
/// give the bodies fitted to them (kinematics/body_fit.h), marked `fitted`.
struct CollisionPrimitive {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
  bool fitted = false;  ///< fitted to the link's meshes (else a URDF primitive)
};

/// A <collision> mesh of a link, loaded.
struct LinkMesh {
  std::string uri;   ///< as the URDF writes it (package://…, a path)
  std::string path;  ///< the file it was found at
  int line = 0;      ///< of the link element in the URDF
  /// The mesh in the link frame (the element's origin and scale applied).
  std::shared_ptr<const TriangleMesh> mesh;
};

/// \brief A <visual> element of a link, loaded for drawing only (the viewer, docs/viewer.md):
/// the kinematics, the factors and the collision model never read it.
struct LinkVisual {
  enum class Kind { kBox, kCylinder, kSphere, kMesh };
  Kind kind = Kind::kBox;
  /// In the link frame; identity for a mesh, whose vertices are already in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< a box's sides
  double radius = 0.0;                             ///< cylinder (along z), sphere
  double length = 0.0;                             ///< cylinder
  std::shared_ptr<const TriangleMesh> mesh;        ///< kMesh (the element's scale applied)
  /// The URDF material's colour, RGBA in [0, 1]; all negative when the URDF gives none.
  Eigen::Vector4d rgba = Eigen::Vector4d::Constant(-1.0);
};

/// The collision geometry of one link of the chain (and, if asked for, its visual geometry).
struct LinkGeometry {
  std::vector<CollisionPrimitive> collisions;
  std::vector<LinkMesh> meshes;
  /// How the fitted bodies (those of `collisions` marked fitted) fit `meshes`, all together.
  BodyFit fit;
  /// <collision> elements that gave no body, each described for the user (e.g. "mesh
  /// 'meshes/upper_arm.stl' (line 40): not loaded").
  std::vector<std::string> skipped;
  /// The <visual> elements (GeometryOptions::load_visuals), and those that could not be loaded,
  /// each described (a visual that fails to load never fails the robot: it is only drawn).
  std::vector<LinkVisual> visuals;
  std::vector<std::string> visuals_skipped;
};

/// How a URDF's collision meshes are found and turned into bodies.
struct GeometryOptions {
  /// Load and fit <collision> meshes. Off: they are listed in LinkGeometry::skipped (for
  /// kinematics only, or when nothing is checked for collision).
  bool load_meshes = true;
  /// Links whose meshes are not loaded (the config's collision.ignore_links).
  std::vector<std::string> ignore_links;
  PackageSearch packages;  ///< where package:// URIs are looked for
  FitOptions fit;
  /// Also load the <visual> elements (for the viewer); their meshes count against
  /// max_visual_triangles over the whole chain, and those beyond it are left out, described.
  bool load_visuals = false;
  long max_visual_triangles = 300000;
  /// Positions of movable joints off the chain (a gripper's fingers: the config's
  /// robot.fixed_joints), by joint name; the links beyond them are placed accordingly.
  std::vector<std::pair<std::string, double>> held_positions;
};

/// One LinkGeometry per link that moves with the chain, in RobotModel::links() order.
struct RobotGeometry {
  std::vector<LinkGeometry> links;
};

}  // namespace manipopt
