// The dense collision check of a trajectory: clearance at samples close enough that no body
// point moves farther than a given step between two of them.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/trajectory.h"
#include "kinematics/collision_model.h"
#include "kinematics/robot_model.h"

namespace manipopt {

struct ClearanceCheck {
  double min_clearance = std::numeric_limits<double>::infinity();
  double time = 0.0;     ///< where the minimum is [s]
  std::string body;      ///< and between which body
  std::string obstacle;  ///< and which obstacle (or "<body> (self)" for a self-collision pair)
  long samples = 0;      ///< configurations checked
  /// The least clearance over bodies at each of `times`.
  std::vector<double> at_times;
};

/// \brief Checks `trajectory` at `times` (ascending) and, between consecutive ones, at enough
/// intermediate times that the chord of every body's key points (sphere centres, capsule end
/// points) is at most `max_step` metres.
ClearanceCheck CheckClearance(const Trajectory& trajectory, const RobotModel& robot,
                              const CollisionScene& scene, const std::vector<double>& times,
                              double max_step);

}  // namespace manipopt
