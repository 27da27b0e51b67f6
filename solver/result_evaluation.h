// The one evaluation every planner's result goes through (the GP optimiser and the Table I
// baselines alike): dense figures, the exact limit extrema of the continuous trajectory, the
// boundary states, the dense collision check, the tip goal, and the requirement list that makes
// the status. An exit code of 0 rests on this list.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>
#include <manipopt/solver/timing.h>

namespace manipopt {

/// \brief The largest excess of the continuous trajectory over the position and speed limits
/// (ranges moved in by nothing: the URDF's or limits.max_velocity), exactly: on each interval
/// the Hermite position is a cubic and the velocity a quadratic, so their extremes are at the
/// ends or at the roots of the next derivative (docs/method.md, "Limits of the continuous
/// trajectory").
struct LimitExtrema {
  double position_excess = 0.0;  ///< max over t, j of max(lower_j − θ_j, θ_j − upper_j), ≥ 0
  double position_time = 0.0;
  int position_joint = -1;       ///< −1: within the limits everywhere
  double velocity_excess = 0.0;  ///< max over t, j of |θ̇_j| − v_max,j, ≥ 0
  double velocity_time = 0.0;
  int velocity_joint = -1;
  double max_speed = 0.0;        ///< max over t, j of |θ̇_j|
  double max_speed_ratio = 0.0;  ///< max over t, j of |θ̇_j| / v_max,j
  /// θ̈ is linear on each interval (discontinuous at support states): its extremes are the
  /// one-sided values at each interval's ends.
  double acceleration_excess = 0.0;  ///< max over t, j of |θ̈_j| − a_max,j, ≥ 0
  double acceleration_time = 0.0;
  int acceleration_joint = -1;
  double max_acceleration = 0.0;        ///< max over t, j of |θ̈_j|
  double max_acceleration_ratio = 0.0;  ///< max over t, j of |θ̈_j| / a_max,j (0: no limits)
};
LimitExtrema ComputeLimitExtrema(const Trajectory& trajectory, const ProblemSpec& spec,
                                 const RobotModel& robot);

/// \brief Brings a trajectory whose support states lie within the position limits back within
/// them between support states too. A Hermite interval overshoots a limit only through the
/// velocities at its ends (with both zero it is monotone between its end positions), so the
/// joint's velocity at the interval's two ends is scaled down, by the largest factor in [0, 1]
/// that keeps the interval within (bisection on the exact extreme), interval by interval until
/// none crosses. The first and last velocities stay as they are where `keep_ends` says so (a
/// held boundary velocity; a zero one stays zero anyway); positions never move.
/// \return the number of interval changes made, or −1 if a support state itself is past a
/// limit (the trajectory is then unchanged).
int KeepWithinPositionLimits(const RobotModel& robot, std::pair<bool, bool> keep_ends,
                             Trajectory* trajectory);

/// \brief How closely `trajectory` follows `path` at `times` (those in the path's span, and the
/// span's two ends): the tip's distance and angle to the path's target, max and RMS.
PathTracking MeasurePathTracking(const Trajectory& trajectory, const RobotModel& robot,
                                 const TipPath& path, const std::vector<double>& times);

/// What the planner that produced the trajectory says about its own run.
struct RunOutcome {
  bool usable = true;       ///< a solution exists (Ceres: IsSolutionUsable; baselines: true)
  bool converged = true;    ///< stopped by its convergence test, not by a limit
  std::string termination;  ///< why it stopped, for the report
  /// Baselines drive the tip to the goal's tip position, not the joints to the goal
  /// configuration: goal_kept then checks the tip (and rest), not θ(T).
  bool goal_is_tip = false;
  /// Where the tip must end (goal.end_effector, end_effector.position or, for a baseline, the
  /// goal configuration's tip); checked when tip_goal is set.
  bool tip_goal = false;
  Eigen::Vector3d tip_target = Eigen::Vector3d::Zero();
  /// A pose goal's orientation (none: position only), and the goal's own tolerances.
  std::optional<Eigen::Quaterniond> tip_orientation;
  FreeAxis tip_free_axis = FreeAxis::kNone;
  std::optional<double> tip_position_tolerance;  ///< none: requirements.tip_tolerance
  double tip_orientation_tolerance = 0.01;       ///< [rad]
  int tip_state = -1;  ///< the support state the tip goal is on (−1: the last)
  /// initialization: planner only.
  bool initial_path_asked = false;
  Requirement initial_path;
};

/// \brief The trajectory sampled every dt, with the kinematic figures at each sample (without
/// `figures`, the times only); on up to `threads` threads (the samples are the same whatever the
/// count).
DenseSamples SampleDensely(const Trajectory& trajectory, const RobotModel& robot,
                           ManipulabilityRows rows, double dt, int threads = 1,
                           bool figures = true);

/// \brief The largest |θ̇_j(t)| / v_max,j over the whole trajectory, exactly (the Hermite
/// velocity is quadratic on each interval).
double SpeedLimitOvershoot(const Trajectory& trajectory, const ProblemSpec& spec,
                           const RobotModel& robot);

/// How EvaluateResult may work.
struct EvaluationOptions {
  /// result->initial's dense samples being made elsewhere (beside the solve), else sampled here.
  std::function<DenseSamples()> initial_samples;
  int threads = 1;  ///< for the dense sampling
  /// Off: the dense figures (manipulability, σ_min and tip-speed statistics, and the samples'
  /// kinematic series) are left empty; the samples keep their times and every requirement is
  /// checked all the same. For callers that need only the trajectory (Planner::set_figures).
  bool figures = true;
};

/// \brief Retimes result->optimized first where it overshoots a speed or acceleration limit
/// (limits.retime), then fills result->report's figures, requirements, status and warnings from
/// the trajectories in *result (initial, optimized) and `outcome`, and the dense samples. Adds
/// the time it takes to timing_ms.check and timing_ms.report. The requirements, always these
/// twelve in this order (one that does not apply is met and says so): solver_usable, converged,
/// start_kept, goal_kept, position_limits, velocity_limits, acceleration_limits,
/// initial_path_found, collision_free, end_effector_reached, waypoints_reached, path_tracked.
/// `scene`: the spec's MakeCollisionScene, needed when collision is active (without it,
/// collision_free is unmet: not checked).
void EvaluateResult(const ProblemSpec& spec, const RobotModel& robot, const RunOutcome& outcome,
                    PlanResult* result, const CollisionScene* scene = nullptr,
                    const EvaluationOptions& options = {});

}  // namespace manipopt
