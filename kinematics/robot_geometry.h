// RobotGeometry: the collision (and, for drawing, visual) geometry of a chain's links as the URDF
// gives it, read beside the kinematic model (as Pinocchio builds its GeometryModel beside its
// Model): FK, Jacobians and the factors never read it; the collision scene is made from it
// (kinematics/collision_model.h).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <manipopt/kinematics/body_fit.h>
#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/resource_locator.h>
#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

class RobotModel;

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
};

/// One LinkGeometry per link that moves with the chain, in RobotModel::links() order.
struct RobotGeometry {
  std::vector<LinkGeometry> links;

  /// What is derived from the geometry once, on first use, and kept with it (copies share it):
  /// the default self-collision pairs (SampledSelfPairs, kinematics/self_collision.h), sampled
  /// with the model first asked with: use a geometry with the model it was read for (held
  /// joints included), and change `links` on a fresh RobotGeometry, not on one that was used.
  struct Derived {
    std::once_flag self_pairs_once;
    std::vector<std::pair<int, int>> self_pairs;
  };
  Derived& derived() const { return *derived_; }

  /// \brief Reads the geometry of `model`'s links from the URDF the model was read from.
  /// Throws manipopt::Error for a mesh that cannot be found or read, a collision element of no
  /// or unphysical size, or a link of the model the URDF does not have.
  /// \param[in] path the URDF file; relative mesh paths are resolved against its folder.
  static RobotGeometry FromUrdfFile(const RobotModel& model, const std::string& path,
                                    const GeometryOptions& options = {});
  /// \param[in] source_name how errors name the source; relative mesh paths are resolved against
  /// its folder.
  static RobotGeometry FromUrdfString(const RobotModel& model, const std::string& xml,
                                      const std::string& source_name = "<string>",
                                      const GeometryOptions& options = {});
  /// No geometry: an empty LinkGeometry for each of `model`'s links (a robot checked against
  /// hand-placed collision.bodies only, or not at all).
  static RobotGeometry None(const RobotModel& model);

 private:
  std::shared_ptr<Derived> derived_ = std::make_shared<Derived>();
};

}  // namespace manipopt
