// The dense collision check of a trajectory: clearance at samples close enough that no body
// point moves farther than a given step between two of them.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// The most configurations one dense check visits (about 10–30 s of queries).
constexpr double kMaxCollisionCheckSamples = 2e7;

struct ClearanceCheck {
  double min_clearance = std::numeric_limits<double>::infinity();
  double time = 0.0;     ///< where the minimum is [s]
  std::string body;      ///< and between which body
  std::string obstacle;  ///< and which obstacle (or "<body> (self)" for a self-collision pair)
  long samples = 0;      ///< configurations checked
  /// The least clearance over bodies at each of `times`.
  std::vector<double> at_times;
  /// False when the check stopped at kMaxCollisionCheckSamples (at incomplete_at [s]) before
  /// reaching the end: the trajectory beyond it is unchecked, and nothing may call it
  /// collision-free.
  bool complete = true;
  double incomplete_at = 0.0;
};

/// The least clearance of one configuration, and between what.
struct ConfigurationClearance {
  double clearance = std::numeric_limits<double>::infinity();  ///< [m]
  std::string body, other;  ///< the body, and the obstacle or "<body> (self)"
  /// The least clearance to the obstacles alone (the self-collision pairs left out) [m].
  double obstacle_clearance = std::numeric_limits<double>::infinity();
};

/// \brief Whether the joint-space straight line from `from` to `to` (at `steps` + 1 evenly
/// spaced configurations) brings a self-collision pair of the scene into contact: a UR elbow
/// turned past ±π does, and no path between the two avoids it.
bool LineTouchesItself(const RobotModel& robot, const CollisionScene& scene,
                       const Eigen::VectorXd& from, const Eigen::VectorXd& to, int steps = 100);

/// \brief q wound nearest `start` (WoundNearest); if the straight line there passes the arm
/// through itself, the first single joint turned a whole turn the other way that avoids it (a
/// UR elbow reached through ±π is reached through 0 instead); else the nearest.
Eigen::VectorXd UnfoldedNearest(const RobotModel& robot, const CollisionScene& scene,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& start);

/// \brief Configuration q measured as CheckClearance measures each sample: the bodies (with
/// meshes, the links that have them by their meshes) against the obstacles, and the
/// self-collision pairs.
ConfigurationClearance MeasureConfiguration(const RobotModel& robot, const CollisionScene& scene,
                                            const Eigen::VectorXd& q);

/// \brief Checks `trajectory` at `times` (ascending) and, between consecutive ones, at enough
/// intermediate times that the chord of every body's key points (sphere centres, capsule end
/// points) is at most `max_step` metres, up to `max_samples` configurations (then it says so:
/// ClearanceCheck::complete).
ClearanceCheck CheckClearance(const Trajectory& trajectory, const RobotModel& robot,
                              const CollisionScene& scene, const std::vector<double>& times,
                              double max_step, double max_samples = kMaxCollisionCheckSamples);

}  // namespace manipopt
