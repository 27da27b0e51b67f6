// A baseline's run as a PlanResult.
#include <manipopt/solver/run_baseline.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/baselines/chiaverini_dls.h>
#include <manipopt/solver/baselines/zhang_qp.h>
#include <manipopt/solver/result_evaluation.h>

namespace manipopt {

namespace {

// What the baselines cannot do, refused with the method to use instead.
void CheckBaselineApplies(const ProblemSpec& spec) {
  if (!spec.end_effector_waypoints.empty()) {
    throw Error(
        "the baselines drive the tip to one target; end_effector_waypoints need planner: "
        "gp_manipulability",
        "", "planner");
  }
  if (spec.goal.reach && spec.goal.end_effector_orientation &&
      spec.planner.kind != MethodSpec::Kind::kZhangQp) {
    // The DLS controller servoes the tip position; a pose goal would be half ignored.
    throw Error(
        "chiaverini_dls reaches tip positions only; a pose goal needs planner: zhang_qp (with "
        "the orientation rows) or gp_manipulability",
        "", "planner");
  }
  const TipPath& path = spec.end_effector_path;
  if (path.enabled() && spec.planner.kind != MethodSpec::Kind::kZhangQp) {
    throw Error(
        "an end_effector_path is tracked by planner: zhang_qp (resolved-rate with the "
        "manipulability gradient in the null space) or gp_manipulability",
        "", "planner");
  }
  if (path.enabled() && path.has_orientation()) {
    throw Error(
        "the zhang_qp baseline tracks tip positions only; a path with orientations needs "
        "planner: gp_manipulability",
        "", "planner");
  }
}

// Where the controller drives the tip: the goal's tip position, or the path's end.
Eigen::Vector3d BaselineTarget(const ProblemSpec& spec, const RobotModel& robot) {
  const TipPath& path = spec.end_effector_path;
  Eigen::Vector3d target = spec.goal.end_effector;
  if (path.enabled()) {
    target = path.At(path.times.back()).position;
  } else if (!spec.goal.reach) {
    KinematicsData data(robot);
    ComputeForwardKinematics(robot, spec.goal.position, &data);
    target = data.tip_pose.translation();
  }
  return target;
}

// The controller's run as a trajectory. It holds θ̇ₖ over step k; the trajectory through its
// states is C¹ with each inner state's velocity the mean of the steps on either side. It leaves
// at its first command (a velocity controller does not start from rest: start_kept says so
// unless the config sets start.velocity: free) and stops at the last state (the command after
// the last step is 0). A run reached at the start gets a second, resting state in *run.
Trajectory RunAsTrajectory(double dt, int n, ControllerRun* run) {
  std::vector<double> times;
  for (size_t k = 0; k < run->positions.size(); ++k) times.push_back(k * dt);
  if (times.size() < 2) {  // reached at the start: a trajectory needs two states
    times.push_back(dt);
    run->positions.push_back(run->positions.back());
    run->velocities.push_back(Eigen::VectorXd::Zero(n));
  }
  std::vector<Eigen::VectorXd> velocities(run->positions.size(), Eigen::VectorXd::Zero(n));
  velocities.front() = run->velocities.front();
  for (size_t k = 1; k + 1 < run->positions.size(); ++k) {
    velocities[k] = 0.5 * (run->velocities[k - 1] + run->velocities[k]);
  }
  return Trajectory(times, run->positions, velocities);
}

}  // namespace

PlanResult PlanWithBaseline(const ProblemSpec& spec, const RobotModel& robot,
                            const CollisionScene* scene) {
  const auto begin = std::chrono::steady_clock::now();
  const int n = robot.num_joints();
  CheckBaselineApplies(spec);
  const TipPath& path = spec.end_effector_path;
  const Eigen::Vector3d target = BaselineTarget(spec, robot);
  Eigen::VectorXd max_velocity(n);
  for (int j = 0; j < n; ++j) max_velocity[j] = spec.MaxVelocity(robot, j);
  ControllerLoop loop;
  loop.dt = spec.output.dt;
  loop.tolerance =
      spec.goal.reach
          ? spec.goal.end_effector_position_tolerance.value_or(spec.requirements.tip_tolerance)
          : spec.requirements.tip_tolerance;
  const double budget =
      spec.trajectory.auto_duration ? 50.0 : std::max(50.0, 5 * spec.trajectory.duration);
  loop.max_steps = static_cast<int>(std::ceil(budget / loop.dt));
  ControllerRun run;
  const int path_steps = static_cast<int>(std::round(spec.trajectory.duration / loop.dt));
  if (path.enabled()) {
    ZhangQpOptions options = spec.planner.zhang_qp;
    options.loop = loop;
    // Outside the path's span the target is its nearest end, at rest.
    const TipReference reference = [&path](double t, Eigen::Vector3d* position,
                                           Eigen::Vector3d* velocity) {
      Eigen::Vector3d angular;
      *position = path.At(t).position;
      path.Velocity(t, velocity, &angular);
      if (!path.Covers(t)) velocity->setZero();
    };
    run = TrackZhangQp(robot, spec.start.position, reference, path_steps, max_velocity, options);
  } else if (spec.planner.kind == MethodSpec::Kind::kZhangQp) {
    ZhangQpOptions options = spec.planner.zhang_qp;
    options.loop = loop;
    TipTarget pose;
    pose.position = target;
    if (spec.goal.reach) {
      pose.orientation = spec.goal.end_effector_orientation;
      pose.free_axis = spec.goal.end_effector_free_axis;
    }
    run = RunZhangQp(robot, spec.start.position, pose, max_velocity, options,
                     spec.goal.end_effector_orientation_tolerance);
  } else {
    DlsOptions options = spec.planner.chiaverini_dls;
    options.loop = loop;
    run = RunChiaveriniDls(robot, spec.start.position, target, max_velocity, options);
  }
  const auto solved = std::chrono::steady_clock::now();

  PlanResult result;
  result.optimized = RunAsTrajectory(loop.dt, n, &run);
  result.initial = result.optimized;
  Report& r = result.report;
  r.iterations = static_cast<int>(run.positions.size()) - 1;
  r.method = ToString(spec.planner.kind);
  r.initialization = "none";  // a controller starts from nothing but the start state
  r.linear_solver = "none";
  char detail[128];
  std::snprintf(detail, sizeof(detail),
                path.enabled() ? "tip at most %.3g m from the path over %d steps"
                               : "tip %.3g m from the goal after %d steps",
                run.tip_error, r.iterations);
  RunOutcome outcome;
  outcome.usable = true;
  outcome.converged = run.reached;
  outcome.termination = (path.enabled() ? "path tracked: "
                         : run.reached  ? "tip reached: "
                                        : "step budget used up: ") +
                        std::string(detail);
  outcome.goal_is_tip = true;
  outcome.tip_goal = !path.enabled();  // path_tracked checks a path
  outcome.tip_target = target;
  if (spec.goal.reach && !path.enabled()) {
    outcome.tip_orientation = spec.goal.end_effector_orientation;
    outcome.tip_orientation_tolerance = spec.goal.end_effector_orientation_tolerance;
    outcome.tip_position_tolerance = spec.goal.end_effector_position_tolerance;
  }
  outcome.tip_state = -1;
  r.termination = outcome.termination;
  r.timing_ms.solve = std::chrono::duration<double, std::milli>(solved - begin).count();
  // A controller runs until it reaches the goal, whatever trajectory.duration says: its times
  // are its own, so retiming may stretch them where a command overshoots a limit.
  ProblemSpec evaluated = spec;
  evaluated.trajectory.duration_given = false;
  EvaluateResult(evaluated, robot, outcome, &result, scene);
  r.timing_ms.total =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

PlanResult BaselineMethod::Plan(const MethodContext& context, const Trajectory* warm_start) const {
  PlanResult result = PlanWithBaseline(context.spec, *context.robot, context.scene.get());
  if (warm_start) {
    result.report.warnings.push_back(std::string("the warm start was not used: ") +
                                     ToString(context.spec.planner.kind) +
                                     " is a controller run from the start");
  }
  return result;
}

}  // namespace manipopt
