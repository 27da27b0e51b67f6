// The initial trajectory: straight line, waypoints, RRT-Connect's path, a warm start.
#include <manipopt/solver/gp/initialization.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include <Eigen/Cholesky>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/gp/sampling_planner.h>
#include <manipopt/solver/spec/archive.h>

namespace manipopt {
namespace {

// Support states on the polyline through `points`, segment s taking segment_times[s].
Trajectory Polyline(const std::vector<Eigen::VectorXd>& points,
                    const std::vector<double>& segment_times, int count, double duration) {
  std::vector<double> times;
  std::vector<Eigen::VectorXd> positions, velocities;
  int s = 0;
  double segment_start = 0.0;
  const int last = static_cast<int>(segment_times.size()) - 1;
  for (int i = 0; i < count; ++i) {
    const double t = duration * i / (count - 1);
    while (s < last && t >= segment_start + segment_times[s]) segment_start += segment_times[s++];
    const double u = std::clamp((t - segment_start) / segment_times[s], 0.0, 1.0);
    times.push_back(t);
    positions.push_back(points[s] + u * (points[s + 1] - points[s]));
    velocities.push_back((points[s + 1] - points[s]) / segment_times[s]);
  }
  return Trajectory(times, positions, velocities);
}

}  // namespace

void RequireGoalConfiguration(const ProblemSpec& spec, const char* who) {
  if (spec.goal.reach) {
    throw Error(std::string(who) +
                    " needs a goal configuration: goal.end_effector is resolved "
                    "to one by Planner::Plan (inverse kinematics), so plan through the Planner",
                "", "goal.end_effector");
  }
  const Eigen::Index n = spec.start.position.size();
  if (n == 0 || spec.goal.position.size() != n) {
    throw Error(std::string(who) +
                    ": start.position and goal.position need the same number of "
                    "values (one per joint)",
                "", "goal.position");
  }
  if (!spec.start.position.allFinite() || !spec.goal.position.allFinite()) {
    throw Error(std::string(who) + ": start and goal positions must be finite", "",
                "start.position");
  }
  if (spec.trajectory.support_states < 2) {
    throw Error(std::string(who) + " needs at least two support states", "",
                KeyOf(spec, &spec.trajectory.support_states));
  }
  if (spec.initialization.kind == InitializationSpec::Kind::kWaypoints) {
    for (const Eigen::VectorXd& w : spec.initialization.waypoints) {
      if (w.size() != n) {
        throw Error(std::string(who) + ": every waypoint needs one value per joint", "",
                    "initialization.waypoints");
      }
    }
  }
}

Trajectory InitialTrajectory(const ProblemSpec& spec) {
  RequireGoalConfiguration(spec, "InitialTrajectory");
  // Piecewise linear in joint space through start, waypoints, goal, equal time per segment.
  std::vector<Eigen::VectorXd> points = {spec.start.position};
  if (spec.initialization.kind == InitializationSpec::Kind::kWaypoints) {
    points.insert(points.end(), spec.initialization.waypoints.begin(),
                  spec.initialization.waypoints.end());
  }
  points.push_back(spec.goal.position);
  const double duration = spec.trajectory.duration;
  const std::vector<double> segment_times(points.size() - 1, duration / (points.size() - 1));
  return Polyline(points, segment_times, spec.trajectory.support_states, duration);
}

Trajectory TrajectoryAlongPath(const std::vector<Eigen::VectorXd>& points, int support_states,
                               double duration) {
  // Arc length along the polyline, u(t) = L·(3s² − 2s³) with s = t/T: at rest at both ends,
  // as the optimiser holds them (a path timed at constant speed would end moving, and the plan
  // would start from a trajectory other than the one reported).
  std::vector<double> cumulative = {0.0};
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    cumulative.push_back(cumulative.back() + (points[i + 1] - points[i]).norm());
  }
  const double total = cumulative.back();
  std::vector<double> times;
  std::vector<Eigen::VectorXd> positions, velocities;
  size_t k = 0;
  for (int i = 0; i < support_states; ++i) {
    const double t = duration * i / (support_states - 1);
    const double s = t / duration, u = total * s * s * (3.0 - 2.0 * s);
    const double speed = total * 6.0 * s * (1.0 - s) / duration;  // du/dt
    while (k + 2 < points.size() && u > cumulative[k + 1]) ++k;
    const double length = cumulative[k + 1] - cumulative[k];
    times.push_back(t);
    if (!(length > 0.0) || points.size() < 2) {
      positions.push_back(points[std::min(k + 1, points.size() - 1)]);
      velocities.push_back(Eigen::VectorXd::Zero(points.front().size()));
      continue;
    }
    const Eigen::VectorXd direction = (points[k + 1] - points[k]) / length;
    positions.push_back(points[k] + std::clamp(u - cumulative[k], 0.0, length) * direction);
    velocities.push_back(speed * direction);
  }
  return Trajectory(times, positions, velocities);
}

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

Trajectory TrajectoryAlongTipPath(const ProblemSpec& spec, const RobotModel& robot,
                                  std::string* warning) {
  const TipPath& path = spec.end_effector_path;
  const int count = spec.trajectory.support_states;
  const double duration = spec.trajectory.duration;
  const double first = path.times.front(), last = std::min(path.times.back(), duration);
  // Follow the path in small steps, so that each solution seeds the next on the same branch.
  const int per_interval = std::max(spec.trajectory.interpolated_per_interval, 8);
  std::vector<double> times;
  for (int i = 0; i + 1 < count; ++i) {
    for (int k = 0; k <= per_interval; ++k) {
      times.push_back(duration * (i + k / (per_interval + 1.0)) / (count - 1));
    }
  }
  times.push_back(duration);
  PositionIkOptions options;
  options.tolerance = 1e-7;
  options.angle_tolerance = 1e-7;
  options.max_iterations = 50;
  Eigen::VectorXd q = spec.start.position;
  std::vector<double> march_times = {first};
  for (double t : times) {
    if (t > first && t < last) march_times.push_back(t);
  }
  march_times.push_back(last);
  std::vector<Eigen::VectorXd> followed;
  KinematicsData data(robot);
  double worst = 0.0, worst_time = first;
  for (double t : march_times) {
    const TipTarget target = path.At(t);
    RefineTipIk(robot, target, options, &q);
    ComputeForwardKinematics(robot, q, &data);
    const double miss = MeasureTipError(data.tip_pose, target).distance;
    if (miss > worst) {
      worst = miss;
      worst_time = t;
    }
    followed.push_back(q);
  }
  if (warning) {
    warning->clear();
    if (worst > spec.requirements.tip_tolerance) {
      char text[240];
      std::snprintf(text, sizeof(text),
                    "inverse kinematics could not follow end_effector_path from the start: it "
                    "stays %.3g m off at t = %.4g s (out of reach, or past a joint limit)",
                    worst, worst_time);
      *warning = text;
    }
  }
  auto along = [&](double t) -> Eigen::VectorXd {
    if (t <= first) {
      return first > 0.0 ? Eigen::VectorXd(spec.start.position +
                                           (t / first) * (followed.front() - spec.start.position))
                         : followed.front();
    }
    if (t >= last) {
      if (spec.goal.position_free || !(duration > last)) return followed.back();
      return followed.back() +
             ((t - last) / (duration - last)) * (spec.goal.position - followed.back());
    }
    const size_t k =
        std::lower_bound(march_times.begin(), march_times.end(), t - 1e-12) - march_times.begin();
    return followed[std::min(k, followed.size() - 1)];
  };
  std::vector<double> support_times;
  std::vector<Eigen::VectorXd> positions, velocities;
  for (int i = 0; i < count; ++i) {
    support_times.push_back(duration * i / (count - 1));
    positions.push_back(along(support_times.back()));
  }
  for (int i = 0; i < count; ++i) {
    const int before = std::max(i - 1, 0), after = std::min(i + 1, count - 1);
    const Eigen::VectorXd difference =
        (positions[after] - positions[before]) / (support_times[after] - support_times[before]);
    const double t = support_times[i];
    velocities.push_back(path.Covers(t) ? PathVelocity(robot, positions[i], path, t, difference)
                                        : difference);
  }
  return Trajectory(support_times, positions, velocities);
}

Eigen::VectorXd PathVelocity(const RobotModel& robot, const Eigen::VectorXd& q, const TipPath& path,
                             double t, const Eigen::VectorXd& guess) {
  const int rows = path.has_orientation() ? 6 : 3;
  Eigen::Vector3d linear, angular;
  path.Velocity(t, &linear, &angular);
  Eigen::VectorXd task_velocity(rows);
  task_velocity.head<3>() = linear;
  if (rows == 6) task_velocity.tail<3>() = angular;
  KinematicsData data(robot);
  ComputeForwardKinematics(robot, q, &data);
  const Eigen::MatrixXd jacobian = data.jacobian.topRows(rows);
  Eigen::VectorXd velocity =
      guess.size() == q.size() ? guess : Eigen::VectorXd(Eigen::VectorXd::Zero(q.size()));
  // Damped (1e-6 m²) so that a singular configuration gives a finite velocity.
  const Eigen::MatrixXd jjt =
      jacobian * jacobian.transpose() + 1e-6 * Eigen::MatrixXd::Identity(rows, rows);
  velocity += jacobian.transpose() * jjt.ldlt().solve(task_velocity - jacobian * velocity);
  return velocity;
}

Initialisation Initialise(const ProblemSpec& spec, const RobotModel& robot,
                          const CollisionScene* scene, const Trajectory* warm_start) {
  Initialisation initial;
  if (warm_start) {
    initial.trajectory = OnSupportGrid(*warm_start, spec.trajectory);
  } else if (spec.end_effector_path.enabled()) {
    std::string warning;
    initial.trajectory = TrajectoryAlongTipPath(spec, robot, &warning);
    if (!warning.empty()) initial.warnings.push_back(warning);
  } else if (spec.initialization.kind == InitializationSpec::Kind::kPlanner) {
    const CollisionScene nothing_to_avoid;
    const SampledPath path =
        PlanCollisionFreePath(robot, scene ? *scene : nothing_to_avoid, spec.start.position,
                              spec.goal.position, spec.initialization.planner);
    if (path.found) {
      initial.trajectory = TrajectoryAlongPath(path.points, spec.trajectory.support_states,
                                               spec.trajectory.duration);
      initial.path.detail = "RRT-Connect path with " + std::to_string(path.points.size()) +
                            " waypoints after simplification" +
                            (path.message.empty() ? "" : ", " + path.message);
      initial.path_points = path.points;
    } else {
      // Optimise from the straight line all the same: the result may still be usable.
      initial.trajectory = InitialTrajectory(spec);
      initial.path = {"initial_path_found", false,
                      path.message + "; started from the straight line"};
    }
  } else {
    initial.trajectory = InitialTrajectory(spec);
  }
  return initial;
}

}  // namespace manipopt
