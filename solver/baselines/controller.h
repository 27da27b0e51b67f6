// The loop both Table I baselines share: a velocity-level controller stepped at T until the tip
// is within tolerance of a target position or the step budget runs out (docs/method.md §10);
// and the same controllers tracking a timed tip path.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/method_options.h>

namespace manipopt {

struct ControllerRun {
  bool reached = false;
  std::vector<Eigen::VectorXd> positions;   ///< θₖ, k = 0 … steps
  std::vector<Eigen::VectorXd> velocities;  ///< θ̇ₖ applied over step k (zero after the last)
  double tip_error = 0.0;                   ///< at the last θ [m]
};

/// The joint velocity for one step, from the kinematics at θ (FK done; the law may add ∂J in
/// place) and the tip velocity to command (base frame): 3 rows, the linear velocity [m/s], or
/// 6, with the angular velocity [rad/s] below it (the rows of J in the same order).
using VelocityLaw =
    std::function<Eigen::VectorXd(KinematicsData* data, const Eigen::VectorXd& tip_velocity)>;

/// \brief Steps θ from `start` with `law` until the tip reaches `target` (within
/// loop.tolerance, and with an orientation within `orientation_tolerance` rad), commanding
/// gain·(p_d − p) and, with an orientation, gain·log(R_d Rᵀ) (the rotation vector that takes
/// the tip's orientation to the target's, base frame); each step is clamped to the joint
/// limits. A free axis is not supported (Error).
ControllerRun RunController(const RobotModel& robot, const Eigen::VectorXd& start,
                            const TipTarget& target, const ControllerLoop& loop, double gain,
                            const VelocityLaw& law, double orientation_tolerance = 0.01);

/// A moving tip target: its position and velocity (base frame) at time t.
using TipReference =
    std::function<void(double t, Eigen::Vector3d* position, Eigen::Vector3d* velocity)>;

/// \brief Resolved-rate tracking of a moving tip target: `steps` steps of loop.dt from `start`,
/// commanding ṗ_d(t) + gain·(p_d(t) − p). ControllerRun::tip_error is the largest distance to
/// p_d(t) over the steps.
ControllerRun RunTrackingController(const RobotModel& robot, const Eigen::VectorXd& start,
                                    const TipReference& reference, int steps,
                                    const ControllerLoop& loop, double gain,
                                    const VelocityLaw& law);

}  // namespace manipopt
