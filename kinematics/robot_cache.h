// Loaded robots, shared: setting one config key after another, planning many problems or
// replanning reads the same URDF and fits the same meshes again and again unless the model is
// kept. A RobotModel is immutable, so one loaded copy serves every problem that asks for the
// same URDF text, chain and geometry options.
#pragma once

#include <memory>
#include <string>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// The robots LoadSharedRobot keeps, least recently used dropped first.
constexpr int kRobotCacheSize = 8;

/// \brief RobotModel::FromUrdfFile, served from the cache when the URDF file's text, the base,
/// the tip and the geometry options (the package folders as found now included) equal those of
/// an earlier load in this process. A mesh edited on disk under an unchanged URDF is not re-read
/// (load with RobotModel::FromUrdfFile for that). Thread-safe; errors are thrown as by
/// FromUrdfFile and never kept.
std::shared_ptr<const RobotModel> LoadSharedRobot(const std::string& path, const std::string& base,
                                                  const std::string& tip,
                                                  const GeometryOptions& geometry);

/// How many robots LoadSharedRobot has read from their URDF in this process (the others came from
/// the cache).
long RobotLoadCount();

}  // namespace manipopt
