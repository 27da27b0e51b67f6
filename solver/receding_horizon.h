// Receding-horizon replanning: the rest of a plan, from the moment the robot is at, as a new
// problem with the previous plan's remainder as its warm start.
#pragma once

#include <manipopt/core/trajectory.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// The problem of going on from a time of a previous plan, and its warm start.
struct Replan {
  ProblemSpec spec;
  Trajectory warm_start;  ///< the previous plan from that time on, starting at 0
};

/// \brief Replanning from time `now` of `previous` (a plan of `spec`, e.g. its optimised
/// trajectory): the state at `now` becomes the start, position and velocity, held exactly;
/// the remaining time, previous.end_time() − now, becomes the duration (on the same number of
/// support states); everything else is `spec`'s, so move the goal or the obstacles in the
/// returned spec, then plan with `Planner(replan.spec, robot, geometry).Plan(replan.warm_start)`.
/// State priors and an end-effector target on support states at or before `now` are behind
/// the robot and dropped; later ones move to the nearest support state of the new grid.
/// End-effector waypoints and an end_effector_path keep their clock: their times move back by
/// the time elapsed, and what is behind the robot is dropped (a path starts at its target at
/// `now`; a path wholly behind it leaves a free goal held softly at the previous plan's end).
/// Throws manipopt::Error (key "now") unless previous.start_time() ≤ now and at least
/// output.dt remains.
Replan ReplanFrom(const ProblemSpec& spec, const Trajectory& previous, double now);

}  // namespace manipopt
