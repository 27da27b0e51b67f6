// The URDF as urdfdom reads it, shared by its two readers: the kinematic chain (RobotModel,
// robot_model.cc) and the links' geometry (RobotGeometry, robot_geometry.cc). Internal: it
// exposes urdfdom's types and is not installed.
#pragma once

#include <string>

#include <Eigen/Geometry>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

namespace manipopt {

/// The largest length a URDF may give (origins, body sizes, prismatic limits, mesh vertices), in
/// m: anything beyond is a unit or typing mistake, and would make the kinematics lose every digit
/// (an origin of 1e300 m turns J into rounding; docs/kinematics.md).
constexpr double kMaxUrdfLength = 1e3;

/// \brief A URDF text, checked (UTF-8, no '%' urdfdom would print as a format) and parsed.
/// Throws manipopt::Error naming `source` when it is not a URDF.
class UrdfDocument {
 public:
  UrdfDocument(const std::string& xml, const std::string& source);
  /// Lets go of every link's children: urdfdom accepts some cyclic trees, whose shared_ptrs
  /// would otherwise never be freed.
  ~UrdfDocument();
  UrdfDocument(const UrdfDocument&) = delete;
  UrdfDocument& operator=(const UrdfDocument&) = delete;

  const urdf::ModelInterface& model() const { return *model_; }

 private:
  urdf::ModelInterfaceSharedPtr model_;
};

/// 1-based line of the element <tag ... name="value"> in `xml`, 0 if it cannot be found.
int LineOfElement(const std::string& xml, const std::string& tag, const std::string& value);

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose);

/// Finite, and at most kMaxUrdfLength from the frame it is given in.
bool IsPhysical(const Eigen::Isometry3d& t);

}  // namespace manipopt
