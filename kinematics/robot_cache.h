// Loaded robots, shared: setting one config key after another, planning many problems or
// replanning reads the same URDF and fits the same meshes again and again unless they are kept.
// A RobotModel and a RobotGeometry are immutable, so one loaded copy serves every problem that
// asks for the same URDF text and chain (the model) and, beside it, the same geometry options
// (the geometry): a key that changes only how meshes are fitted refits them and keeps the model.
#pragma once

#include <memory>
#include <string>

#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// The models, and the geometries, each cache keeps, least recently used dropped first.
constexpr int kRobotCacheSize = 8;

/// \brief RobotModel::FromUrdfFile, served from the cache when the URDF file's text, the base,
/// the tip and the held positions equal those of an earlier load in this process. Thread-safe;
/// errors are thrown as by FromUrdfFile and never kept.
std::shared_ptr<const RobotModel> LoadSharedRobot(const std::string& path, const std::string& base,
                                                  const std::string& tip,
                                                  const HeldPositions& held_positions = {});

/// \brief RobotGeometry::FromUrdfFile, served from the cache when the URDF file's text, the
/// model's links and the geometry options (the package folders as found now included) equal
/// those of an earlier load. A mesh edited on disk under an unchanged URDF is not re-read (load
/// with RobotGeometry::FromUrdfFile for that). Thread-safe; errors are never kept.
std::shared_ptr<const RobotGeometry> LoadSharedGeometry(const std::string& path,
                                                        const RobotModel& model,
                                                        const GeometryOptions& options);

/// How many robot models LoadSharedRobot has read from their URDF in this process (the others
/// came from the cache).
long RobotLoadCount();
/// How many geometries LoadSharedGeometry has read (meshes loaded and fitted).
long GeometryLoadCount();

}  // namespace manipopt
