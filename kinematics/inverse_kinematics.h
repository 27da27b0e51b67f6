// Inverse kinematics for a tip position or pose: multi-start damped least squares within the
// joint limits, seeded, returning distinct solutions (for the reaching initialisation,
// docs/method.md §8); and the tip's error against such a target.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// What of a goal rotation a pose target holds.
enum class FreeAxis {
  kNone,  ///< the whole rotation
  kX,     ///< the tool's x axis only: any rotation about it is free (likewise y, z)
  kY,
  kZ,
};

/// A tip target in the base frame: a position, and optionally an orientation (all of it, or
/// only one tool axis).
struct TipTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> orientation;  ///< none: the position only
  FreeAxis free_axis = FreeAxis::kNone;
};

/// How far a tip pose is from a target: distance [m] and angle [rad] (0 without orientation;
/// with a free axis, the angle between the tool's axis and the target's).
struct TipError {
  double distance = 0.0;
  double angle = 0.0;
};
TipError MeasureTipError(const Eigen::Isometry3d& tip, const TipTarget& target);

struct PositionIkOptions {
  int solutions = 20;             ///< stop after this many distinct solutions
  int attempts = 400;             ///< random starts before giving up
  unsigned seed = 1;              ///< the starts come from std::mt19937(seed): deterministic
  int max_iterations = 100;       ///< damped Newton steps per start
  double tolerance = 1e-6;        ///< tip position error that counts as solved [m]
  double angle_tolerance = 1e-6;  ///< tip angle error that counts as solved [rad]
  double min_separation = 0.1;    ///< solutions closer than this in joint space (L2) are one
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

/// \brief The same for a tip target with an orientation: LM on the 6 rows, the rotation error
/// (a base-frame rotation vector) weighted by 0.2 m/rad against the position's.
PositionIkResult SolveTipIk(const RobotModel& robot, const TipTarget& target,
                            const PositionIkOptions& options);

/// \brief One damped least-squares descent from *q towards `target` (q changed in place, kept
/// within the limits): true if the tip reaches it within the tolerances. For following a moving
/// target from the last solution, which keeps to one IK branch.
bool RefineTipIk(const RobotModel& robot, const TipTarget& target, const PositionIkOptions& options,
                 Eigen::VectorXd* q);

/// \brief q with every revolute joint turned by whole turns to lie nearest `reference`, where
/// its limits allow: the same pose, without winding a joint once round on the way there.
Eigen::VectorXd WoundNearest(const RobotModel& robot, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& reference);

}  // namespace manipopt
