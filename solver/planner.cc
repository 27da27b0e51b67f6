// Planner::Plan and the report's figures.
#include "solver/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <ceres/solver.h>

#include "core/error.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/kinematics.h"
#include "kinematics/manipulability.h"
#include "kinematics/max_manipulability.h"
#include "solver/baselines/run_baseline.h"
#include "solver/collision_check.h"
#include "solver/problem_builder.h"
#include "solver/sampling_planner.h"

namespace manipopt {
namespace {

using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

ceres::LinearSolverType ChooseLinearSolver(SolverSpec::LinearSolver choice, int num_parameters) {
  switch (choice) {
    case SolverSpec::LinearSolver::kDenseQr: return ceres::DENSE_QR;
    case SolverSpec::LinearSolver::kDenseNormalCholesky: return ceres::DENSE_NORMAL_CHOLESKY;
    case SolverSpec::LinearSolver::kSparseNormalCholesky: return ceres::SPARSE_NORMAL_CHOLESKY;
    case SolverSpec::LinearSolver::kAuto: break;
  }
  // Measured with manipopt_bench_planner (docs/results.md): dense normal equations win for
  // short chains, sparse Cholesky of the block-tridiagonal system for long ones.
  return num_parameters <= kAutoDenseMaxParameters ? ceres::DENSE_NORMAL_CHOLESKY
                                                   : ceres::SPARSE_NORMAL_CHOLESKY;
}

constexpr double kMinLmDiagonal = 1e4;

// 1 cm/s along base x, no rotation: the paper's Fig. 4 singularity example.
const Twist kTipTwist = (Twist() << 0.01, 0, 0, 0, 0, 0).finished();

double MaxOf(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, v);
  return m;
}

// Where m vanishes to second order (two singular values at once, or two singularities sharing
// one singular direction, as the UR10's straight elbow with wrist 2 at 0), ∇m = 0: the log
// factor cannot move a support state off such a point, so say so instead of failing silently.
std::vector<std::string> StuckAtSingularityWarnings(const Trajectory& initial,
                                                    const RobotModel& robot,
                                                    ManipulabilityRows rows) {
  std::vector<std::string> warnings;
  KinematicsData data(robot);
  JointVector gradient;
  for (int i = 0; i < initial.num_support_states(); ++i) {
    ComputeForwardKinematics(robot, initial.positions()[i], &data);
    const double m = ManipulabilityWithGradient(data, rows, &gradient);
    if (m < 1e-12 && gradient.norm() < 1e-9) {
      warnings.push_back(Format("support state %.0f (t = %.3g s)", i, initial.times()[i]) +
                         " of the initial trajectory is singular with a zero manipulability "
                         "gradient (m is second order there), so the manipulability factor "
                         "cannot move it; perturb the start, goal or waypoints");
    }
  }
  return warnings;
}

// A reaching spec with its goal configuration chosen: the goal held softly (goal covariance) and
// the tip by an end-effector factor on the last state.
ProblemSpec ReachingSpec(const ProblemSpec& spec, const Eigen::VectorXd& goal_configuration) {
  ProblemSpec resolved = spec;
  resolved.goal.reach = false;
  resolved.goal.fixed = false;
  resolved.goal.position = goal_configuration;
  // The "zero final velocity": the tip arrives at rest, exactly (unless asked free).
  resolved.goal.velocity_fixed = !spec.goal.velocity_free;
  resolved.end_effector.enabled = true;
  resolved.end_effector.position = spec.goal.end_effector;
  resolved.end_effector.index = -1;
  resolved.end_effector.covariance = spec.goal.end_effector_covariance;
  return resolved;
}

// A warm start on the spec's support grid: `initial` stretched over the duration (positions
// interpolated, velocities scaled by the stretch).
Trajectory OnSupportGrid(const Trajectory& initial, const TrajectorySpec& grid) {
  const int count = grid.support_states;
  const double scale = (initial.end_time() - initial.start_time()) / grid.duration;
  std::vector<double> times;
  std::vector<Eigen::VectorXd> positions(count), velocities(count);
  for (int i = 0; i < count; ++i) {
    times.push_back(grid.duration * i / (count - 1));
    initial.Evaluate(initial.start_time() + scale * times.back(), &positions[i], &velocities[i]);
    velocities[i] *= scale;
  }
  return Trajectory(times, positions, velocities);
}

// The reaching initialisation (method.md §8): inverse-kinematics solutions for the tip goal,
// each scored by the minimum manipulability along the straight line to it from the start; the
// best becomes the goal configuration, held softly (goal covariance), with the tip held by an
// end-effector factor on the last state.
ProblemSpec ResolveReachingGoal(const ProblemSpec& spec, const RobotModel& robot, Report* report) {
  PositionIkOptions options;
  options.solutions = spec.initialization.ik_solutions;
  options.attempts = 20 * spec.initialization.ik_solutions;
  options.seed = spec.initialization.ik_seed;
  const PositionIkResult ik = SolvePositionIk(robot, spec.goal.end_effector, options);
  if (ik.solutions.empty()) {
    throw Error("no inverse-kinematics solution within the joint limits in " +
                    std::to_string(ik.attempts) + " attempts: the target may be out of reach",
                "", "goal.end_effector");
  }
  ProblemSpec resolved = ReachingSpec(spec, ik.solutions.front());
  // Scored where the optimiser evaluates the trajectory: support states and interpolated
  // states (at least 8 per interval, so that a line's dip between support states is seen).
  std::vector<double> score_times;
  const int per_interval = std::max(spec.trajectory.interpolated_per_interval, 8);
  const int intervals = spec.trajectory.support_states - 1;
  for (int i = 0; i < intervals; ++i) {
    for (int k = 0; k <= per_interval; ++k) {
      score_times.push_back(spec.trajectory.duration * (i + k / (per_interval + 1.0)) / intervals);
    }
  }
  score_times.push_back(spec.trajectory.duration);
  double best = -1.0;
  KinematicsData data(robot);
  Eigen::VectorXd q, v, a;
  for (const Eigen::VectorXd& candidate : ik.solutions) {
    ProblemSpec line = resolved;
    line.goal.position = candidate;
    const Trajectory trajectory = InitialTrajectory(line);
    double worst = INFINITY;
    for (double t : score_times) {
      trajectory.Evaluate(t, &q, &v, &a);
      ComputeForwardKinematics(robot, q, &data);
      worst = std::min(worst, Manipulability(data.jacobian, spec.manipulability.rows));
    }
    if (worst > best) {
      best = worst;
      resolved.goal.position = candidate;
    }
  }
  report->ik_solutions = static_cast<int>(ik.solutions.size());
  report->ik_best_min_manipulability = best;
  return resolved;
}

}  // namespace

ceres::Solver::Options MakeSolverOptions(const SolverSpec& solver, int num_parameters) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ChooseLinearSolver(solver.linear_solver, num_parameters);
  options.max_num_iterations = solver.max_iterations;
  options.function_tolerance = solver.function_tolerance;
  options.gradient_tolerance = solver.gradient_tolerance;
  options.parameter_tolerance = solver.parameter_tolerance;
  options.initial_trust_region_radius = solver.initial_trust_region_radius;
  // Damp every parameter by at least kMinLmDiagonal/radius in unscaled units (as GTSAM's λI
  // does) instead of Ceres' default Jacobi-scaled damping: support velocities are only weakly
  // determined (Qc = 1e5 makes the GP prior nearly flat), so scaled damping lets the first LM
  // steps swing them by tens of rad/s into the velocity hinges, and the trust region then
  // collapses (docs/results.md, "LM damping").
  options.jacobi_scaling = false;
  options.min_lm_diagonal = kMinLmDiagonal;
  options.num_threads = 1;  // the kinematics cache is shared by the factors
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

double AutoDuration(const ProblemSpec& spec, const RobotModel& robot) {
  double duration = kAutoDurationMin;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const double distance = std::abs(spec.goal.position[j] - spec.start.position[j]);
    duration = std::max(duration, distance / (kAutoDurationSpeedFraction * spec.MaxVelocity(robot, j)));
  }
  const double steps = std::ceil(duration / spec.output.dt - 1e-9);
  if (!(steps <= 2e5)) {
    throw Error(Format("auto gives T = %.6g s, more than 200000 output samples; set a duration or "
                       "a larger output.dt", duration),
                "", "trajectory.duration");
  }
  return steps * spec.output.dt;
}

double SpeedLimitOvershoot(const Trajectory& trajectory, const ProblemSpec& spec,
                           const RobotModel& robot) {
  // Exact, not sampled: on an interval the Hermite velocity is the quadratic
  // v(s) = v0 + B·s + A·s², s ∈ [0, 1], with d = (q1 − q0)/Δ, B = 6d − 4v0 − 2v1,
  // A = 3(v0 + v1) − 6d; its extremes are at the ends or at s* = −B/(2A).
  double ratio = 0.0;
  const std::vector<double>& times = trajectory.times();
  for (size_t i = 0; i + 1 < times.size(); ++i) {
    const double dt = times[i + 1] - times[i];
    const Eigen::VectorXd& q0 = trajectory.positions()[i];
    const Eigen::VectorXd& q1 = trajectory.positions()[i + 1];
    const Eigen::VectorXd& v0 = trajectory.velocities()[i];
    const Eigen::VectorXd& v1 = trajectory.velocities()[i + 1];
    for (int j = 0; j < robot.num_joints(); ++j) {
      const double d = (q1[j] - q0[j]) / dt;
      const double b = 6 * d - 4 * v0[j] - 2 * v1[j], a = 3 * (v0[j] + v1[j]) - 6 * d;
      double peak = std::max(std::abs(v0[j]), std::abs(v1[j]));
      const double s = a != 0.0 ? -b / (2 * a) : -1.0;
      if (s > 0.0 && s < 1.0) peak = std::max(peak, std::abs(v0[j] + s * (b + s * a)));
      ratio = std::max(ratio, peak / spec.MaxVelocity(robot, j));
    }
  }
  return ratio;
}

Trajectory Stretched(const Trajectory& trajectory, double factor) {
  // The GP interpolation is cubic Hermite in (θ, θ̇): scaling the support times by s and the
  // velocities by 1/s gives exactly θ(t/s), so every speed is divided by s and the path kept.
  std::vector<double> times = trajectory.times();
  std::vector<Eigen::VectorXd> velocities = trajectory.velocities();
  for (double& t : times) t = trajectory.start_time() + factor * (t - trajectory.start_time());
  for (Eigen::VectorXd& v : velocities) v /= factor;
  return Trajectory(times, trajectory.positions(), velocities);
}

DenseSamples SampleDensely(const Trajectory& trajectory, const RobotModel& robot,
                           ManipulabilityRows rows, double dt) {
  DenseSamples s;
  s.times = trajectory.SampleTimes(dt);
  const size_t count = s.times.size();
  for (auto* series : {&s.positions, &s.velocities, &s.accelerations}) series->reserve(count);
  for (auto* series : {&s.manipulability, &s.sigma_min, &s.joint_speed_for_tip}) {
    series->reserve(count);
  }
  KinematicsData data(robot);
  Eigen::VectorXd q, v, a;
  for (double t : s.times) {
    trajectory.Evaluate(t, &q, &v, &a);
    s.positions.push_back(q);
    s.velocities.push_back(v);
    s.accelerations.push_back(a);
    ComputeForwardKinematics(robot, q, &data);
    s.manipulability.push_back(Manipulability(data.jacobian, rows));
    s.sigma_min.push_back(SmallestSingularValue(data.jacobian));
    s.joint_speed_for_tip.push_back(JointSpeedForTipTwist(data.jacobian, kTipTwist));
  }
  return s;
}

Statistic Summarise(const std::vector<double>& values) {
  Statistic s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  double sum = 0.0;
  for (double v : values) sum += v;
  s.avg = sum / values.size();
  return s;
}

bool Report::all_requirements_met() const {
  return std::all_of(requirements.begin(), requirements.end(),
                     [](const Requirement& r) { return r.met; });
}

Planner::Planner(ProblemSpec spec, std::shared_ptr<const RobotModel> robot)
    : spec_(std::move(spec)), robot_(std::move(robot)) {
  spec_.Validate(*robot_);
}

PlanResult Planner::Plan() const { return Solve(nullptr); }

PlanResult Planner::Plan(const Trajectory& initial) const {
  const int n = robot_->num_joints();
  bool usable = initial.num_support_states() >= 2 && initial.num_joints() == n &&
                initial.end_time() > initial.start_time();
  for (int i = 0; usable && i < initial.num_support_states(); ++i) {
    usable = initial.positions()[i].allFinite() && initial.velocities()[i].allFinite();
  }
  if (!usable) {
    throw Error("a warm start needs at least two finite states of " + std::to_string(n) +
                    " joints over a positive time span",
                "", "initial");
  }
  return Solve(&initial);
}

PlanResult Planner::Solve(const Trajectory* warm_start) const {
  if (spec_.planner.kind != MethodSpec::Kind::kGpManipulability) {
    return PlanWithBaseline(spec_, *robot_);
  }
  const Clock::time_point start = Clock::now();
  const int n = robot_->num_joints();
  PlanResult result;
  Report& report = result.report;
  // Reaching a tip position: choose the goal configuration first (a warm start brings its own);
  // the rest plans as usual.
  ProblemSpec spec = spec_;
  if (spec_.goal.reach) {
    spec = warm_start ? ReachingSpec(spec_, warm_start->positions().back())
                      : ResolveReachingGoal(spec_, *robot_, &report);
  }
  if (spec.trajectory.auto_duration) {
    spec.trajectory.duration = AutoDuration(spec, *robot_);
    spec.trajectory.auto_duration = false;
  }
  report.duration = spec.trajectory.duration;

  report.m_max = std::isnan(spec.manipulability.m_max)
                     ? EstimateMaxManipulability(*robot_, spec.manipulability.rows)
                     : spec.manipulability.m_max;
  Requirement initial_path{"initial_path_found", true, "not asked for"};
  if (warm_start) {
    result.initial = OnSupportGrid(*warm_start, spec.trajectory);
  } else if (spec.initialization.kind == InitializationSpec::Kind::kPlanner) {
    const SampledPath path =
        PlanCollisionFreePath(*robot_, MakeCollisionScene(spec, *robot_), spec.start.position,
                              spec.goal.position, spec.initialization.planner);
    if (path.found) {
      result.initial = TrajectoryAlongPath(path.points, spec.trajectory.support_states,
                                           spec.trajectory.duration);
      initial_path.detail = "RRT-Connect path with " + std::to_string(path.points.size()) +
                            " waypoints after simplification";
    } else {
      // Optimise from the straight line all the same: the result may still be usable.
      result.initial = InitialTrajectory(spec);
      initial_path = {"initial_path_found", false, path.message + "; started from the straight line"};
    }
  } else {
    result.initial = InitialTrajectory(spec);
  }
  const Clock::time_point initialised = Clock::now();
  if (spec.manipulability.enabled) {
    report.warnings = StuckAtSingularityWarnings(result.initial, *robot_, spec.manipulability.rows);
  }

  ProblemBuilder builder(spec, robot_, report.m_max);
  builder.Build(result.initial);
  const Clock::time_point built = Clock::now();

  const ceres::Solver::Options options =
      MakeSolverOptions(spec.solver, builder.num_parameters());
  ceres::Solver::Summary summary;
  std::string invalid;
  if (!options.IsValid(&invalid)) {
    report.status = "failed";
    report.termination = "invalid solver options: " + invalid;
  } else {
    ceres::Solve(options, &builder.problem(), &summary);
    report.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                         ": " + summary.message;
  }
  const Clock::time_point solved = Clock::now();
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  if (report.iterations < 0) report.iterations = 0;
  report.linear_solver = ceres::LinearSolverTypeToString(options.linear_solver_type);

  result.optimized = builder.CurrentTrajectory();
  report.factor_costs = builder.FactorCosts();
  if (spec.limits.velocity && spec.limits.retime) {
    const double factor = SpeedLimitOvershoot(result.optimized, spec, *robot_) / kRetimeTarget;
    const double stretched = factor * spec.trajectory.duration;
    report.retime_factor = 1.0;
    if (factor > 1.0 && stretched / spec.output.dt <= 2e5) {
      report.retime_factor = factor;
      result.optimized = Stretched(result.optimized, factor);
      report.duration = result.optimized.end_time();
      report.warnings.push_back(
          Format("the optimum overshot a speed limit by a factor %.6g; its time was stretched "
                 "by that factor to T = %.6g s (limits.retime)",
                 factor, report.duration));
    } else if (factor > 1.0 || std::isnan(factor)) {
      // Not stretched into a huge (or undefined) duration: velocity_limits reports the excess.
      report.warnings.push_back(Format("the optimum overshoots a speed limit by a factor %.6g, "
                                       "beyond what retiming stretches (200000 output samples)",
                                       factor));
    }
  }

  // Figures over dense samples of both trajectories.
  const double dt = spec.output.dt;
  result.initial_samples = SampleDensely(result.initial, *robot_, spec.manipulability.rows, dt);
  result.optimized_samples = SampleDensely(result.optimized, *robot_, spec.manipulability.rows, dt);
  const DenseSamples& opt = result.optimized_samples;
  report.manipulability_initial = Summarise(result.initial_samples.manipulability);
  report.manipulability_optimized = Summarise(opt.manipulability);
  report.sigma_min_initial = Summarise(result.initial_samples.sigma_min);
  report.sigma_min_optimized = Summarise(opt.sigma_min);
  const Eigen::MatrixXd qc = spec.QcMatrix(n);
  report.smoothness_initial = result.initial.SmoothnessCost(qc);
  report.smoothness_optimized = result.optimized.SmoothnessCost(qc);

  bool finite = true;
  double position_excess = 0.0, velocity_excess = 0.0;
  std::string position_where, velocity_where;
  for (size_t k = 0; k < opt.times.size(); ++k) {
    finite = finite && opt.positions[k].allFinite() && opt.velocities[k].allFinite();
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot_->joints()[j];
      const double speed = std::abs(opt.velocities[k][j]);
      report.max_joint_speed = std::max(report.max_joint_speed, speed);
      const double v_max = spec.MaxVelocity(*robot_, j);
      const double q = opt.positions[k][j];
      const double over = std::max(joint.lower - q, q - joint.upper);
      if (over > position_excess) {
        position_excess = over;
        position_where = joint.name + Format(" at t = %.3f s", opt.times[k]);
      }
      if (speed - v_max > velocity_excess) {
        velocity_excess = speed - v_max;
        velocity_where = joint.name + Format(" at t = %.3f s", opt.times[k]);
      }
    }
  }
  report.start_error = (opt.positions.front() - spec.start.position).lpNorm<Eigen::Infinity>();
  report.goal_error = (opt.positions.back() - spec.goal.position).lpNorm<Eigen::Infinity>();

  report.tip_speed_joint_initial = MaxOf(result.initial_samples.joint_speed_for_tip);
  report.tip_speed_joint_optimized = MaxOf(opt.joint_speed_for_tip);

  ClearanceCheck clearance;
  if (spec.CollisionActive()) {
    const CollisionScene scene = MakeCollisionScene(spec, *robot_);
    const double step = spec.collision.check_step;
    const ClearanceCheck initial = CheckClearance(result.initial, *robot_, scene,
                                                  result.initial_samples.times, step);
    clearance = CheckClearance(result.optimized, *robot_, scene, opt.times, step);
    result.initial_samples.clearance = initial.at_times;
    result.optimized_samples.clearance = clearance.at_times;
    report.collision_checked = true;
    report.min_clearance_initial = initial.min_clearance;
    report.min_clearance_optimized = clearance.min_clearance;
    report.min_clearance_where = clearance.body + " to " + clearance.obstacle +
                                 Format(" at t = %.3f s", clearance.time);
    report.collision_samples = clearance.samples;
  }

  const double boundary = spec.requirements.boundary_tolerance;
  const double limit = spec.requirements.limit_tolerance;
  const bool usable = summary.IsSolutionUsable() && finite;
  report.requirements = {
      {"solver_usable", usable, report.termination},
      // A boundary held with fixed: false is a soft prior the user chose: not a requirement.
      {"start_kept", !spec.start.fixed || report.start_error <= boundary,
       Format("max |q(0) - start| = %.3g (tolerance %.3g)", report.start_error, boundary)},
      {"goal_kept", !spec.goal.fixed || report.goal_error <= boundary,
       Format("max |q(T) - goal| = %.3g (tolerance %.3g)", report.goal_error, boundary)},
      {"position_limits", position_excess <= limit,
       position_excess > 0 ? Format("exceeded by %.3g", position_excess) + " (" + position_where + ")"
                           : "within limits"},
      {"velocity_limits", velocity_excess <= limit,
       velocity_excess > 0 ? Format("exceeded by %.3g", velocity_excess) + " (" + velocity_where + ")"
                           : "within limits"},
  };
  if (spec.initialization.kind == InitializationSpec::Kind::kPlanner) {
    report.requirements.push_back(initial_path);
  }
  if (report.collision_checked) {
    const double needed = spec.requirements.min_clearance;
    report.requirements.push_back(
        {"collision_free", clearance.min_clearance >= needed,
         Format("least clearance %.3g m", clearance.min_clearance, 0) + " (" +
             report.min_clearance_where + Format("; required %.3g m)", needed)});
  }
  if (spec.end_effector.enabled) {
    KinematicsData data(*robot_);
    ComputeForwardKinematics(*robot_, result.optimized.positions()[spec.EndEffectorIndex()], &data);
    report.tip_error = (data.tip_pose.translation() - spec.end_effector.position).norm();
    const double tolerance = spec.requirements.tip_tolerance;
    report.requirements.push_back(
        {"end_effector_reached", report.tip_error <= tolerance,
         Format("tip %.3g m from the goal (tolerance %.3g m)", report.tip_error, tolerance)});
  }
  report.status = !usable ? "failed" : report.all_requirements_met() ? "solved"
                                                                     : "requirements_not_met";
  report.timing_ms.init = Milliseconds(start, initialised);
  report.timing_ms.build = Milliseconds(initialised, built);
  report.timing_ms.solve = Milliseconds(built, solved);
  report.timing_ms.total = Milliseconds(start, solved);
  return result;
}

}  // namespace manipopt
