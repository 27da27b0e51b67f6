// The initial trajectory, in one place: the straight line or waypoints (equal time per
// segment), RRT-Connect's collision-free path (OMPL: solver/gp/sampling_planner.h) timed by arc
// length, or a warm start moved onto the support grid.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/problem_spec.h>
#include <manipopt/solver/spec/requirement.h>

namespace manipopt {

/// \brief Throws manipopt::Error (naming `who`) unless `spec` has a goal configuration: a
/// goal.end_effector spec gets one from Planner::Plan (inverse kinematics), and start, goal
/// and waypoints need one value per joint.
void RequireGoalConfiguration(const ProblemSpec& spec, const char* who);

/// Initial support states for a straight-line or waypoints spec (equal time per segment).
Trajectory InitialTrajectory(const ProblemSpec& spec);

/// Support states along a joint-space polyline, timed by arc length u(t) = L·(3s² − 2s³),
/// s = t/T: at rest at both ends, fastest half-way.
Trajectory TrajectoryAlongPath(const std::vector<Eigen::VectorXd>& points, int support_states,
                               double duration);

/// A warm start on the spec's support grid: `initial` stretched over the duration (positions
/// interpolated, velocities scaled by the stretch).
Trajectory OnSupportGrid(const Trajectory& initial, const TrajectorySpec& grid);

/// \brief Support states along spec.end_effector_path: inverse kinematics followed from the
/// start configuration at the support and interpolated times (at least 8 per interval), each
/// solution seeding the next; velocities from central differences with their task-space part
/// set to the path's velocity (θ̇ = θ̇_fd + J⁺(ẋ_path − J θ̇_fd)). Before the path's span the
/// joints move linearly from the start, after it to the goal configuration (or stay, for a free
/// goal). Where inverse kinematics cannot follow the path, *warning says how far off it is.
Trajectory TrajectoryAlongTipPath(const ProblemSpec& spec, const RobotModel& robot,
                                  std::string* warning);

/// \brief The joint velocity at q closest to `guess` (zero if empty) that moves the tip as `path`
/// does at t: guess + J⁺(ẋ_path − J·guess), J the path's rows (3, or 6 with orientations).
/// With no guess, the minimum-norm velocity: what the planner holds the start velocity at when
/// a path starts at t = 0 and start.velocity is not given.
Eigen::VectorXd PathVelocity(const RobotModel& robot, const Eigen::VectorXd& q, const TipPath& path,
                             double t, const Eigen::VectorXd& guess = Eigen::VectorXd());

/// The initial trajectory a plan starts from, and whether the asked-for path was found.
struct Initialisation {
  Trajectory trajectory;
  Requirement path{"initial_path_found", true, "not asked for"};
  std::vector<std::string> warnings;  ///< what the user should know about it
  /// RRT-Connect's simplified path, when it gave the trajectory (else empty).
  std::vector<Eigen::VectorXd> path_points;
};

/// \brief A warm start on the support grid; else, with an end_effector_path, inverse kinematics
/// along it; else, for `initialization: planner`, RRT-Connect's path in `scene` (the straight
/// line, and an unmet initial_path_found, when none is found; a null scene, collision off, has
/// nothing to avoid); else the straight line or waypoints.
Initialisation Initialise(const ProblemSpec& spec, const RobotModel& robot,
                          const CollisionScene* scene, const Trajectory* warm_start);

}  // namespace manipopt
