// `duration: auto` and the retiming stretch.
#include <manipopt/solver/timing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

std::string Format(const char* format, double a, double b) {
  char text[256];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

}  // namespace

double AutoDuration(const ProblemSpec& spec, const RobotModel& robot) {
  return AutoDurationAlong({spec.start.position, spec.goal.position}, spec, robot);
}

double AutoDurationAlong(const std::vector<Eigen::VectorXd>& points, const ProblemSpec& spec,
                         const RobotModel& robot) {
  double length = 0.0;
  Eigen::VectorXd share = Eigen::VectorXd::Zero(robot.num_joints());
  for (size_t s = 0; s + 1 < points.size(); ++s) {
    const Eigen::VectorXd step = points[s + 1] - points[s];
    const double norm = step.norm();
    if (!(norm > 0.0)) continue;
    length += norm;
    share = share.cwiseMax(step.cwiseAbs() / norm);
  }
  double duration = kAutoDurationMin;
  for (int j = 0; j < robot.num_joints(); ++j) {
    duration = std::max(
        duration, length * share[j] / (kAutoDurationSpeedFraction * spec.MaxVelocity(robot, j)));
  }
  const double steps = std::ceil(duration / spec.output.dt - 1e-9);
  if (!(steps <= kMaxOutputSamples)) {
    throw Error(Format("auto gives T = %.6g s, more than %.0f output samples; set a duration or "
                       "a larger output.dt",
                       duration, kMaxOutputSamples),
                "", "trajectory.duration");
  }
  return steps * spec.output.dt;
}

Trajectory Stretched(const Trajectory& trajectory, double factor) {
  // The GP interpolation is cubic Hermite in (θ, θ̇): scaling the support times by s and the
  // velocities by 1/s gives exactly θ(t/s), so every speed is divided by s and the path kept.
  std::vector<double> times = trajectory.times();
  std::vector<Eigen::VectorXd> velocities = trajectory.velocities();
  if (!(factor > 0.0) || !std::isfinite(factor)) {
    throw Error("a trajectory is stretched by a finite factor > 0");
  }
  for (double& t : times) t = trajectory.start_time() + factor * (t - trajectory.start_time());
  for (Eigen::VectorXd& v : velocities) v /= factor;
  return Trajectory(times, trajectory.positions(), velocities);
}

}  // namespace manipopt
