// The time a trajectory takes: `trajectory.duration: auto` and retiming's stretch.
#pragma once

#include <vector>

#include <Eigen/Core>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// `trajectory.duration: auto` plans each joint at no more than this fraction of its speed
/// limit on average: the optimised trajectory starts and ends at rest, so its peak speed is
/// about 1.5× its average (a cubic rest-to-rest profile), and the manipulability detour adds
/// to the path (measured on Table I: docs/benchmarks.md).
constexpr double kAutoDurationSpeedFraction = 0.25;
/// The shortest duration `auto` gives [s].
constexpr double kAutoDurationMin = 1.0;

/// \brief T = max(kAutoDurationMin, max_j |goal_j − start_j| / (kAutoDurationSpeedFraction ·
/// v_max,j)) from the straight line, rounded up to a whole number of output steps. Throws
/// manipopt::Error (key trajectory.duration) when that gives more than 200000 output samples.
double AutoDuration(const ProblemSpec& spec, const RobotModel& robot);
/// \brief The same along a joint-space polyline (the planner's path) timed rest to rest by arc
/// length: joint j's |goal_j − start_j| becomes the path's length L times the largest share of
/// joint j in a segment, max_s |Δθ_j,s| / ‖Δθ_s‖ (the two agree on a straight line).
double AutoDurationAlong(const std::vector<Eigen::VectorXd>& points, const ProblemSpec& spec,
                         const RobotModel& robot);

/// Retiming stretches to this fraction of the speed limits (a margin for rounding only: the
/// overshoot is measured exactly).
constexpr double kRetimeTarget = 1.0 - 1e-9;

/// \brief The same path in `factor` times the time: θ_s(t) = θ(t₀ + (t − t₀)/factor), exact for
/// the GP's Hermite interpolation, every speed divided by `factor`.
Trajectory Stretched(const Trajectory& trajectory, double factor);

}  // namespace manipopt
