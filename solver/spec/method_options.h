// The options of the planning methods a config sets, as plain data: the sampling planner that
// initialises the optimiser and the Table I baselines' gains. The spec holds them
// (problem_spec.h) and the methods take them, so the spec needs none of the methods.
#pragma once

namespace manipopt {

/// OMPL RRT-Connect's settings (solver/gp/sampling_planner.h).
struct SamplingPlannerOptions {
  unsigned seed = 1;
  /// RRT-Connect iterations before giving up at half the clearance (half of them at the full one)
  long max_iterations = 20000;
  double clearance = 0.02;   ///< valid: every body this far from obstacles, no pair touching [m]
  double resolution = 0.01;  ///< largest joint step between checked states on an edge [rad]
};

/// The loop both baselines share (solver/baselines/controller.h).
struct ControllerLoop {
  double dt = 0.02;         ///< T [s]: θₖ₊₁ = θₖ + T·θ̇ₖ
  int max_steps = 2500;     ///< budget (50 s at T = 0.02 s)
  double tolerance = 1e-3;  ///< tip distance that counts as reached [m]
};

/// Zhang et al.'s QP controller (solver/baselines/zhang_qp.h).
struct ZhangQpOptions {
  ControllerLoop loop;  ///< T, step budget, tolerance
  // Defaults: the best of the Table I sweep (docs/baselines.md).
  double kappa = 200.0;         ///< κ: weight of the manipulability gradient [rad/s per unit ∇m]
  double beta = 0.5;            ///< β [1/s]: tip position gain
  double mu = 5.0;              ///< μ [1/s]: joint-limit gain
  double elastic_weight = 1e6;  ///< W: the price of not commanding the full tip velocity
  /// Tracking a path: the gain on the tip error added to the path's velocity [1/s].
  double tracking_gain = 10.0;
};

/// Chiaverini's damped least squares (solver/baselines/chiaverini_dls.h).
struct DlsOptions {
  ControllerLoop loop;  ///< T, step budget, tolerance
  // Defaults: the best of the Table I sweep (docs/baselines.md).
  double gain = 0.25;       ///< K_p [1/s] on the tip position error
  double beta = 0.0;        ///< β: damping on every singular value
  double epsilon = 0.2;     ///< ε: below this the smallest singular value is filtered
  double lambda_max = 0.2;  ///< λ_max: the filter's largest damping
};

}  // namespace manipopt
