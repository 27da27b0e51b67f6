// Baseline of the paper's Table I: Zhang et al. (2016), a QP manipulability-maximising
// velocity controller towards a tip position (docs/method.md §10):
//   min ½θ̇ᵀθ̇ − κ ∇m(θ)ᵀθ̇   s.t.   Jᵥ θ̇ = β (p_d − pₑ(θ)),   ξ⁻ ≤ θ̇ ≤ ξ⁺,
//   ξ⁻ᵢ = max(−v_max,ᵢ, μ(θ⁻ᵢ − θᵢ)),   ξ⁺ᵢ = min(v_max,ᵢ, μ(θ⁺ᵢ − θᵢ)).
// Where the commanded tip velocity is out of the bounds' reach the equality is relaxed to
// Jᵥθ̇ = s·β(p_d − pₑ) with s ∈ [0, 1] pulled towards 1 by a weight W (an elastic equality, so
// every step has a solution; s = 1 whenever the paper's QP is feasible).
#pragma once

#include <Eigen/Core>

#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/baselines/controller.h>

namespace manipopt {

/// \brief Drives the tip from `start` to `target` (base frame) with the QP scheme above;
/// `max_velocity` has one value per joint.
ControllerRun RunZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                         const Eigen::Vector3d& target, const Eigen::VectorXd& max_velocity,
                         const ZhangQpOptions& options);

/// \brief The same to a pose: the equality takes all six rows of J, J θ̇ = s·β[p_d − pₑ;
/// log(R_d Rₑᵀ)] (the orientation rows), reached within options.loop.tolerance and
/// `orientation_tolerance` [rad]; a target without orientation is the position case.
ControllerRun RunZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                         const TipTarget& target, const Eigen::VectorXd& max_velocity,
                         const ZhangQpOptions& options, double orientation_tolerance = 0.01);

/// \brief Tracks a moving tip target for `steps` steps with the same QP, the equality
/// J_v θ̇ = ṗ_d + tracking_gain·(p_d − pₑ): resolved-rate control with the manipulability
/// gradient acting in the null space (the reactive baseline for end_effector_path).
ControllerRun TrackZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                           const TipReference& reference, int steps,
                           const Eigen::VectorXd& max_velocity, const ZhangQpOptions& options);

}  // namespace manipopt
