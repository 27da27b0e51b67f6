// ReplanFrom: shift a plan's problem to the current time.
#include <manipopt/solver/receding_horizon.h>

#include <cmath>
#include <string>

#include <manipopt/core/error.h>

namespace manipopt {

Replan ReplanFrom(const ProblemSpec& spec, const Trajectory& previous, double now) {
  if (previous.num_support_states() < 2) throw Error("no previous plan to go on from", "", "now");
  const double remaining = previous.end_time() - now;
  if (!std::isfinite(now) || now < previous.start_time() || !(remaining >= spec.output.dt)) {
    throw Error("must be within the previous plan [" + std::to_string(previous.start_time()) +
                    ", " + std::to_string(previous.end_time()) + "] s with at least output.dt (" +
                    std::to_string(spec.output.dt) + " s) left",
                "", "now");
  }
  Replan replan{spec, previous.From(now)};
  ProblemSpec& next = replan.spec;
  const Trajectory& rest = replan.warm_start;
  next.start.position = rest.positions().front();
  next.start.velocity = rest.velocities().front();
  next.start.fixed = true;
  next.start.velocity_hold = BoundarySpec::VelocityHold::kExact;
  next.trajectory.duration = remaining;
  next.trajectory.auto_duration = false;

  // A support index of the previous grid (over the previous plan's span) on the new one.
  const int last = spec.trajectory.support_states - 1;
  const double elapsed = now - previous.start_time();
  const double span = previous.end_time() - previous.start_time();
  auto moved_index = [&](int index) {
    const double time = span * index / last - elapsed;
    return time <= 0.0 ? -1 : static_cast<int>(std::lround(time / remaining * last));
  };
  next.state_priors.clear();
  for (StatePriorSpec prior : spec.state_priors) {
    prior.index = moved_index(prior.index);
    if (prior.index >= 0) next.state_priors.push_back(prior);
  }
  if (spec.end_effector.enabled) {
    const int index = moved_index(spec.EndEffectorIndex());
    next.end_effector.enabled = index >= 0;
    next.end_effector.index = index == last ? -1 : index;
  }
  // Timed tip targets keep their clock: waypoints and path points move by `elapsed`, and those
  // behind the robot are dropped (a path keeps its target at the new t = 0).
  next.end_effector_waypoints.clear();
  for (TipWaypoint w : spec.end_effector_waypoints) {
    w.time -= elapsed;
    if (w.time >= 0.0) next.end_effector_waypoints.push_back(w);
  }
  const TipPath& path = spec.end_effector_path;
  if (path.enabled()) {
    TipPath& moved = next.end_effector_path;
    moved.times.clear();
    moved.positions.clear();
    moved.orientations.clear();
    moved.file_lines.clear();  // no longer the file's rows
    auto add = [&](double t, const TipTarget& target) {
      moved.times.push_back(t);
      moved.positions.push_back(target.position);
      if (target.orientation) moved.orientations.push_back(*target.orientation);
    };
    if (path.Covers(elapsed)) add(0.0, path.At(elapsed));
    for (size_t k = 0; k < path.times.size(); ++k) {
      const double t = path.times[k] - elapsed;
      if (t > 1e-9 && t <= remaining + 1e-9) add(t, path.At(path.times[k]));
    }
    if (moved.times.size() < 2) {
      // The path is behind the robot: hold the previous plan's end softly instead.
      moved.times.clear();
      moved.positions.clear();
      moved.orientations.clear();
      if (next.goal.position_free) {
        next.goal.position_free = false;
        next.goal.position = rest.positions().back();
      }
    }
  }
  return replan;
}

}  // namespace manipopt
