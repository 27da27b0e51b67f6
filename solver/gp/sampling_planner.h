// A collision-free joint-space path from OMPL's RRT-Connect, with the robot's collision bodies,
// the scene's obstacles and its self-collision pairs (FCL distances) as the validity checker,
// simplified by OMPL's path simplifier. Seeded and deterministic: every random number generator
// involved is seeded from the config, the tree uses exact nearest neighbours, and the planner stops
// after a fixed number of iterations rather than a time.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/method_options.h>

namespace manipopt {

struct SampledPath {
  bool found = false;
  std::string message;  ///< why not, when not found; how, when found at half the clearance
  std::vector<Eigen::VectorXd> points;  ///< start, …, goal (found only)
};

/// \brief Plans from start to goal within the joint limits (±π for unlimited joints); when no
/// path is found at options.clearance, once more at half of it (SampledPath::message says so).
SampledPath PlanCollisionFreePath(const RobotModel& robot, const CollisionScene& scene,
                                  const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                  const SamplingPlannerOptions& options);

}  // namespace manipopt
