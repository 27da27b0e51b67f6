// An inspected configuration as JSON (one object, the line `manipopt inspect --json` prints),
// so that embedding code writes what the CLI writes.
#pragma once

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inspection.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// What `--collision` adds: the robot bodies and obstacles, the collision geometry left out
/// and why, and the signed distance of every body–obstacle pair at the configuration.
struct CollisionInspection {
  CollisionScene scene;
  std::vector<std::pair<std::string, std::string>> skipped;  ///< (link, why)
  std::vector<double> distances;                             ///< [body · obstacles + obstacle] [m]
  /// The link pairs checked for self-collision (docs/collision.md, "Self-collision").
  std::vector<std::pair<std::string, std::string>> self_pairs;
  /// The URDF's geometry (its meshes and the bodies fitted to them are listed).
  const RobotGeometry* geometry = nullptr;
};

/// \brief Writes one JSON object, no newline: q, within_limits, tip pose, the three indices,
/// singular values, 1/cond, J, ∇m, joint speeds for a 1 cm/s tip motion (null where
/// impossible), and with `collision` its bodies, skipped geometry and signed distances.
void WriteInspectionJson(const Inspection& inspection, const RobotModel& model,
                         const CollisionInspection* collision, std::ostream& out);

}  // namespace manipopt
