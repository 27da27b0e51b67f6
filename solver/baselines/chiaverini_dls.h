// Baseline of the paper's Table I: Chiaverini (1997) singularity-robust damped least squares
// with numerical filtering, run as a velocity-level controller towards a tip position
// (docs/method.md §10). It lives in the library, not only in bench/, so that any scenario can be
// compared against it.
#pragma once

#include <Eigen/Core>

#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/baselines/controller.h>

namespace manipopt {

/// \brief The damped least-squares pseudo-inverse of a k×n Jacobian block (k ≤ n) with
/// Chiaverini's filter on its smallest singular value:
/// J# = Σ_{i<k} σᵢ/(σᵢ² + β²) vᵢuᵢᵀ + σ_k/(σ_k² + β² + λ²) v_k u_kᵀ,
/// λ² = 0 if σ_k ≥ ε, else (1 − (σ_k/ε)²)·λ²_max.
Eigen::MatrixXd FilteredDampedPseudoInverse(const Eigen::MatrixXd& jacobian,
                                            const DlsOptions& options);

/// \brief Drives the tip from `start` to `target` (base frame): θ̇ = J# K_p (p_d − pₑ) on the
/// translational rows, scaled down uniformly to respect `max_velocity` (one value per joint).
ControllerRun RunChiaveriniDls(const RobotModel& robot, const Eigen::VectorXd& start,
                               const Eigen::Vector3d& target, const Eigen::VectorXd& max_velocity,
                               const DlsOptions& options);

}  // namespace manipopt
