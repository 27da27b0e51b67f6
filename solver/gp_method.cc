// The GP optimiser's plan: goals, initialisation, LM with stiffen-and-resume, coarse to fine and
// many starts, then the shared evaluation.
#include <manipopt/solver/gp_method.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <numeric>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/max_manipulability.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/gp/sampling_planner.h>
#include <manipopt/solver/helper_thread.h>
#include <manipopt/solver/result_evaluation.h>

namespace manipopt {
namespace {

/// solver.coarse_to_fine applies above this many support states: a first solve on a grid 4×
/// coarser (recursively, down to this many or fewer) gives the full solve its start.
constexpr int kCoarseToFineAbove = 41;

using Clock = std::chrono::steady_clock;

double Milliseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[200];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c);
  return buffer;
}

// Re-solving for a missed tip goal: each round divides the end-effector covariance by this,
// down to the smallest covariance a config may give.
constexpr double kTipStiffening = 100.0;
constexpr double kMinTipCovariance = 1e-15;

TipError TipMiss(const RobotModel& robot, const Eigen::VectorXd& q, const TipTarget& target) {
  KinematicsData data(robot);
  ComputeForwardKinematics(robot, q, &data);
  return MeasureTipError(data.tip_pose, target);
}

void AddToBreakdown(const ceres::Solver::Summary& summary, SolveBreakdown* breakdown) {
  breakdown->residual_evaluations += summary.num_residual_evaluations;
  breakdown->jacobian_evaluations += summary.num_jacobian_evaluations;
  breakdown->rejected_steps += summary.num_unsuccessful_steps;
  breakdown->preprocess += 1e3 * summary.preprocessor_time_in_seconds;
  breakdown->residuals += 1e3 * summary.residual_evaluation_time_in_seconds;
  breakdown->jacobians += 1e3 * summary.jacobian_evaluation_time_in_seconds;
  breakdown->linear_solver += 1e3 * summary.linear_solver_time_in_seconds;
}

// Records LM's iterate after each step it accepts, so that a solve that ends in collision can
// return the last iterate that was not (Planner's "never worse than the start").
class IterateRecorder : public ceres::IterationCallback {
 public:
  explicit IterateRecorder(const ProblemBuilder* builder) : builder_(builder) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0 && summary.step_is_successful) {
      iterates_.push_back(builder_->CurrentTrajectory());
    }
    return ceres::SOLVER_CONTINUE;
  }
  std::vector<Trajectory>& iterates() { return iterates_; }

 private:
  const ProblemBuilder* builder_;
  std::vector<Trajectory> iterates_;
};

// What the requirements say of a trajectory's path: collision-free by the dense check, and
// within the position limits (the two that retiming cannot mend).
struct ReachingGoals {
  std::vector<Eigen::VectorXd> ranked;  ///< collision-free IK solutions, the best first
  int found = 0, collision_free = 0;
  double best_line_min_manipulability = 0.0;  ///< the straight line's to ranked.front()
};

struct PathFeasibility {
  bool clear = true, within_limits = true;
  double clearance = INFINITY;  ///< the dense check's least clearance [m]
  std::string where;            ///< body and obstacle of the least clearance
};
PathFeasibility CheckPath(const Trajectory& trajectory, const ProblemSpec& spec,
                          const RobotModel& robot, const CollisionScene* scene) {
  PathFeasibility f;
  if (scene) {
    const ClearanceCheck check =
        CheckClearance(trajectory, robot, *scene, trajectory.SampleTimes(spec.output.dt),
                       spec.collision.check_step);
    f.clearance = check.min_clearance;
    f.where = check.body + " to " + check.obstacle;
    f.clear = check.complete && check.min_clearance >= spec.requirements.min_clearance;
  }
  if (spec.limits.position) {
    f.within_limits = ComputeLimitExtrema(trajectory, spec, robot).position_excess <=
                      spec.requirements.limit_tolerance;
  }
  return f;
}

// Whether a trajectory keeps the start and goal the requirements hold (start_kept, goal_kept):
// soft boundary priors let LM's early iterates stray from them.
bool KeepsBoundaries(const Trajectory& trajectory, const ProblemSpec& spec) {
  const double tolerance = spec.requirements.boundary_tolerance;
  Eigen::VectorXd q, v;
  auto keeps = [&](const BoundarySpec& b, double t, bool position) {
    trajectory.Evaluate(t, &q, &v);
    if (position && b.position.size() == q.size() &&
        (q - b.position).lpNorm<Eigen::Infinity>() > tolerance) {
      return false;
    }
    if (b.velocity_hold != BoundarySpec::VelocityHold::kExact) return true;
    const Eigen::VectorXd wanted =
        b.velocity.size() == v.size() ? b.velocity : Eigen::VectorXd::Zero(v.size());
    return (v - wanted).lpNorm<Eigen::Infinity>() <= tolerance;
  };
  return keeps(spec.start, trajectory.start_time(), spec.start.fixed) &&
         keeps(spec.goal, trajectory.end_time(),
               spec.goal.fixed && !spec.goal.reach && !spec.goal.position_free);
}

// The fallback search checks at most this many LM iterates (latest first) densely for
// collision: each check costs about as much as the plan's own.
constexpr int kFallbackDenseChecks = 8;
// Never nearer a singular pose than the start: an optimum whose least manipulability (over the
// dense samples) falls below this share of the feasible start's takes the fallback too.
constexpr double kKeptMinManipulability = 0.9;

// The least manipulability over a trajectory's dense samples (output.dt), as the report has it
// (SampleDensely; here without the other series).
double DenseMinManipulability(const Trajectory& trajectory, const ProblemSpec& spec,
                              const RobotModel& robot) {
  KinematicsData data(robot);
  Eigen::VectorXd q;
  double least = INFINITY;
  for (double t : trajectory.SampleTimes(spec.output.dt)) {
    trajectory.Evaluate(t, &q);
    ComputeForwardKinematics(robot, q, &data);
    least = std::min(least, Manipulability(data.jacobian, spec.manipulability.rows));
  }
  return least;
}

// A stiffening round resumes the solve only while it makes progress: a miss that comes back
// at least this close to its size in the round before is stiffened once more, unsaid (a
// resumed solve can stop on the relative cost test before the miss moves: ur10_reach_position
// at acceleration limits held 6 mm at 1e-10 and met its goal at 1e-12), and a second such
// round ends the loop (said once).
constexpr double kStiffeningProgress = 0.99;

// Where m vanishes to second order (two singular values at once, or two singularities sharing
// one singular direction, as the UR10's straight elbow with wrist 2 at 0), ∇m = 0: the log
// factor cannot move a support state off such a point, so say so instead of failing silently.
std::vector<std::string> StuckAtSingularityWarnings(const Trajectory& initial,
                                                    const RobotModel& robot,
                                                    ManipulabilityRows rows) {
  std::vector<std::string> warnings;
  KinematicsData data(robot);
  JointVector gradient;
  for (int i = 0; i < initial.num_support_states(); ++i) {
    ComputeForwardKinematics(robot, initial.positions()[i], &data);
    const double m = ManipulabilityWithGradient(data, rows, &gradient);
    if (m < 1e-12 && gradient.norm() < 1e-9) {
      warnings.push_back(Format("support state %.0f (t = %.3g s)", i, initial.times()[i]) +
                         " of the initial trajectory is singular with a zero manipulability "
                         "gradient (m is second order there), so the manipulability factor "
                         "cannot move it; perturb the start, goal or waypoints");
    }
  }
  return warnings;
}

// A tip goal (goal.end_effector) as an IK target.
TipTarget GoalTarget(const ProblemSpec& spec) {
  TipTarget target;
  target.position = spec.goal.end_effector;
  target.orientation = spec.goal.end_effector_orientation;
  target.free_axis = spec.goal.end_effector_free_axis;
  return target;
}

// A reaching spec with its goal configuration chosen: the goal held softly (goal covariance) and
// the tip by an end-effector factor on the last state. Where the goal leaves the arm no
// freedom (as many joints as the goal constrains, or fewer: a full pose for a 6-joint arm) its
// IK solutions are isolated, so the chosen one is held exactly: a soft goal could only trade
// the tip's accuracy for manipulability, and the tip goal would be stiffened back.
ProblemSpec ReachingSpec(const ProblemSpec& spec, const Eigen::VectorXd& goal_configuration) {
  ProblemSpec resolved = spec;
  const BoundarySpec& goal = spec.goal;
  const int constrained = !goal.end_effector_orientation                   ? 3
                          : goal.end_effector_free_axis == FreeAxis::kNone ? 6
                                                                           : 5;
  resolved.goal.reach = false;
  resolved.goal.fixed = goal_configuration.size() <= constrained;
  resolved.goal.position = goal_configuration;
  resolved.end_effector.enabled = true;
  resolved.end_effector.from_goal = true;
  resolved.end_effector.position = spec.goal.end_effector;
  resolved.end_effector.orientation = spec.goal.end_effector_orientation;
  resolved.end_effector.free_axis = spec.goal.end_effector_free_axis;
  resolved.end_effector.orientation_covariance = spec.goal.end_effector_orientation_covariance;
  resolved.end_effector.position_tolerance = spec.goal.end_effector_position_tolerance;
  resolved.end_effector.orientation_tolerance = spec.goal.end_effector_orientation_tolerance;
  resolved.end_effector.index = -1;
  resolved.end_effector.covariance = spec.goal.end_effector_covariance;
  return resolved;
}

// The reaching initialisation (docs/method.md §8): inverse-kinematics solutions for the tip goal;
// with obstacles, those closer to them than requirements.min_clearance are dropped, and those
// within the planner's clearance ranked after the rest. Each is scored by the minimum
// manipulability along the straight line to it from the start, the best first.
ReachingGoals RankReachingGoals(const ProblemSpec& spec, const RobotModel& robot,
                                const CollisionScene* scene) {
  PositionIkOptions options;
  options.solutions = spec.initialization.ik_solutions;
  options.attempts = 20 * spec.initialization.ik_solutions;
  options.seed = spec.initialization.ik_seed;
  const TipTarget target = GoalTarget(spec);
  const PositionIkResult ik = SolveTipIk(robot, target, options);
  if (ik.solutions.empty()) {
    throw Error("no inverse-kinematics solution within the joint limits in " +
                    std::to_string(ik.attempts) + " attempts: the target may be out of reach",
                "", "goal.end_effector");
  }
  ReachingGoals goals;
  // Among obstacles, each solution also with every joint that allows it turned by whole turns
  // to lie nearest the start (the same pose, a shorter way there), or the other way where
  // that way folds the arm through itself: solvers spread their starts over the whole range,
  // and a wrist wound a turn away sweeps the hand round the arm.
  std::vector<Eigen::VectorXd> found = ik.solutions;
  // Among obstacles, the start's own branch too: one descent from the start configuration. The
  // random starts can miss it, and a goal past a flipped wrist or elbow is reached only through
  // a singular pose. (Without obstacles the K random solutions stay the paper's protocol.)
  Eigen::VectorXd from_start = spec.start.position;
  if (scene && RefineTipIk(robot, target, options, &from_start)) {
    bool known = false;
    for (const Eigen::VectorXd& other : found) {
      known = known || (other - from_start).norm() < options.min_separation;
    }
    if (!known) found.push_back(from_start);
  }
  for (size_t k = 0; scene && k < ik.solutions.size(); ++k) {
    const Eigen::VectorXd near =
        UnfoldedNearest(robot, *scene, ik.solutions[k], spec.start.position);
    bool known = false;
    for (const Eigen::VectorXd& other : found) known = known || (other - near).norm() < 0.1;
    if (!known) found.push_back(near);
  }
  goals.found = static_cast<int>(found.size());
  std::vector<Eigen::VectorXd> solutions;
  std::vector<bool> roomy;  // clear by the planner's clearance too
  double best_clearance = -INFINITY;
  std::string best_where;
  for (const Eigen::VectorXd& q : found) {
    if (!scene) {
      solutions.push_back(q);
      roomy.push_back(true);
      continue;
    }
    const ConfigurationClearance measured = MeasureConfiguration(robot, *scene, q);
    const double clearance = measured.clearance;
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best_where = measured.body + " to " + measured.other;
    }
    if (clearance < spec.requirements.min_clearance) continue;
    solutions.push_back(q);
    // Roomy as RRT-Connect counts it: clear of the obstacles by its clearance (its
    // self-collision pairs need only be apart, as `continue` above has checked).
    roomy.push_back(measured.obstacle_clearance >= spec.initialization.planner.clearance);
  }
  if (solutions.empty()) {
    throw Error(Format("every one of the %.0f inverse-kinematics solutions is in collision (the "
                       "clearest has %.3g m: ",
                       goals.found, best_clearance) +
                    best_where +
                    "); move the target, or raise initialization.ik_solutions to search more",
                "", "goal.end_effector");
  }
  goals.collision_free = static_cast<int>(solutions.size());
  ProblemSpec line_spec = ReachingSpec(spec, solutions.front());
  // Scored where the optimiser evaluates the trajectory: support states and interpolated
  // states (at least 8 per interval, so that a line's dip between support states is seen).
  std::vector<double> score_times;
  const int per_interval = std::max(spec.trajectory.interpolated_per_interval, 8);
  const int intervals = spec.trajectory.support_states - 1;
  for (int i = 0; i < intervals; ++i) {
    for (int k = 0; k <= per_interval; ++k) {
      score_times.push_back(spec.trajectory.duration * (i + k / (per_interval + 1.0)) / intervals);
    }
  }
  score_times.push_back(spec.trajectory.duration);
  KinematicsData data(robot);
  Eigen::VectorXd q, v, a;
  std::vector<double> line_min(solutions.size(), INFINITY);
  // Whether the arm passes through itself on the way (a UR elbow turned past ±π to reach a
  // solution a turn away): no path avoids that.
  std::vector<bool> line_folds(solutions.size(), false);
  for (size_t c = 0; c < solutions.size(); ++c) {
    line_spec.goal.position = solutions[c];
    const Trajectory line = InitialTrajectory(line_spec);
    for (double t : score_times) {
      line.Evaluate(t, &q, &v, &a);
      ComputeForwardKinematics(robot, q, &data);
      line_min[c] = std::min(line_min[c], Manipulability(data.jacobian, spec.manipulability.rows));
    }
    line_folds[c] = scene && LineTouchesItself(robot, *scene, spec.start.position, solutions[c]);
  }
  std::vector<size_t> order(solutions.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    if (line_folds[x] != line_folds[y]) return !line_folds[x];
    if (roomy[x] != roomy[y]) return static_cast<bool>(roomy[x]);
    return line_min[x] > line_min[y];
  });
  // A solution only a fold reaches is kept only when every one is (the optimiser may yet
  // find a way, and the dense check judges it); otherwise no candidate is spent on it.
  const bool some_unfolded = !line_folds[order.front()];
  for (size_t c : order) {
    if (!(some_unfolded && line_folds[c])) goals.ranked.push_back(solutions[c]);
  }
  goals.best_line_min_manipulability = line_min[order.front()];
  return goals;
}

void NoteReachingGoals(const ReachingGoals& goals, Report* report) {
  report->ik_solutions = goals.found;
  report->ik_collision_free = goals.collision_free;
  report->ik_best_min_manipulability = goals.best_line_min_manipulability;
}

// Phase 1, resolving the problem: with goal.end_effector, the goal configuration (the IK
// pick, or a warm start's last state); `duration: auto`; m_max (the spec's, or the estimate).
ProblemSpec ResolveProblem(const ProblemSpec& given, const RobotModel& robot,
                           const CollisionScene* scene, const Trajectory* warm_start,
                           Report* report) {
  ProblemSpec spec = given;
  if (given.goal.reach && warm_start) {
    // The warm start ends at the last plan's goal; the target may have moved since. One IK
    // descent takes it onto this target; where that does not converge the goal stays soft, for
    // the end-effector factor to pull.
    Eigen::VectorXd goal = warm_start->positions().back();
    const bool on_target = RefineTipIk(robot, GoalTarget(given), PositionIkOptions(), &goal);
    spec = ReachingSpec(given, on_target ? goal : warm_start->positions().back());
    if (!on_target) spec.goal.fixed = false;
  } else if (given.goal.reach) {
    const ReachingGoals goals = RankReachingGoals(given, robot, scene);
    spec = ReachingSpec(given, goals.ranked.front());
    NoteReachingGoals(goals, report);
  }
  // A path moving at t = 0 needs the arm moving: unless start.velocity is given, it starts at
  // the least joint velocity that moves the tip with the path (no null-space motion yet).
  const TipPath& path = spec.end_effector_path;
  const bool default_start_velocity =
      spec.start.velocity.size() == 0 &&
      spec.start.velocity_hold == BoundarySpec::VelocityHold::kExact;
  if (path.enabled() && path.Covers(0.0) && default_start_velocity) {
    spec.start.velocity = PathVelocity(robot, spec.start.position, path, 0.0);
  }
  if (spec.trajectory.auto_duration) {
    spec.trajectory.duration = AutoDuration(spec, robot);
    spec.trajectory.auto_duration = false;
  }
  report->duration = spec.trajectory.duration;
  report->m_max = spec.manipulability.m_max
                      ? *spec.manipulability.m_max
                      : EstimateMaxManipulability(robot, spec.manipulability.rows);
  return spec;
}

// A tip goal the stiffened factor left more than half its tolerance off: once its weight
// dominates hinges that pull the other way, LM's relative stopping test ends each resumed solve
// at once. The goal's support state is then moved onto the target by inverse kinematics (within
// the limits), if that takes less than kMaxGoalProjection rad; the dense check that follows
// judges the result like any other, and a warning says so.
constexpr double kMaxGoalProjection = 0.05;
void ProjectOntoTipGoal(const ProblemSpec& spec, const RobotModel& robot, Trajectory* trajectory,
                        Report* report) {
  const EndEffectorSpec& goal = spec.end_effector;
  if (!goal.enabled) return;
  const int index = spec.EndEffectorIndex();
  const TipTarget target = spec.EndEffectorTarget();
  const TipError miss = TipMiss(robot, trajectory->positions()[index], target);
  const double tolerance = goal.position_tolerance.value_or(spec.requirements.tip_tolerance);
  if (miss.distance <= 0.5 * tolerance &&
      (!goal.orientation || miss.angle <= 0.5 * goal.orientation_tolerance)) {
    return;
  }
  PositionIkOptions options;
  options.tolerance = 1e-7;
  options.angle_tolerance = 1e-7;
  options.max_iterations = 50;
  Eigen::VectorXd q = trajectory->positions()[index];
  if (!RefineTipIk(robot, target, options, &q)) return;
  const double moved = (q - trajectory->positions()[index]).norm();
  if (!(moved < kMaxGoalProjection)) return;
  std::vector<Eigen::VectorXd> positions = trajectory->positions();
  positions[index] = q;
  *trajectory = Trajectory(trajectory->times(), positions, trajectory->velocities());
  report->warnings.push_back(
      Format("the tip ended %.3g m and %.3g rad from its goal", miss.distance, miss.angle) +
      Format(" with the end-effector factor stiffened; its support state was moved %.3g rad "
             "(joint space) onto the goal by inverse kinematics",
             moved));
}

// Phases 3 and 4, building and optimising. A tip goal is a request, not a preference: if the
// weights of the other factors pull the tip off it, the end-effector factor is stiffened
// ×kTipStiffening and the solve resumed from where it stopped, until the tip is within half
// the tolerance (or the weight is at its bound). Position limits likewise: a trajectory past
// one by more than half requirements.limit_tolerance stiffens the limit hinges; and a collision
// found by the dense check stiffens the obstacle hinges. A miss that a round did not shrink
// (kStiffeningProgress) ends the loop with one warning instead of another round. The report
// counts every iteration. A coarse level of coarse to fine (final_level false) only warms up
// the next, so only the finest level checks and re-solves: between a coarse level's sparse
// points a crossing may have no hinge to stiffen (iiwa14 problem 47 of Table I with soft hinges
// re-solved its 13-state level six times, the excess stuck at 6.5 mrad).
//
// Never worse than the start: given `feasible_start` (the plan's initial trajectory, when it is
// collision-free and within the position limits) and an optimum that is not, or that passes
// nearer a singular pose (min m below kKeptMinManipulability of the start's), the last accepted
// LM iterate of the final level that is neither is returned instead (or the start itself), and
// the report says so.
struct Optimisation {
  Trajectory trajectory;
  bool usable = false, converged = false;
  double build_ms = 0.0, solve_ms = 0.0;   ///< summed over coarse-to-fine levels
  double final_trust_region_radius = 0.0;  ///< LM's trust radius where it stopped
};
// Stiffen-and-resume's bookkeeping: each miss's size when it was last stiffened, by what
// missed, and those that made no progress in the round before. A miss is stiffened (and said)
// when it is new or smaller than the last time; else it is noted as stalled.
class Stiffener {
 public:
  explicit Stiffener(Report* report) : report_(report) {}
  /// Starts a round: nothing stiffened or stalled yet.
  void NewRound() {
    stiffened_ = false;
    stalled_.clear();
  }
  bool Stiffen(const std::string& key, double miss, const std::string& warning) {
    const auto last = last_miss_.find(key);
    if (last != last_miss_.end() && miss >= kStiffeningProgress * last->second) {
      if (!no_progress_.insert(key).second) {
        stalled_.push_back(key);
        return false;
      }
    } else {
      no_progress_.erase(key);
      last_miss_[key] = miss;
      report_->warnings.push_back(warning);
    }
    stiffened_ = true;
    return true;
  }
  bool stiffened() const { return stiffened_; }
  /// Says which misses stalled, when the round stiffened nothing.
  void WarnStalled() const {
    if (stalled_.empty()) return;
    std::string names;
    for (const std::string& key : stalled_) names += (names.empty() ? "" : ", ") + key;
    report_->warnings.push_back("stiffening made no progress on " + names +
                                " in the last two rounds; stopped re-solving");
  }

 private:
  Report* report_;
  std::map<std::string, double> last_miss_;
  std::set<std::string> no_progress_;
  std::vector<std::string> stalled_;
  bool stiffened_ = false;
};

// The limits the optimum `current` misses, with their hinges stiffened in *spec.
void StiffenLimits(const RobotModel& robot, const Trajectory& current, ProblemSpec* spec,
                   Stiffener* stiffener) {
  // The position limits, at the exact extremes of the continuous trajectory: the hinges are
  // soft, and retiming (which mends speeds and accelerations) cannot move a position.
  if (spec->limits.position) {
    const LimitExtrema extrema = ComputeLimitExtrema(current, *spec, robot);
    LimitsSpec& limits = spec->limits;
    if (extrema.position_excess > 0.5 * spec->requirements.limit_tolerance &&
        limits.covariance / kTipStiffening >= kMinTipCovariance &&
        stiffener->Stiffen(
            "position_limits", extrema.position_excess,
            "the trajectory crossed the position limit of joint '" +
                robot.joints()[extrema.position_joint].name +
                Format("' by %.3g at t = %.4g s; re-solved with the limit hinges stiffened",
                       extrema.position_excess, extrema.position_time))) {
      limits.covariance /= kTipStiffening;
    }
  }
  // Speeds and accelerations, where retiming may not mend them: timed waypoints fix the
  // times.
  if ((spec->limits.velocity || spec->HasAccelerationLimits()) && !spec->MayRetime()) {
    const LimitExtrema extrema = ComputeLimitExtrema(current, *spec, robot);
    LimitsSpec& limits = spec->limits;
    const bool speed = extrema.velocity_excess > 0.5 * spec->requirements.limit_tolerance;
    const bool acceleration =
        extrema.acceleration_excess > 0.5 * spec->requirements.limit_tolerance;
    const char* what = speed ? "speed" : "acceleration";
    const int joint = speed ? extrema.velocity_joint : extrema.acceleration_joint;
    const double excess = speed ? extrema.velocity_excess : extrema.acceleration_excess;
    const double time = speed ? extrema.velocity_time : extrema.acceleration_time;
    if ((speed || acceleration) && limits.covariance / kTipStiffening >= kMinTipCovariance &&
        stiffener->Stiffen(
            speed ? "velocity_limits" : "acceleration_limits", excess,
            std::string("the trajectory exceeded the ") + what + " limit of joint '" +
                robot.joints()[joint].name +
                Format("' by %.3g at t = %.4g s, and its times are fixed; re-solved with "
                       "the limit hinges stiffened",
                       excess, time))) {
      limits.covariance /= kTipStiffening;
    }
  }
}

// The tip targets `current` misses (goal, waypoints, path), stiffened in *spec.
void StiffenTipTargets(const RobotModel& robot, const Trajectory& current, ProblemSpec* spec,
                       Stiffener* stiffener) {
  const double tip_tolerance = spec->requirements.tip_tolerance;
  // The goal pose (or position) on its support state.
  EndEffectorSpec& goal = spec->end_effector;
  if (goal.enabled) {
    const TipError miss =
        TipMiss(robot, current.positions()[spec->EndEffectorIndex()], spec->EndEffectorTarget());
    const double position_share =
        miss.distance / (0.5 * goal.position_tolerance.value_or(tip_tolerance));
    const double angle_share =
        goal.orientation ? miss.angle / (0.5 * goal.orientation_tolerance) : 0.0;
    if (std::max(position_share, angle_share) > 1.0 &&
        goal.covariance / kTipStiffening >= kMinTipCovariance &&
        stiffener->Stiffen(
            "end_effector", std::max(position_share, angle_share),
            goal.orientation
                ? Format("the tip ended %.3g m and %.3g rad from its goal pose at "
                         "end-effector covariance %.3g; re-solved with the goal stiffened",
                         miss.distance, miss.angle, goal.covariance)
                : Format("the tip ended %.3g m from its goal at end-effector "
                         "covariance %.3g; re-solved with the goal stiffened",
                         miss.distance, goal.covariance))) {
      goal.covariance /= kTipStiffening;
      goal.orientation_covariance =
          std::max(goal.orientation_covariance / kTipStiffening, kMinTipCovariance);
    }
  }
  // Waypoints: each one off by more than half its tolerance is stiffened.
  Eigen::VectorXd q;
  for (size_t k = 0; k < spec->end_effector_waypoints.size(); ++k) {
    TipWaypoint& w = spec->end_effector_waypoints[k];
    current.Evaluate(w.time, &q);
    const TipError miss = TipMiss(robot, q, w.target);
    const double share =
        std::max(miss.distance / (0.5 * w.position_tolerance.value_or(tip_tolerance)),
                 w.target.orientation ? miss.angle / (0.5 * w.orientation_tolerance) : 0.0);
    if (share <= 1.0 || w.covariance / kTipStiffening < kMinTipCovariance) continue;
    const std::string text =
        w.target.orientation
            ? Format(
                  "end_effector_waypoints.%.0f: the tip passed %.3g m and %.3g rad from it; "
                  "re-solved with it stiffened",
                  static_cast<double>(k), miss.distance, miss.angle)
            : Format(
                  "end_effector_waypoints.%.0f: the tip passed %.3g m from it; re-solved "
                  "with it stiffened",
                  static_cast<double>(k), miss.distance);
    if (!stiffener->Stiffen("end_effector_waypoints." + std::to_string(k), share, text)) continue;
    w.covariance /= kTipStiffening;
    w.orientation_covariance =
        std::max(w.orientation_covariance / kTipStiffening, kMinTipCovariance);
  }
  // The tip path, over the dense samples.
  TipPath& path = spec->end_effector_path;
  if (path.enabled()) {
    const PathTracking tracking =
        MeasurePathTracking(current, robot, path, current.SampleTimes(spec->output.dt));
    const double share = std::max(
        tracking.max_distance / (0.5 * path.position_tolerance.value_or(tip_tolerance)),
        path.has_orientation() ? tracking.max_angle / (0.5 * path.orientation_tolerance) : 0.0);
    if (share > 1.0 && path.covariance / kTipStiffening >= kMinTipCovariance &&
        stiffener->Stiffen(
            "end_effector_path", share,
            Format("end_effector_path: the tip strayed %.3g m and %.3g rad from it (worst "
                   "at t = %.4g s); re-solved with it stiffened",
                   tracking.max_distance, tracking.max_angle, tracking.worst_time))) {
      path.covariance /= kTipStiffening;
      path.orientation_covariance =
          std::max(path.orientation_covariance / kTipStiffening, kMinTipCovariance);
    }
  }
}

// A collision the dense check finds in `current`: the obstacle hinges stiffened in *spec.
void StiffenCollision(const RobotModel& robot, const CollisionScene* scene,
                      const Trajectory& current, ProblemSpec* spec, Stiffener* stiffener) {
  // A collision the dense check finds: the obstacle hinges stiffened. The miss is how far
  // below the required clearance the trajectory goes.
  if (scene && spec->collision.covariance / kTipStiffening >= kMinTipCovariance) {
    const PathFeasibility f = CheckPath(current, *spec, robot, scene);
    const double depth = spec->requirements.min_clearance - f.clearance;
    if (!f.clear && depth > 0.0 &&
        stiffener->Stiffen(
            "collision_free", depth,
            Format("the trajectory came %.3g m below the required clearance", depth) + " (" +
                f.where + "); re-solved with the obstacle hinges stiffened")) {
      spec->collision.covariance /= kTipStiffening;
    }
  }
}

// The final level's optimum, tidied: held on its tip goal, and within the position limits
// between support states (the hinges are soft).
void FinishOptimum(const ProblemSpec& spec, const ProblemSpec& solve_spec, const RobotModel& robot,
                   Report* report, Optimisation* optimisation_out) {
  Optimisation& optimisation = *optimisation_out;
  ProjectOntoTipGoal(solve_spec, robot, &optimisation.trajectory, report);
  // The limit hinges are soft: where the optimum still crosses a position limit between
  // support states, the joint's speeds at that interval's ends are lowered until it does not.
  const LimitExtrema crossing = ComputeLimitExtrema(optimisation.trajectory, spec, robot);
  if (spec.limits.position && crossing.position_excess > 0.0) {
    using Hold = BoundarySpec::VelocityHold;
    const int changed = KeepWithinPositionLimits(
        robot, {spec.start.velocity_hold != Hold::kFree, spec.goal.velocity_hold != Hold::kFree},
        &optimisation.trajectory);
    if (changed > 0) {
      report->warnings.push_back(
          "the optimum crossed the position limit of joint '" +
          robot.joints()[crossing.position_joint].name +
          Format("' by %.3g at t = %.4g s between support states; the speeds at the ends of "
                 "%.0f intervals were lowered to keep within the limits (positions unchanged)",
                 crossing.position_excess, crossing.position_time, static_cast<double>(changed)));
    }
  }
}

// Never worse than the start: the last accepted iterate that is collision-free, within the
// position limits and no nearer a singular pose, if the optimum is not (else the start).
void FallBackIfWorse(const ProblemSpec& spec, const RobotModel& robot, const CollisionScene* scene,
                     const Trajectory& feasible_start, const std::vector<Trajectory>& iterates,
                     Report* report, Optimisation* optimisation_out) {
  Optimisation& optimisation = *optimisation_out;
  const PathFeasibility end = CheckPath(optimisation.trajectory, spec, robot, scene);
  const bool keep_m = spec.manipulability.enabled;
  const double least_m =
      keep_m ? kKeptMinManipulability * DenseMinManipulability(feasible_start, spec, robot) : 0.0;
  const double optimum_m =
      keep_m ? DenseMinManipulability(optimisation.trajectory, spec, robot) : 0.0;
  if (!(end.clear && end.within_limits) || optimum_m < least_m) {
    const std::string why =
        !end.clear
            ? Format("had a least clearance of %.3g m", end.clearance) + " (" + end.where + ")"
        : !end.within_limits
            ? std::string("crossed a position limit")
            : Format(
                  "passed nearer a singular pose than the initial trajectory (min m %.3g, "
                  "below %.2g of its %.3g)",
                  optimum_m, kKeptMinManipulability, least_m / kKeptMinManipulability);
    // The cheap tests (limits, boundaries, m) first; the dense check on the few that pass.
    int chosen = -1, dense_checks = 0;
    for (int k = static_cast<int>(iterates.size()) - 1;
         k >= 0 && chosen < 0 && dense_checks < kFallbackDenseChecks; --k) {
      if (!CheckPath(iterates[k], spec, robot, nullptr).within_limits ||
          !KeepsBoundaries(iterates[k], spec) ||
          (keep_m && DenseMinManipulability(iterates[k], spec, robot) < least_m)) {
        continue;
      }
      ++dense_checks;
      if (CheckPath(iterates[k], spec, robot, scene).clear) chosen = k;
    }
    if (chosen >= 0) {
      optimisation.trajectory = iterates[chosen];
      report->fallback = "the optimum " + why +
                         Format(
                             "; returned LM iterate %.0f of %.0f, the last collision-free, "
                             "within the position limits and no nearer a singular pose",
                             chosen + 1.0, static_cast<double>(iterates.size()));
    } else {
      optimisation.trajectory = feasible_start;
      report->fallback = "the optimum " + why +
                         "; no recent LM iterate was collision-free, within the position "
                         "limits, no nearer a singular pose and at the start and goal, so "
                         "the initial trajectory is returned";
    }
    report->warnings.push_back(report->fallback);
  }
}

Optimisation Optimise(const ProblemSpec& spec, const std::shared_ptr<const RobotModel>& robot,
                      const std::shared_ptr<const CollisionScene>& scene, const Trajectory& initial,
                      Report* report, bool final_level,
                      const Trajectory* feasible_start = nullptr) {
  Optimisation optimisation;
  ProblemSpec solve_spec = spec;
  std::unique_ptr<ProblemBuilder> builder;
  Trajectory start_from = initial;
  ceres::Solver::Options options;
  ceres::Solver::Summary summary;
  bool options_valid = true;
  // The final level's accepted iterates, every round's, when a fallback may be needed.
  const bool record = final_level && scene && feasible_start;
  std::vector<Trajectory> iterates;
  Stiffener stiffener(report);
  const Clock::time_point begin = Clock::now();
  Clock::time_point built = begin;
  for (int round = 0;; ++round) {
    builder = std::make_unique<ProblemBuilder>(solve_spec, robot, report->m_max, scene);
    builder->Build(start_from);
    if (round == 0) built = Clock::now();
    options = MakeSolverOptions(solve_spec.solver, builder->num_parameters());
    IterateRecorder recorder(builder.get());
    if (record) {
      options.callbacks.push_back(&recorder);
      options.update_state_every_iteration = true;
    }
    std::string invalid;
    options_valid = options.IsValid(&invalid);
    if (!options_valid) {
      report->termination = "invalid solver options: " + invalid;
      break;
    }
    ceres::Solve(options, &builder->problem(), &summary);
    report->termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) +
                          ": " + summary.message;
    report->iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    AddToBreakdown(summary, &report->solve_breakdown);
    for (Trajectory& t : recorder.iterates()) iterates.push_back(std::move(t));
    if (!summary.IsSolutionUsable() || !final_level) break;
    const Trajectory current = builder->CurrentTrajectory();
    stiffener.NewRound();
    StiffenLimits(*robot, current, &solve_spec, &stiffener);
    StiffenTipTargets(*robot, current, &solve_spec, &stiffener);
    StiffenCollision(*robot, scene.get(), current, &solve_spec, &stiffener);
    if (!stiffener.stiffened()) {
      stiffener.WarnStalled();
      break;
    }
    start_from = current;
  }
  const Clock::time_point solved = Clock::now();
  optimisation.build_ms = Milliseconds(begin, built);
  optimisation.solve_ms = Milliseconds(built, solved);
  report->linear_solver = ceres::LinearSolverTypeToString(options.linear_solver_type);
  optimisation.trajectory = builder->CurrentTrajectory();
  report->factor_costs = builder->FactorCosts();
  optimisation.usable = summary.IsSolutionUsable() && options_valid;
  if (!summary.iterations.empty()) {
    optimisation.final_trust_region_radius = summary.iterations.back().trust_region_radius;
  }
  optimisation.converged = summary.termination_type == ceres::CONVERGENCE;
  if (final_level && optimisation.usable) {
    FinishOptimum(spec, solve_spec, *robot, report, &optimisation);
  }
  if (record && optimisation.usable) {
    FallBackIfWorse(spec, *robot, scene.get(), *feasible_start, iterates, report, &optimisation);
  }
  return optimisation;
}

// Coarse to fine (solver.coarse_to_fine): above kCoarseToFineAbove support states, first the
// same problem on a grid 4× coarser (itself coarse to fine), from the initial trajectory
// resampled onto it; then the full grid from that optimum. From a poor start, LM's relative
// stopping test ends a fine solve early, its per-iteration progress shrinking with the grid
// (docs/results.md, "Resolution").
Optimisation OptimiseCoarseToFine(const ProblemSpec& spec,
                                  const std::shared_ptr<const RobotModel>& robot,
                                  const std::shared_ptr<const CollisionScene>& scene,
                                  const Trajectory& initial, Report* report,
                                  bool final_level = true,
                                  const Trajectory* feasible_start = nullptr) {
  const int count = spec.trajectory.support_states;
  // State priors and the deprecated end_effector.index name support states of this grid.
  const bool indexed =
      !spec.state_priors.empty() || (spec.end_effector.enabled && spec.end_effector.index >= 0);
  if (!spec.solver.coarse_to_fine || count <= kCoarseToFineAbove || indexed) {
    return Optimise(spec, robot, scene, initial, report, final_level, feasible_start);
  }
  ProblemSpec coarse = spec;
  coarse.trajectory.support_states = (count - 1) / 4 + 1;
  const Optimisation rough =
      OptimiseCoarseToFine(coarse, robot, scene, OnSupportGrid(initial, coarse.trajectory), report,
                           /*final_level=*/false);
  // The fine level starts LM at the trust radius where the coarse level's stopped: that is
  // what the coarse level learnt about how far the model can be trusted. A fresh first radius
  // either overshoots (from 1e4, LM refused its first 4–5 steps on every Table I problem) or
  // crawls (Fig. 3 at 641 states: 30 against 24 iterations from the configured 3e2). With
  // obstacles the configured radius stays a cap: a long step can jump through an obstacle
  // that the hinges, acting only within ε, do not see.
  ProblemSpec fine_spec = spec;
  if (rough.usable) {
    const double cap = spec.CollisionActive() ? spec.solver.initial_trust_region_radius
                                              : kMaxInitialTrustRegionRadius;
    fine_spec.solver.initial_trust_region_radius =
        std::clamp(rough.final_trust_region_radius, kMinInitialTrustRegionRadius, cap);
  }
  Optimisation fine =
      Optimise(fine_spec, robot, scene,
               rough.usable ? OnSupportGrid(rough.trajectory, spec.trajectory) : initial, report,
               final_level, feasible_start);
  fine.build_ms += rough.build_ms;
  fine.solve_ms += rough.solve_ms;
  return fine;
}

// What the optimiser says about its run, for the shared evaluation (phase 5: retiming and the
// requirements).
RunOutcome Outcome(const ProblemSpec& spec, const Optimisation& optimised,
                   const Initialisation& initial, const std::string& termination) {
  RunOutcome outcome;
  outcome.usable = optimised.usable;
  outcome.converged = optimised.converged;
  outcome.termination = termination;
  outcome.tip_goal = spec.end_effector.enabled;
  outcome.tip_target = spec.end_effector.position;
  outcome.tip_orientation = spec.end_effector.orientation;
  outcome.tip_free_axis = spec.end_effector.free_axis;
  outcome.tip_position_tolerance = spec.end_effector.position_tolerance;
  outcome.tip_orientation_tolerance = spec.end_effector.orientation_tolerance;
  outcome.tip_state = spec.EndEffectorIndex();
  outcome.initial_path_asked = spec.initialization.kind == InitializationSpec::Kind::kPlanner;
  outcome.initial_path = initial.path;
  return outcome;
}

// Runs work(0 … count − 1) on `threads` workers (0: one per core), each index once; the results
// land where work puts them, so they do not depend on the thread count or timing. An exception
// thrown by work(k) is rethrown here, after every worker has stopped: that of the lowest k, so
// which one does not depend on timing either.
template <typename Work>
void ForEachOnWorkers(int count, int threads, Work work) {
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::clamp(workers, 1, count);
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> failures(count);
  auto run = [&] {
    for (int k = next++; k < count; k = next++) {
      try {
        work(k);
      } catch (...) {
        failures[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

// A candidate whose min m is below this share of the best min m among those ranked is passed
// over: its average may be high, but it crosses (or grazes) a singular pose.
constexpr double kSingularGuard = 0.5;
// Candidates are solved this many at a time (both cores of a small machine), and the search
// ends after a wave that gave a plan meeting every requirement with min m at least this share
// of m_max, or, for a tip goal, at least kSingularGuard × the best min m of a straight line to
// any of its collision-free IK solutions, where that is lower: a 6-joint arm whose every goal
// lies past a singular pose from the start (an elbow or wrist flipped) has no path that avoids
// it, and further seeds only cost time.
constexpr size_t kCandidateWave = 2;
constexpr double kEnoughMinManipulability = 0.1;

// The ranking rule (docs/method.md, "Many starts"): among the candidates that meet every
// requirement (if none does, those with the fewest unmet), those that pass no nearer a singular
// pose than their own initial trajectory (min m at least kKeptMinManipulability of its), where
// any does; of those, the ones whose min m is at least kSingularGuard × the largest min m among
// them; of those, the highest m avg; ties to the earlier candidate.
size_t ChooseCandidate(const std::vector<PlanResult>& results) {
  auto unmet = [](const PlanResult& r) {
    return std::count_if(r.report.requirements.begin(), r.report.requirements.end(),
                         [](const Requirement& q) { return !q.met; });
  };
  auto keeps_floor = [](const PlanResult& r) {
    return r.report.manipulability_optimized.min >=
           kKeptMinManipulability * r.report.manipulability_initial.min;
  };
  long fewest = unmet(results.front());
  for (const PlanResult& r : results) fewest = std::min(fewest, unmet(r));
  bool any_keeps = false;
  for (const PlanResult& r : results)
    any_keeps = any_keeps || (unmet(r) == fewest && keeps_floor(r));
  auto ranked = [&](const PlanResult& r) {
    return unmet(r) == fewest && (!any_keeps || keeps_floor(r));
  };
  double best_min = -INFINITY;
  for (const PlanResult& r : results) {
    if (ranked(r)) best_min = std::max(best_min, r.report.manipulability_optimized.min);
  }
  size_t chosen = results.size();
  for (size_t k = 0; k < results.size(); ++k) {
    const Statistic& m = results[k].report.manipulability_optimized;
    if (!ranked(results[k]) || m.min < kSingularGuard * best_min) continue;
    if (chosen == results.size() || m.avg > results[chosen].report.manipulability_optimized.avg) {
      chosen = k;
    }
  }
  return chosen == results.size() ? 0 : chosen;
}

// One plan of `given` (the context's spec, or a candidate's variant of it). `alone`: no other
// solve runs beside it, so its report may use the helper thread.
PlanResult SolveOnce(const MethodContext& context, const ProblemSpec& given,
                     const Trajectory* warm_start, bool alone) {
  const std::shared_ptr<const RobotModel>& robot = context.robot;
  const std::shared_ptr<const CollisionScene>& scene = context.scene;
  const Clock::time_point start = Clock::now();
  PlanResult result;
  Report& report = result.report;
  report.method = ToString(given.planner.kind);
  ProblemSpec spec = ResolveProblem(given, *robot, scene.get(), warm_start, &report);
  Initialisation initial = Initialise(spec, *robot, scene.get(), warm_start);
  // `duration: auto` follows the planner's path, not the straight line it replaced.
  if (given.trajectory.auto_duration && initial.path_points.size() > 2) {
    spec.trajectory.duration = AutoDurationAlong(initial.path_points, spec, *robot);
    report.duration = spec.trajectory.duration;
    initial.trajectory = TrajectoryAlongPath(initial.path_points, spec.trajectory.support_states,
                                             spec.trajectory.duration);
  }
  result.initial = initial.trajectory;
  // A free goal (with a tip path): the initialisation's end, which no prior holds.
  if (spec.goal.position_free) spec.goal.position = result.initial.positions().back();
  const Clock::time_point initialised = Clock::now();
  if (spec.manipulability.enabled) {
    report.warnings = StuckAtSingularityWarnings(result.initial, *robot, spec.manipulability.rows);
  }
  report.warnings.insert(report.warnings.end(), initial.warnings.begin(), initial.warnings.end());
  // Never worse than the start: an initial trajectory that is collision-free and within the
  // position limits is the fallback of an optimum that is not.
  bool feasible_start = false;
  if (scene) {
    const PathFeasibility start_path = CheckPath(result.initial, spec, *robot, scene.get());
    feasible_start = start_path.clear && start_path.within_limits;
  }
  const Trajectory* fallback = feasible_start ? &result.initial : nullptr;
  // Planning alone, the helper thread samples the initial trajectory for the report meanwhile.
  std::optional<Beside<DenseSamples>> initial_samples;
  if (alone && context.figures) {
    initial_samples.emplace([&] {
      return SampleDensely(result.initial, *robot, spec.manipulability.rows, spec.output.dt);
    });
  }
  const Optimisation optimised =
      warm_start
          ? Optimise(spec, robot, scene, result.initial, &report, /*final_level=*/true, fallback)
          : OptimiseCoarseToFine(spec, robot, scene, result.initial, &report,
                                 /*final_level=*/true, fallback);
  result.optimized = optimised.trajectory;
  EvaluateResult(
      spec, *robot, Outcome(spec, optimised, initial, report.termination), &result, scene.get(),
      {initial_samples ? [&] { return initial_samples->Get(); } : std::function<DenseSamples()>(),
       alone ? 2 : 1, context.figures});
  report.timing_ms.init = Milliseconds(start, initialised);
  report.timing_ms.build = optimised.build_ms;
  report.timing_ms.solve = optimised.solve_ms;
  report.timing_ms.total = Milliseconds(start, Clock::now());
  return result;
}

// initialization.candidates > 1 with the planner: every candidate solved, the best returned.
PlanResult SolveCandidates(const MethodContext& context) {
  const ProblemSpec& spec = context.spec;
  const Clock::time_point start = Clock::now();
  // The candidates: the planner's seeds in order, then the straight line. A tip goal's seeds
  // go to its ranked IK solutions in turn (seed k to solution k mod their number), the
  // straight line to the best.
  std::vector<ProblemSpec> specs;
  std::vector<std::string> names;
  std::optional<ReachingGoals> goals;
  if (spec.goal.reach) goals = RankReachingGoals(spec, *context.robot, context.scene.get());
  auto candidate = [&](int k) {
    if (!goals) return spec;
    const size_t pick = static_cast<size_t>(k) % goals->ranked.size();
    return ReachingSpec(spec, goals->ranked[pick]);
  };
  auto to_goal = [&](int k) {
    return goals ? " to IK solution " + std::to_string(k % goals->ranked.size() + 1)
                 : std::string();
  };
  const unsigned first_seed = spec.initialization.planner.seed;
  for (int k = 0; k < spec.initialization.candidates; ++k) {
    specs.push_back(candidate(k));
    specs.back().initialization.planner.seed = first_seed + static_cast<unsigned>(k);
    names.push_back("planner seed " + std::to_string(first_seed + k) + to_goal(k));
  }
  specs.push_back(candidate(0));
  specs.back().initialization.kind = InitializationSpec::Kind::kStraightLine;
  names.push_back("straight line" + to_goal(0));
  // In waves of kCandidateWave, the first seed and the straight line first: once a wave leaves
  // a plan that meets every requirement away from singular poses (min m at least
  // kEnoughMinManipulability of m_max), the rest are not started. The waves do not depend on
  // the number of threads, so neither does the result.
  std::vector<int> order = {0, static_cast<int>(specs.size()) - 1};
  for (int k = 1; k + 1 < static_cast<int>(specs.size()); ++k) order.push_back(k);
  std::vector<PlanResult> results;
  std::vector<int> ran;
  for (size_t wave = 0; wave < order.size(); wave += kCandidateWave) {
    const size_t size = std::min(kCandidateWave, order.size() - wave);
    std::vector<PlanResult> solved(size);
    ForEachOnWorkers(static_cast<int>(size), spec.solver.threads, [&](int k) {
      solved[k] = SolveOnce(context, specs[order[wave + k]], nullptr, false);
    });
    bool enough = false;
    for (size_t k = 0; k < size; ++k) {
      const Report& r = solved[k].report;
      double enough_min = kEnoughMinManipulability * r.m_max;
      if (goals) {
        enough_min = std::min(enough_min, kSingularGuard * goals->best_line_min_manipulability);
      }
      enough = enough || (r.all_requirements_met() && r.manipulability_optimized.min >= enough_min);
      ran.push_back(order[wave + k]);
      results.push_back(std::move(solved[k]));
    }
    if (enough) break;
  }
  const size_t chosen = ChooseCandidate(results);
  PlanResult result = std::move(results[chosen]);
  std::vector<CandidateOutcome> outcomes;
  for (size_t k = 0; k < results.size(); ++k) {
    const PlanResult& r = k == chosen ? result : results[k];
    CandidateOutcome o;
    o.start = names[ran[k]];
    o.status = r.report.status;
    o.manipulability = r.report.manipulability_optimized;
    o.min_clearance = r.report.min_clearance_optimized;
    for (const Requirement& q : r.report.requirements) {
      if (!q.met) o.unmet.push_back(q.name);
    }
    o.chosen = k == chosen;
    outcomes.push_back(o);
  }
  result.report.candidates = std::move(outcomes);
  if (goals) NoteReachingGoals(*goals, &result.report);
  result.report.timing_ms.total = Milliseconds(start, Clock::now());
  return result;
}

}  // namespace

PlanResult GpMethod::Plan(const MethodContext& context, const Trajectory* warm_start) const {
  const bool many = !warm_start &&
                    context.spec.initialization.kind == InitializationSpec::Kind::kPlanner &&
                    context.spec.initialization.candidates > 1;
  PlanResult result = many ? SolveCandidates(context)
                           : SolveOnce(context, context.spec, warm_start, /*alone=*/true);
  result.report.initialization =
      warm_start ? "warm_start" : ToString(context.spec.initialization.kind);
  return result;
}

}  // namespace manipopt
