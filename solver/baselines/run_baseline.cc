// A baseline's run as a PlanResult.
#include "solver/baselines/run_baseline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "kinematics/kinematics.h"
#include "solver/baselines/chiaverini_dls.h"
#include "solver/baselines/zhang_qp.h"

namespace manipopt {

PlanResult PlanWithBaseline(const ProblemSpec& spec, const RobotModel& robot) {
  const auto begin = std::chrono::steady_clock::now();
  const int n = robot.num_joints();
  Eigen::Vector3d target = spec.goal.end_effector;
  if (!spec.goal.reach) {
    KinematicsData data(robot);
    ComputeForwardKinematics(robot, spec.goal.position, &data);
    target = data.tip_pose.translation();
  }
  Eigen::VectorXd max_velocity(n);
  for (int j = 0; j < n; ++j) max_velocity[j] = spec.MaxVelocity(robot, j);
  ControllerLoop loop;
  loop.dt = spec.output.dt;
  loop.tolerance = spec.requirements.tip_tolerance;
  const double budget = spec.trajectory.auto_duration ? 50.0 : std::max(50.0, 5 * spec.trajectory.duration);
  loop.max_steps = static_cast<int>(std::ceil(budget / loop.dt));
  ControllerRun run;
  if (spec.planner.kind == MethodSpec::Kind::kZhangQp) {
    ZhangQpOptions options = spec.planner.zhang_qp;
    options.loop = loop;
    run = RunZhangQp(robot, spec.start.position, target, max_velocity, options);
  } else {
    DlsOptions options = spec.planner.chiaverini_dls;
    options.loop = loop;
    run = RunChiaveriniDls(robot, spec.start.position, target, max_velocity, options);
  }
  const auto solved = std::chrono::steady_clock::now();

  PlanResult result;
  std::vector<double> times;
  for (size_t k = 0; k < run.positions.size(); ++k) times.push_back(k * loop.dt);
  if (times.size() < 2) {  // reached at the start: a trajectory needs two states
    times.push_back(loop.dt);
    run.positions.push_back(run.positions.back());
    run.velocities.push_back(Eigen::VectorXd::Zero(n));
  }
  result.optimized = Trajectory(times, run.positions, run.velocities);
  result.initial = result.optimized;
  result.optimized_samples = SampleDensely(result.optimized, robot, spec.manipulability.rows, loop.dt);
  result.initial_samples = result.optimized_samples;

  Report& r = result.report;
  r.iterations = static_cast<int>(run.positions.size()) - 1;
  r.duration = times.back();
  r.linear_solver = ToString(spec.planner.kind);
  r.termination = run.reached ? "tip reached" : "step budget used up";
  r.manipulability_initial = r.manipulability_optimized = Summarise(result.optimized_samples.manipulability);
  r.sigma_min_initial = r.sigma_min_optimized = Summarise(result.optimized_samples.sigma_min);
  r.tip_error = run.tip_error;
  r.smoothness_initial = r.smoothness_optimized = result.optimized.SmoothnessCost(spec.QcMatrix(n));
  if (!spec.goal.reach) {
    r.goal_error = (run.positions.back() - spec.goal.position).lpNorm<Eigen::Infinity>();
  }
  double excess = 0.0;
  for (const Eigen::VectorXd& v : run.velocities) {
    for (int j = 0; j < n; ++j) {
      r.max_joint_speed = std::max(r.max_joint_speed, std::abs(v[j]));
      excess = std::max(excess, std::abs(v[j]) - max_velocity[j]);
    }
  }
  bool within = true;
  for (const Eigen::VectorXd& q : run.positions) within = within && robot.WithinLimits(q);
  char detail[128];
  std::snprintf(detail, sizeof(detail), "tip %.3g m from the goal after %d steps (tolerance %.3g m)",
                run.tip_error, r.iterations, loop.tolerance);
  r.requirements = {{"target_reached", run.reached, detail},
                    {"velocity_limits", excess <= spec.requirements.limit_tolerance,
                     excess > 0 ? "exceeded" : "within limits"},
                    {"position_limits", within, within ? "within limits" : "exceeded"}};
  r.status = r.all_requirements_met() ? "solved" : "requirements_not_met";
  r.timing_ms.solve = r.timing_ms.total =
      std::chrono::duration<double, std::milli>(solved - begin).count();
  return result;
}

}  // namespace manipopt
