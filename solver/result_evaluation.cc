// EvaluateResult: the shared judgement of a planned trajectory.
#include <manipopt/solver/result_evaluation.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/helper_thread.h>
#include <manipopt/solver/spec/archive.h>

namespace manipopt {
namespace {

// 1 cm/s along base x, no rotation: the paper's Fig. 4 singularity example.
const Twist kTipTwist = (Twist() << 0.01, 0, 0, 0, 0, 0).finished();

using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// printf of up to four numbers; a non-finite one reads "not finite" (a report never says nan).
std::string Format(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c, d);
  std::string text = buffer;
  if (std::isfinite(a) && std::isfinite(b) && std::isfinite(c) && std::isfinite(d)) return text;
  for (const char* token : {"-nan", "nan", "-inf", "inf"}) {
    for (size_t at = text.find(token); at != std::string::npos; at = text.find(token, at)) {
      text.replace(at, std::strlen(token), "not finite");
      at += 10;
    }
  }
  return text;
}

double MaxOf(const std::vector<double>& values) {
  double m = 0.0;
  for (double v : values) m = std::max(m, v);
  return m;
}

// Where on [0, 1] the quadratic a·s² + b·s + c vanishes, appended to *roots.
void RootsInUnitInterval(double a, double b, double c, std::vector<double>* roots) {
  roots->clear();
  if (a == 0.0) {
    if (b != 0.0) roots->push_back(-c / b);
  } else {
    const double discriminant = b * b - 4 * a * c;
    if (discriminant >= 0.0) {
      // The stable pair of roots (no cancellation).
      const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
      roots->push_back(q / a);
      if (q != 0.0) roots->push_back(c / q);
    }
  }
  roots->erase(
      std::remove_if(roots->begin(), roots->end(), [](double s) { return !(s > 0.0 && s < 1.0); }),
      roots->end());
}

std::string Where(const RobotModel& robot, int joint, double time) {
  return robot.joints()[joint].name + Format(" at t = %.3f s", time);
}

// The largest |x_j(t)| of a trajectory, and its excess over a per-joint limit (+inf: none).
struct MagnitudePeak {
  double max = 0.0, ratio = 0.0, excess = 0.0, time = 0.0;
  int joint = -1;  ///< of the largest excess; −1: within the limits everywhere

  void Add(int j, double value, double limit, double t) {
    const double magnitude = std::abs(value);
    if (!std::isfinite(magnitude)) {
      max = ratio = excess = INFINITY;
      time = t;
      joint = j;
      return;
    }
    max = std::max(max, magnitude);
    if (std::isfinite(limit)) ratio = std::max(ratio, magnitude / limit);
    if (magnitude - limit > excess) {
      excess = magnitude - limit;
      time = t;
      joint = j;
    }
  }
};

// limits.retime: where the trajectory overshoots a speed or acceleration limit, the same path
// slower. A stretch by s divides speeds by s and accelerations by s².
// Not with timed waypoints or a tip path: their times are part of the task (velocity_limits
// reports an overshoot the optimiser could not remove).
void RetimeWhereAllowed(const ProblemSpec& spec, const RobotModel& robot, PlanResult* result) {
  Report& report = result->report;
  if ((spec.limits.velocity || spec.HasAccelerationLimits()) && spec.MayRetime()) {
    const LimitExtrema before = ComputeLimitExtrema(result->optimized, spec, robot);
    const double factor =
        std::max(spec.limits.velocity ? before.max_speed_ratio / kRetimeTarget : 0.0,
                 std::sqrt(before.max_acceleration_ratio / kRetimeTarget));
    const double duration = result->optimized.end_time() - result->optimized.start_time();
    report.retime_factor = 1.0;
    if (factor > 1.0 && factor * duration / spec.output.dt <= kMaxOutputSamples) {
      report.retime_factor = factor;
      result->optimized = Stretched(result->optimized, factor);
      report.warnings.push_back(
          Format("the trajectory overshot a speed or acceleration limit: its time was "
                 "stretched by a factor %.6g to T = %.6g s (limits.retime)",
                 factor, factor * duration));
    } else if (factor > 1.0 || std::isnan(factor)) {
      // Not stretched into a huge (or undefined) duration: velocity_limits or
      // acceleration_limits reports the excess.
      report.warnings.push_back(
          Format("the trajectory overshoots a speed or acceleration limit: it needs a stretch "
                 "by a factor %.6g, beyond what retiming makes (%.0f output samples)",
                 factor, kMaxOutputSamples));
    }
  }
}

// Both trajectories sampled densely, once: the figures here, the checks and writers after.
void SampleFigures(const ProblemSpec& spec, const RobotModel& robot,
                   const EvaluationOptions& options, PlanResult* result) {
  Report& report = result->report;
  const DenseSamples& opt = result->optimized_samples;
  const int n = robot.num_joints();
  const double dt = spec.output.dt;
  const ManipulabilityRows rows = spec.manipulability.rows;
  result->initial_samples =
      options.initial_samples
          ? options.initial_samples()
          : SampleDensely(result->initial, robot, rows, dt, options.threads, options.figures);
  result->optimized_samples =
      SampleDensely(result->optimized, robot, rows, dt, options.threads, options.figures);
  report.duration = result->optimized.end_time() - result->optimized.start_time();
  report.manipulability_initial = Summarise(result->initial_samples.manipulability);
  report.manipulability_optimized = Summarise(opt.manipulability);
  report.sigma_min_initial = Summarise(result->initial_samples.sigma_min);
  report.sigma_min_optimized = Summarise(opt.sigma_min);
  const Eigen::MatrixXd qc = spec.QcMatrix(n);
  report.smoothness_initial = result->initial.SmoothnessCost(qc);
  report.smoothness_optimized = result->optimized.SmoothnessCost(qc);
  report.tip_speed_joint_initial = MaxOf(result->initial_samples.joint_speed_for_tip);
  report.tip_speed_joint_optimized = MaxOf(opt.joint_speed_for_tip);
}

bool IsFinite(const Trajectory& trajectory) {
  bool finite = true;
  for (size_t i = 0; i < trajectory.times().size(); ++i) {
    finite =
        finite && trajectory.positions()[i].allFinite() && trajectory.velocities()[i].allFinite();
  }
  return finite;
}

// solver_usable, converged, start_kept, goal_kept, the three limits and initial_path_found.
void CheckSolveBoundariesAndLimits(const ProblemSpec& spec, const RobotModel& robot,
                                   const RunOutcome& outcome, bool finite, PlanResult* result) {
  Report& report = result->report;
  const int n = robot.num_joints();
  // Limits of the continuous trajectory, not of the printed samples.
  const LimitExtrema limits = ComputeLimitExtrema(result->optimized, spec, robot);
  report.max_joint_speed = limits.max_speed;
  report.max_joint_acceleration = limits.max_acceleration;

  // Boundary states: positions where held, velocities where held (the default).
  Eigen::VectorXd q0, v0, q1, v1;
  result->optimized.Evaluate(result->optimized.start_time(), &q0, &v0);
  result->optimized.Evaluate(result->optimized.end_time(), &q1, &v1);
  auto velocity_error = [n](const BoundarySpec& b, const Eigen::VectorXd& v) {
    const Eigen::VectorXd wanted = b.velocity.size() ? b.velocity : Eigen::VectorXd::Zero(n);
    return (v - wanted).lpNorm<Eigen::Infinity>();
  };
  report.start_error = (q0 - spec.start.position).lpNorm<Eigen::Infinity>();
  report.start_velocity_error = velocity_error(spec.start, v0);
  if (spec.goal.position.size() == n && !spec.goal.position_free) {
    report.goal_error = (q1 - spec.goal.position).lpNorm<Eigen::Infinity>();
  }
  report.goal_velocity_error = velocity_error(spec.goal, v1);
  const double boundary = spec.requirements.boundary_tolerance;
  auto boundary_requirement = [&](const char* name, const BoundarySpec& b, bool check_position,
                                  double position_error, double velocity_error) {
    const bool held_velocity = b.velocity_hold == BoundarySpec::VelocityHold::kExact;
    const bool position_ok = !check_position || position_error <= boundary;
    const bool velocity_ok = !held_velocity || velocity_error <= boundary;
    std::string detail =
        check_position ? Format("max |q - wanted| = %.3g", position_error) : "position not held";
    detail += held_velocity ? Format(", max |qd - wanted| = %.3g", velocity_error)
                            : ", velocity not held";
    detail += Format(" (tolerance %.3g)", boundary);
    return Requirement{name, position_ok && velocity_ok, detail};
  };

  report.requirements.clear();
  report.requirements.push_back(
      {"solver_usable", outcome.usable && finite,
       finite ? outcome.termination : outcome.termination + "; the trajectory is not finite"});
  const bool accept_early = spec.solver.accept_early_stop;
  report.requirements.push_back(
      {"converged", outcome.converged || accept_early,
       outcome.converged ? "converged"
       : accept_early    ? "stopped before converging (accepted: solver.accept_early_stop)"
                         : "stopped before converging: " + outcome.termination});
  if (!outcome.converged) {
    const bool optimiser = spec.planner.kind == MethodSpec::Kind::kGpManipulability;
    report.warnings.push_back(
        "stopped before converging (" + outcome.termination +
        (optimiser ? Format("; solver.max_iterations = %.0f)", spec.solver.max_iterations)
                   : std::string(")")));
  }
  report.requirements.push_back(boundary_requirement(
      "start_kept", spec.start, spec.start.fixed, report.start_error, report.start_velocity_error));
  report.requirements.push_back(boundary_requirement(
      "goal_kept", spec.goal, spec.goal.fixed && !outcome.goal_is_tip && !spec.goal.reach,
      report.goal_error, report.goal_velocity_error));
  auto limit_requirement = [&](const char* name, double excess, int joint, double time) {
    const std::string by =
        std::isfinite(excess) ? Format("exceeded by %.3g", excess) : std::string("not finite");
    return Requirement{name, excess <= spec.requirements.limit_tolerance,
                       joint >= 0 ? by + " (" + Where(robot, joint, time) + ")" : "within limits"};
  };
  report.requirements.push_back(limit_requirement("position_limits", limits.position_excess,
                                                  limits.position_joint, limits.position_time));
  report.requirements.push_back(limit_requirement("velocity_limits", limits.velocity_excess,
                                                  limits.velocity_joint, limits.velocity_time));
  report.requirements.push_back(
      spec.HasAccelerationLimits()
          ? limit_requirement("acceleration_limits", limits.acceleration_excess,
                              limits.acceleration_joint, limits.acceleration_time)
          : Requirement{"acceleration_limits", true,
                        "no acceleration limits (" + KeyOf(spec, &spec.limits.max_acceleration) +
                            " not set; a URDF carries none)"});
  // Every report lists the same twelve requirements in the same order, whatever the planner or
  // problem; one that does not apply is met and says why.
  report.requirements.push_back(outcome.initial_path_asked
                                    ? outcome.initial_path
                                    : Requirement{"initial_path_found", true,
                                                  "not asked for (initialization is not planner)"});
}

// collision_free: the dense check of both trajectories against the real geometry.
void CheckCollision(const ProblemSpec& spec, const RobotModel& robot, bool finite,
                    const CollisionScene* given_scene, PlanResult* result) {
  Report& report = result->report;
  DenseSamples& opt = result->optimized_samples;
  if (spec.CollisionActive() && !finite) {
    // No distance query on non-finite configurations (FCL asserts on them): said, not skipped.
    report.requirements.push_back(
        {"collision_free", false, "not checked: the trajectory is not finite"});
  } else if (spec.CollisionActive() && !given_scene) {
    report.requirements.push_back(
        {"collision_free", false, "not checked: no collision scene was given to check against"});
  } else if (spec.CollisionActive()) {
    const CollisionScene& scene = *given_scene;
    const double step = spec.collision.check_step;
    const ClearanceCheck initial =
        CheckClearance(result->initial, robot, scene, result->initial_samples.times, step);
    const ClearanceCheck clearance =
        CheckClearance(result->optimized, robot, scene, opt.times, step);
    result->initial_samples.clearance = initial.at_times;
    opt.clearance = clearance.at_times;
    report.collision_checked = true;
    for (const std::string& warning : scene.warnings) report.warnings.push_back(warning);
    report.min_clearance_initial = initial.min_clearance;
    report.min_clearance_optimized = clearance.min_clearance;
    report.min_clearance_where =
        clearance.body + " to " + clearance.obstacle + Format(" at t = %.3f s", clearance.time);
    report.collision_samples = clearance.samples;
    report.checked_geometry = scene.checked_geometry;
    const double needed = spec.requirements.min_clearance;
    std::string detail = Format("least clearance %.3g m", clearance.min_clearance) + " (" +
                         report.min_clearance_where + Format("; required %.3g m)", needed);
    if (!clearance.complete) {
      detail = Format(
                   "the dense check stopped at %.0f configurations at t = %.3f s, before the "
                   "end: the rest is unchecked; ",
                   kMaxCollisionCheckSamples, clearance.incomplete_at) +
               detail;
      report.warnings.push_back("the dense collision check did not finish (" + detail + ")");
    }
    report.requirements.push_back(
        {"collision_free", clearance.complete && clearance.min_clearance >= needed, detail});
  }
  if (!spec.CollisionActive()) {
    report.requirements.push_back(
        {"collision_free", true,
         spec.collision.enabled
             ? "no obstacles and no self-collision pairs: nothing to collide with"
             : "not checked: collision.enabled is false"});
  }
}

// end_effector_reached: the tip goal on its support state.
void CheckTipGoal(const ProblemSpec& spec, const RobotModel& robot, const RunOutcome& outcome,
                  PlanResult* result) {
  Report& report = result->report;
  if (outcome.tip_goal) {
    KinematicsData data(robot);
    const int state =
        outcome.tip_state < 0 ? result->optimized.num_support_states() - 1 : outcome.tip_state;
    ComputeForwardKinematics(robot, result->optimized.positions()[state], &data);
    TipTarget target;
    target.position = outcome.tip_target;
    target.orientation = outcome.tip_orientation;
    target.free_axis = outcome.tip_free_axis;
    const TipError miss = MeasureTipError(data.tip_pose, target);
    report.tip_error = miss.distance;
    report.tip_orientation_error = miss.angle;
    const double tolerance =
        outcome.tip_position_tolerance.value_or(spec.requirements.tip_tolerance);
    if (outcome.tip_orientation) {
      const double angle_tolerance = outcome.tip_orientation_tolerance;
      report.requirements.push_back(
          {"end_effector_reached", miss.distance <= tolerance && miss.angle <= angle_tolerance,
           Format("tip %.3g m and %.3g rad from the goal pose (tolerance %.3g m, %.3g rad)",
                  miss.distance, miss.angle, tolerance, angle_tolerance)});
    } else {
      report.requirements.push_back(
          {"end_effector_reached", miss.distance <= tolerance,
           Format("tip %.3g m from the goal (tolerance %.3g m)", miss.distance, tolerance)});
    }
  } else {
    report.requirements.push_back({"end_effector_reached", true, "no tip goal"});
  }
}

// waypoints_reached: each tip waypoint at its time (stretched with the trajectory if it was
// retimed).
void CheckWaypoints(const ProblemSpec& spec, const RobotModel& robot, PlanResult* result) {
  Report& report = result->report;
  const double stretch = report.retime_factor > 0.0 ? report.retime_factor : 1.0;
  report.waypoint_errors.clear();
  Requirement waypoints{"waypoints_reached", true,
                        spec.end_effector_waypoints.empty() ? "no tip waypoints" : ""};
  KinematicsData waypoint_data(robot);
  Eigen::VectorXd q_at;
  for (size_t k = 0; k < spec.end_effector_waypoints.size(); ++k) {
    const TipWaypoint& w = spec.end_effector_waypoints[k];
    const double t = result->optimized.start_time() + stretch * w.time;
    result->optimized.Evaluate(t, &q_at);
    ComputeForwardKinematics(robot, q_at, &waypoint_data);
    const TipError miss = MeasureTipError(waypoint_data.tip_pose, w.target);
    report.waypoint_errors.push_back({t, miss.distance, miss.angle});
    const double tolerance = w.position_tolerance.value_or(spec.requirements.tip_tolerance);
    const bool hit = miss.distance <= tolerance &&
                     (!w.target.orientation || miss.angle <= w.orientation_tolerance);
    if (!hit && waypoints.met) {
      waypoints.met = false;
      waypoints.detail =
          "end_effector_waypoints." + std::to_string(k) +
          (w.target.orientation
               ? Format(" missed at t = %.4g s: the tip %.3g m and %.3g rad from it", t,
                        miss.distance, miss.angle) +
                     Format(" (tolerance %.3g m, %.3g rad)", tolerance, w.orientation_tolerance)
               : Format(" missed at t = %.4g s: the tip %.3g m from it (tolerance %.3g m)", t,
                        miss.distance, tolerance));
    }
  }
  if (waypoints.met && !spec.end_effector_waypoints.empty()) {
    waypoints.detail =
        std::to_string(spec.end_effector_waypoints.size()) + " waypoints within their tolerances" +
        (stretch != 1.0 ? Format(" (times stretched ×%.6g by retiming)", stretch) : std::string());
  }
  report.requirements.push_back(waypoints);
}

// path_tracked: the tip path at every dense sample in its span.
void CheckTipPath(const ProblemSpec& spec, const RobotModel& robot, bool finite,
                  PlanResult* result) {
  Report& report = result->report;
  const DenseSamples& opt = result->optimized_samples;
  const TipPath& tip_path = spec.end_effector_path;
  report.path_tracking_initial =
      MeasurePathTracking(result->initial, robot, tip_path, result->initial_samples.times);
  report.path_tracking_optimized =
      MeasurePathTracking(result->optimized, robot, tip_path, opt.times);
  if (!tip_path.enabled()) {
    report.requirements.push_back({"path_tracked", true, "no end_effector_path"});
  } else {
    const PathTracking& tracking = report.path_tracking_optimized;
    const double tolerance = tip_path.position_tolerance.value_or(spec.requirements.tip_tolerance);
    const bool oriented = tip_path.has_orientation();
    const bool met = finite && tracking.max_distance <= tolerance &&
                     (!oriented || tracking.max_angle <= tip_path.orientation_tolerance);
    std::string detail =
        oriented ? Format("the tip within %.3g m and %.3g rad of the path", tracking.max_distance,
                          tracking.max_angle) +
                       Format(" (RMS %.3g m, %.3g rad; tolerance %.3g m, %.3g rad)",
                              tracking.rms_distance, tracking.rms_angle, tolerance,
                              tip_path.orientation_tolerance)
                 : Format("the tip within %.3g m of the path (RMS %.3g m; tolerance %.3g m)",
                          tracking.max_distance, tracking.rms_distance, tolerance);
    detail +=
        Format(" over %.0f samples; worst at t = %.4g s", tracking.samples, tracking.worst_time);
    report.requirements.push_back({"path_tracked", met, detail});
    // A free boundary velocity lets the arm start (or stop) in motion with the path: say so.
    auto moving = [&](const BoundarySpec& b, const Eigen::VectorXd& v, const char* where) {
      const double speed = v.lpNorm<Eigen::Infinity>();
      if (b.velocity_hold != BoundarySpec::VelocityHold::kFree || !(speed > 1e-6)) return;
      report.warnings.push_back(
          Format("the arm moves at up to %.3g rad/s at ", speed) + where +
          ": the end_effector_path moves there and the velocity is free; give the path a ramp "
          "and set the velocity (e.g. 0) if the arm must be at rest");
    };
    Eigen::VectorXd q0, v0, q1, v1;
    result->optimized.Evaluate(result->optimized.start_time(), &q0, &v0);
    result->optimized.Evaluate(result->optimized.end_time(), &q1, &v1);
    moving(spec.start, v0, "t = 0");
    moving(spec.goal, v1, "the end");
  }
}

// The warnings of the spec, and the status from the requirements (docs/method.md §13).
void DecideStatus(const ProblemSpec& spec, const RobotModel& robot, Report* report_out) {
  Report& report = *report_out;
  for (const std::string& warning : spec.Warnings(robot)) report.warnings.push_back(warning);

  auto unmet = [&](const std::string& name) {
    for (const Requirement& q : report.requirements) {
      if (q.name == name) return !q.met;
    }
    return false;
  };
  int unmet_count = 0;
  for (const Requirement& q : report.requirements) unmet_count += q.met ? 0 : 1;
  report.status = unmet("solver_usable")                   ? PlanStatus::kFailed
                  : unmet_count == 0                       ? PlanStatus::kSolved
                  : unmet_count == 1 && unmet("converged") ? PlanStatus::kNotConverged
                                                           : PlanStatus::kRequirementsNotMet;
}

}  // namespace

int KeepWithinPositionLimits(const RobotModel& robot, std::pair<bool, bool> keep_ends,
                             Trajectory* trajectory) {
  const std::vector<double>& times = trajectory->times();
  const int n = robot.num_joints();
  for (const Eigen::VectorXd& q : trajectory->positions()) {
    for (int j = 0; j < n; ++j) {
      if (!(q[j] >= robot.joints()[j].lower && q[j] <= robot.joints()[j].upper)) return -1;
    }
  }
  std::vector<Eigen::VectorXd> velocities = trajectory->velocities();
  std::vector<double> roots;
  roots.reserve(2);
  const size_t last = times.size() - 1;
  // The factor support state k's velocity takes when its interval's are scaled by `scale`.
  auto factor = [&](size_t k, double scale) {
    return (k == 0 && keep_ends.first) || (k == last && keep_ends.second) ? 1.0 : scale;
  };
  // Joint j's excess on interval i with its end velocities scaled by `scale` (Hermite cubic as
  // in ComputeLimitExtrema).
  auto excess = [&](size_t i, int j, double scale) {
    const double dt = times[i + 1] - times[i];
    const double q0 = trajectory->positions()[i][j], q1 = trajectory->positions()[i + 1][j];
    const double v0 = factor(i, scale) * velocities[i][j];
    const double v1 = factor(i + 1, scale) * velocities[i + 1][j];
    const double d = (q1 - q0) / dt;
    const double b = 6 * d - 4 * v0 - 2 * v1, a = 3 * (v0 + v1) - 6 * d;
    RootsInUnitInterval(a, b, v0, &roots);
    double over = 0.0;
    for (double s : roots) {
      const double q = q0 + dt * s * (v0 + s * (b / 2 + s * a / 3));
      over = std::max({over, robot.joints()[j].lower - q, q - robot.joints()[j].upper});
    }
    return over;
  };
  int changed = 0;
  // Scaling a shared end down may tip the neighbouring interval over, so sweep until a pass
  // changes nothing; each change scales toward zero, where every interval is within.
  for (int pass = 0; pass < 4; ++pass) {
    bool any = false;
    for (size_t i = 0; i + 1 < times.size(); ++i) {
      for (int j = 0; j < n; ++j) {
        // Past the limit with only a held end's velocity left: nothing to scale.
        if (excess(i, j, 1.0) <= 0.0 || excess(i, j, 0.0) > 0.0) continue;
        double low = 0.0, high = 1.0;  // excess(low) ≤ 0 < excess(high)
        for (int step = 0; step < 40; ++step) {
          const double middle = 0.5 * (low + high);
          (excess(i, j, middle) <= 0.0 ? low : high) = middle;
        }
        velocities[i][j] *= factor(i, low);
        velocities[i + 1][j] *= factor(i + 1, low);
        ++changed;
        any = true;
      }
    }
    if (!any) break;
  }
  *trajectory = Trajectory(times, trajectory->positions(), velocities);
  return changed;
}

LimitExtrema ComputeLimitExtrema(const Trajectory& trajectory, const ProblemSpec& spec,
                                 const RobotModel& robot) {
  // On an interval of length Δ, with s = (t − tᵢ)/Δ ∈ [0, 1] and d = (q₁ − q₀)/Δ, the Hermite
  // velocity is v(s) = v₀ + B·s + A·s², B = 6d − 4v₀ − 2v₁, A = 3(v₀ + v₁) − 6d, and the
  // position q(s) = q₀ + Δ(v₀s + Bs²/2 + As³/3): q's extremes are at the ends or where v = 0,
  // v's at the ends or at s = −B/(2A).
  if (trajectory.num_joints() != robot.num_joints()) {
    throw Error("the trajectory has " + std::to_string(trajectory.num_joints()) +
                " joints, the robot " + std::to_string(robot.num_joints()));
  }
  LimitExtrema e;
  const std::vector<double>& times = trajectory.times();
  std::vector<double> roots;
  roots.reserve(2);
  auto position_check = [&](int j, double q, double t) {
    const Joint& joint = robot.joints()[j];
    const double over = std::max(joint.lower - q, q - joint.upper);
    if (over > e.position_excess || (!std::isfinite(q) && e.position_joint < 0)) {
      e.position_excess = std::isfinite(q) ? over : INFINITY;
      e.position_time = t;
      e.position_joint = j;
    }
  };
  MagnitudePeak speed, acceleration;
  for (size_t i = 0; i + 1 < times.size(); ++i) {
    const double dt = times[i + 1] - times[i];
    const Eigen::VectorXd& q0 = trajectory.positions()[i];
    const Eigen::VectorXd& q1 = trajectory.positions()[i + 1];
    const Eigen::VectorXd& v0 = trajectory.velocities()[i];
    const Eigen::VectorXd& v1 = trajectory.velocities()[i + 1];
    for (int j = 0; j < robot.num_joints(); ++j) {
      const double d = (q1[j] - q0[j]) / dt;
      const double b = 6 * d - 4 * v0[j] - 2 * v1[j], a = 3 * (v0[j] + v1[j]) - 6 * d;
      position_check(j, q0[j], times[i]);
      position_check(j, q1[j], times[i + 1]);
      RootsInUnitInterval(a, b, v0[j], &roots);
      for (double s : roots) {
        position_check(j, q0[j] + dt * s * (v0[j] + s * (b / 2 + s * a / 3)), times[i] + s * dt);
      }
      const double v_max = spec.MaxVelocity(robot, j), a_max = spec.MaxAcceleration(j);
      speed.Add(j, v0[j], v_max, times[i]);
      speed.Add(j, v1[j], v_max, times[i + 1]);
      // θ̈(s) = (B + 2As)/Δ: its ends.
      acceleration.Add(j, b / dt, a_max, times[i]);
      acceleration.Add(j, (b + 2 * a) / dt, a_max, times[i + 1]);
      const double s = a != 0.0 ? -b / (2 * a) : -1.0;
      if (s > 0.0 && s < 1.0) speed.Add(j, v0[j] + s * (b + s * a), v_max, times[i] + s * dt);
    }
  }
  e.max_speed = speed.max;
  e.max_speed_ratio = speed.ratio;
  e.velocity_excess = speed.excess;
  e.velocity_time = speed.time;
  e.velocity_joint = speed.joint;
  e.max_acceleration = acceleration.max;
  e.max_acceleration_ratio = acceleration.ratio;
  e.acceleration_excess = acceleration.excess;
  e.acceleration_time = acceleration.time;
  e.acceleration_joint = acceleration.joint;
  return e;
}

PathTracking MeasurePathTracking(const Trajectory& trajectory, const RobotModel& robot,
                                 const TipPath& path, const std::vector<double>& times) {
  PathTracking tracking;
  if (!path.enabled()) return tracking;
  tracking.checked = true;
  KinematicsData data(robot);
  Eigen::VectorXd q;
  double sum_distance = 0.0, sum_angle = 0.0, worst = -1.0;
  auto measure = [&](double t) {
    trajectory.Evaluate(t, &q);
    ComputeForwardKinematics(robot, q, &data);
    const TipError e = MeasureTipError(data.tip_pose, path.At(t));
    ++tracking.samples;
    sum_distance += e.distance * e.distance;
    sum_angle += e.angle * e.angle;
    tracking.max_distance = std::max(tracking.max_distance, e.distance);
    tracking.max_angle = std::max(tracking.max_angle, e.angle);
    // Worst relative to the tolerances' usual ratio (1 mm against 0.01 rad).
    const double badness = e.distance + 0.1 * e.angle;
    if (!(badness <= worst)) {
      worst = badness;
      tracking.worst_time = t;
    }
  };
  const double first = std::max(path.times.front(), trajectory.start_time());
  const double last = std::min(path.times.back(), trajectory.end_time());
  measure(first);
  for (double t : times) {
    if (t > first && t < last) measure(t);
  }
  if (last > first) measure(last);
  tracking.rms_distance = std::sqrt(sum_distance / tracking.samples);
  tracking.rms_angle = std::sqrt(sum_angle / tracking.samples);
  return tracking;
}

void EvaluateResult(const ProblemSpec& spec, const RobotModel& robot, const RunOutcome& outcome,
                    PlanResult* result, const CollisionScene* given_scene,
                    const EvaluationOptions& options) {
  const Clock::time_point begin = Clock::now();
  Report& report = result->report;
  report.held_joints = robot.held_joints();
  RetimeWhereAllowed(spec, robot, result);
  SampleFigures(spec, robot, options, result);
  const bool finite = IsFinite(result->optimized);
  CheckSolveBoundariesAndLimits(spec, robot, outcome, finite, result);
  const Clock::time_point checked_limits = Clock::now();
  CheckCollision(spec, robot, finite, given_scene, result);
  const Clock::time_point checked = Clock::now();
  CheckTipGoal(spec, robot, outcome, result);
  CheckWaypoints(spec, robot, result);
  CheckTipPath(spec, robot, finite, result);
  DecideStatus(spec, robot, &report);
  const Clock::time_point end = Clock::now();
  report.timing_ms.check += Milliseconds(checked_limits, checked);
  report.timing_ms.report += Milliseconds(begin, checked_limits) + Milliseconds(checked, end);
}

double SpeedLimitOvershoot(const Trajectory& trajectory, const ProblemSpec& spec,
                           const RobotModel& robot) {
  return ComputeLimitExtrema(trajectory, spec, robot).max_speed_ratio;
}

DenseSamples SampleDensely(const Trajectory& trajectory, const RobotModel& robot,
                           ManipulabilityRows rows, double dt, int threads, bool figures) {
  if (trajectory.num_joints() != robot.num_joints()) {
    throw Error("the trajectory has " + std::to_string(trajectory.num_joints()) +
                " joints, the robot " + std::to_string(robot.num_joints()));
  }
  DenseSamples s;
  s.times = trajectory.SampleTimes(dt);
  if (!figures) return s;
  const size_t count = s.times.size();
  for (auto* series : {&s.positions, &s.velocities, &s.accelerations}) series->resize(count);
  for (auto* series : {&s.manipulability, &s.sigma_min, &s.joint_speed_for_tip}) {
    series->resize(count);
  }
  // Blocks of kBlock samples, each taken by whichever thread is free: each sample is independent
  // of the others, so the samples are the same whoever computes them.
  constexpr size_t kBlock = 8;
  std::atomic<size_t> next_block{0};
  auto sample = [&] {
    KinematicsData data(robot);
    Eigen::VectorXd q, v, a;
    for (size_t first; (first = kBlock * next_block.fetch_add(1)) < count;) {
      for (size_t i = first; i < std::min(count, first + kBlock); ++i) {
        trajectory.Evaluate(s.times[i], &q, &v, &a);
        s.positions[i] = q;
        s.velocities[i] = v;
        s.accelerations[i] = a;
        ComputeForwardKinematics(robot, q, &data);
        s.manipulability[i] = Manipulability(data.jacobian, rows);
        const SigmaMinAndJointSpeed conditioning =
            ComputeSigmaMinAndJointSpeed(data.jacobian, kTipTwist);
        s.sigma_min[i] = conditioning.sigma_min;
        s.joint_speed_for_tip[i] = conditioning.joint_speed;
      }
    }
  };
  // With two threads the helper thread (solver/helper_thread.h) takes blocks beside this one,
  // once a hundred samples (about 1 µs each) make it worth waking.
  if (threads >= 2 && count >= 128) {
    HelperTask helper(sample);
    sample();
    helper.Wait();
  } else {
    sample();
  }
  return s;
}

}  // namespace manipopt
