// Inverse kinematics for a tip position: multi-start damped least squares within the joint
// limits, seeded, returning distinct solutions (for the reaching initialisation, docs/method.md
// §8).
#pragma once

#include <vector>

#include <Eigen/Core>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

struct PositionIkOptions {
  int solutions = 20;           ///< stop after this many distinct solutions
  int attempts = 400;           ///< random starts before giving up
  unsigned seed = 1;            ///< the starts come from std::mt19937(seed): deterministic
  int max_iterations = 100;     ///< damped Newton steps per start
  double tolerance = 1e-6;      ///< tip position error that counts as solved [m]
  double min_separation = 0.1;  ///< solutions closer than this in joint space (L2) are one
};

struct PositionIkResult {
  std::vector<Eigen::VectorXd> solutions;  ///< in the order found
  int attempts = 0;                        ///< starts used
};

/// \brief Joint configurations within the limits (±π for unlimited joints) whose tip origin is
/// at `target` (base frame). Levenberg–Marquardt on the 3 translational rows from each random
/// start, each step projected onto the limits.
PositionIkResult SolvePositionIk(const RobotModel& robot, const Eigen::Vector3d& target,
                                 const PositionIkOptions& options);

}  // namespace manipopt
