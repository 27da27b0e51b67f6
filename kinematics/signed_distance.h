// Convex primitive shapes and the signed distance between a robot body (a sphere or a capsule)
// and an obstacle (a sphere, box, cylinder or capsule).
//
// A robot body is a core (a point or a segment) grown by its radius, so its distance is the
// core's distance less the radius. Separated cores, the usual case, go through FCL's libccd
// solver: its closed forms for sphere–box/capsule/cylinder/sphere and capsule–capsule, GJK
// otherwise, with witness points. A core inside an obstacle (penetration deeper than the
// radius, or contact) is computed here in closed form: FCL 0.7's EPA penetration aborts on an
// assertion in Debian's build for such configurations, which no config may reach.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/kinematics/mesh.h>

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace manipopt {

/// \brief A convex shape in its own frame: a sphere at the origin, a box centred on it,
/// a cylinder or capsule centred on it along z (`length` is the cylinder part; a capsule adds a
/// hemisphere of `radius` at each end), or a convex polytope (a piece of a mesh obstacle).
struct Shape {
  enum class Kind { kSphere, kBox, kCylinder, kCapsule, kConvex };
  Kind kind = Kind::kSphere;
  double radius = 0.0;                             ///< sphere, cylinder, capsule
  double length = 0.0;                             ///< cylinder, capsule
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box side lengths
  std::shared_ptr<const ConvexPolytope> convex;    ///< kConvex: its hull (shared, immutable)

  static Shape Sphere(double radius);
  static Shape Box(const Eigen::Vector3d& size);
  static Shape Cylinder(double radius, double length);
  static Shape Capsule(double radius, double length);
  static Shape Convex(std::shared_ptr<const ConvexPolytope> polytope);
  /// Radius of a sphere about the origin that contains the shape.
  double BoundingRadius() const;
};

/// "sphere", "box", "cylinder", "capsule" or "convex".
const char* ToString(Shape::Kind kind);
/// The primitive kinds only (a config writes them; convex pieces come from mesh files).
bool ParseShapeKind(const std::string& text, Shape::Kind* kind);

/// \brief The sizes a kind of shape takes (the config's keys `radius`, `length`, `size`) and
/// the least length it allows: what the config parser asks for and validation checks, so that
/// a new kind of shape is described here and in this file's distance code only.
struct ShapeSizes {
  bool radius = false, length = false, size = false;
  double min_length = 0.0;  ///< [m]: a capsule may be a sphere (0), a cylinder may not
};
ShapeSizes SizesOf(Shape::Kind kind);

/// \brief A shape with its FCL geometry, made once and reused for every query.
struct Geometry {
  explicit Geometry(const Shape& shape);
  Shape shape;
  std::shared_ptr<const fcl::CollisionGeometry<double>> fcl;
};

/// \brief A robot body: a point (sphere) or segment (capsule) core grown by a radius.
struct BodyGeometry {
  /// \param[in] shape a sphere or a capsule (throws std::invalid_argument otherwise).
  explicit BodyGeometry(const Shape& shape);
  Shape shape;    ///< the body as given
  Geometry core;  ///< radius 0
};

/// \brief The result of one signed-distance query between a body and an obstacle.
struct SignedDistance {
  double distance = 0.0;  ///< negative in penetration (minus the penetration depth)
  /// Witness point on the body's core (world frame): where a point fixed to the body moves the
  /// distance fastest. Any point on the line through it along direction gives the same
  /// first-order change.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// ∂distance/∂(body translation): the unit direction of increasing distance, or, where a
  /// capsule's core lies across a ridge of the obstacle's distance field, the blend of the two
  /// sides' directions that is the derivative there (shorter than 1).
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

/// \brief Signed distance between a body at body_pose and an obstacle at obstacle_pose.
SignedDistance ComputeSignedDistance(const BodyGeometry& body, const Eigen::Isometry3d& body_pose,
                                     const Geometry& obstacle,
                                     const Eigen::Isometry3d& obstacle_pose);

/// \brief Distance between two robot bodies (for self-collision), from their cores' exact
/// distance in FCL less both radii. `point` is on A's core, `point_b` on B's, and `direction`
/// the direction in which moving A increases the distance (moving B along −direction does).
/// Where the cores meet (penetration deeper than the radii allow for) the direction is zero.
SignedDistance ComputeBodyDistance(const BodyGeometry& a, const Eigen::Isometry3d& pose_a,
                                   const BodyGeometry& b, const Eigen::Isometry3d& pose_b,
                                   Eigen::Vector3d* point_b);

/// \brief Signed distance of a point (obstacle frame) to a shape, and its gradient: the
/// closed forms used in penetration, exposed for tests.
double PointSignedDistance(const Shape& shape, const Eigen::Vector3d& point,
                           Eigen::Vector3d* gradient);

}  // namespace manipopt
