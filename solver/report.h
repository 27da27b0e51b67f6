// What a plan returns: the trajectories, their dense samples and the report (figures,
// requirements, status, timings), as plain values. report.json is written from it
// (solver/io/output_writers.h).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/requirement.h>

namespace manipopt {

/// A trajectory sampled every dt: the dense view that outputs and the report use.
struct DenseSamples {
  std::vector<double> times;
  /// Fixed-capacity vectors (n values each), so that sampling allocates nothing per sample.
  std::vector<JointVector> positions, velocities, accelerations;
  std::vector<double> manipulability;  ///< the configured index (manipulability.rows)
  std::vector<double> sigma_min;       ///< smallest singular value of the full J
  /// ‖J⁺ẋ‖∞ for a 1 cm/s tip motion along base x (+inf where that motion is impossible).
  std::vector<double> joint_speed_for_tip;
  /// Least body–obstacle clearance [m]; empty without obstacles.
  std::vector<double> clearance;
};

/// How closely a trajectory follows an end_effector_path (MeasurePathTracking).
struct PathTracking {
  bool checked = false;                           ///< false: no path
  int samples = 0;                                ///< sample times in the path's span
  double max_distance = 0.0, rms_distance = 0.0;  ///< [m]
  double max_angle = 0.0, rms_angle = 0.0;        ///< [rad]; 0 for a position path
  double worst_time = 0.0;  ///< where the distance (or, if relatively worse, the angle) peaks
};

struct Statistic {
  double avg = 0.0, min = 0.0, max = 0.0;
};
Statistic Summarise(const std::vector<double>& values);

/// How a plan ended.
enum class PlanStatus {
  kSolved,              ///< every requirement met
  kNotConverged,        ///< every one but `converged`: the solver stopped at a limit
  kRequirementsNotMet,  ///< another requirement is not met
  kFailed,              ///< no usable solution
};
/// "solved", "not_converged", "requirements_not_met", "failed" (report.json's `status`).
const char* ToString(PlanStatus status);
std::ostream& operator<<(std::ostream& out, PlanStatus status);

/// Wall time [ms] of each phase of a plan.
struct PlanTiming {
  double init = 0;    ///< initialisation (straight line, waypoints, OMPL, inverse kinematics)
  double build = 0;   ///< building the Ceres problem
  double solve = 0;   ///< Levenberg–Marquardt
  double check = 0;   ///< the dense collision checks
  double report = 0;  ///< the report's figures (dense sampling, limits)
  double total = 0;   ///< all of the plan
};

/// Where LM's time went (report.json's `solve_breakdown`), from Ceres' summaries, summed over
/// coarse-to-fine levels and re-solves. Times [ms]; the rest of timing_ms.solve is Ceres'
/// minimiser bookkeeping and the re-solve checks.
struct SolveBreakdown {
  int residual_evaluations = 0;  ///< one per step tried (and one at the start)
  int jacobian_evaluations = 0;  ///< one per step accepted (and one at the start)
  int rejected_steps = 0;        ///< steps LM tried and refused (their cost rose)
  double preprocess = 0.0;       ///< Ceres turning the problem into its program
  double residuals = 0.0;        ///< evaluating the residuals (the factors and Ceres' gathering)
  double jacobians = 0.0;        ///< evaluating residuals with Jacobians
  double linear_solver = 0.0;    ///< forming JᵀJ + λD, factorising it and solving
};

/// One start of a many-start plan (initialization.candidates) and how its solve ended.
struct CandidateOutcome {
  std::string start;  ///< "planner seed 3", "straight line"
  PlanStatus status = PlanStatus::kFailed;
  Statistic manipulability;        ///< of its optimised trajectory's dense samples
  double min_clearance = 0.0;      ///< the dense check's (0 without obstacles)
  std::vector<std::string> unmet;  ///< the requirements it did not meet
  bool chosen = false;
};

struct Report {
  PlanStatus status = PlanStatus::kFailed;
  std::string method;  ///< the planner: gp_manipulability, zhang_qp or chiaverini_dls
  /// How the initial trajectory was made: straight_line, waypoints or planner (what `auto`
  /// chose), with the planner's candidates listed under `candidates`.
  std::string initialization;
  /// LM iterations (of every coarse-to-fine level and re-solve), or a controller's steps.
  int iterations = 0;
  std::string termination;    ///< Ceres' termination type and message
  std::string linear_solver;  ///< Ceres' linear solver; "none" for a controller
  double m_max = 0.0;
  double duration = 0.0;  ///< T [s] (as given, or from `duration: auto`, then retimed)
  /// limits.retime: the factor the optimum's time was stretched by (1: it was within the speed
  /// limits; 0: retiming off).
  double retime_factor = 0.0;
  PlanTiming timing_ms;
  SolveBreakdown solve_breakdown;  ///< planner only; zeros for a controller
  Statistic manipulability_initial, manipulability_optimized;
  Statistic sigma_min_initial, sigma_min_optimized;
  double smoothness_initial = 0.0, smoothness_optimized = 0.0;
  double max_joint_speed = 0.0;         ///< max |θ̇_j| over the continuous trajectory and joints
  double max_joint_acceleration = 0.0;  ///< max |θ̈_j| over the continuous trajectory and joints
  double start_error = 0.0;             ///< max |θ(0) − start| over joints
  double goal_error = 0.0;              ///< max |θ(T) − goal| over joints
  double start_velocity_error = 0.0;    ///< max |θ̇(0) − start velocity| over joints
  double goal_velocity_error = 0.0;     ///< max |θ̇(T) − goal velocity| over joints
  double tip_error = 0.0;               ///< tip distance to end_effector.position [m] (if enabled)
  double tip_orientation_error = 0.0;   ///< a pose goal's rotation angle left [rad]
  /// Each end-effector waypoint: where the check looked (t) and the tip's distance and angle.
  struct WaypointError {
    double time = 0.0, distance = 0.0, angle = 0.0;
  };
  std::vector<WaypointError> waypoint_errors;
  /// With an end_effector_path: how closely the initial and the optimised trajectory follow it
  /// over the dense samples.
  PathTracking path_tracking_initial, path_tracking_optimized;
  /// max over time of ‖J⁺ẋ‖∞ for ẋ = 1 cm/s along x (the paper's singularity example).
  double tip_speed_joint_initial = 0.0, tip_speed_joint_optimized = 0.0;
  /// With obstacles: the dense check's least clearance [m], and where the optimised one is.
  bool collision_checked = false;
  double min_clearance_initial = 0.0, min_clearance_optimized = 0.0;
  std::string min_clearance_where;
  /// Which robot geometry the dense check measured (report.json's min_clearance.geometry).
  std::string checked_geometry;
  long collision_samples = 0;  ///< configurations the optimised trajectory's check visited
  /// Movable joints off the chain held still (a gripper's fingers: RobotModel::held_joints).
  std::vector<HeldJoint> held_joints;
  /// Reaching a tip position: the IK solutions scored, and the best straight line's minimum m.
  int ik_solutions = 0;
  int ik_collision_free = 0;  ///< of those, the ones clear of the obstacles (all without any)
  double ik_best_min_manipulability = 0.0;
  std::map<std::string, double> factor_costs;
  std::vector<Requirement> requirements;
  /// Empty, or why the optimum was set aside for an earlier LM iterate (or the initial
  /// trajectory): the optimum collided or crossed a position limit where the start did not.
  std::string fallback;
  /// A many-start plan's candidates, in order (empty for a single start); the report's other
  /// figures are the chosen one's, except timing_ms.total (the whole plan).
  std::vector<CandidateOutcome> candidates;
  /// Things a user should know that are not failures (e.g. a start on a double singularity).
  std::vector<std::string> warnings;

  bool all_requirements_met() const;
};

struct PlanResult {
  Trajectory initial;
  Trajectory optimized;
  DenseSamples initial_samples;
  DenseSamples optimized_samples;
  Report report;
};

}  // namespace manipopt
