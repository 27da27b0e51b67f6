// ProblemBuilder: wires the factors to the support states.
#include <manipopt/solver/gp/problem_builder.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ceres/manifold.h>

#include <manipopt/core/error.h>

#include <manipopt/factors/end_effector_factor.h>
#include <manipopt/factors/gp_prior_factor.h>
#include <manipopt/factors/limit_factors.h>
#include <manipopt/factors/manipulability_factor.h>
#include <manipopt/factors/obstacle_factor.h>
#include <manipopt/factors/point_factor.h>
#include <manipopt/factors/state_prior_factor.h>
#include <manipopt/solver/gp/initialization.h>

namespace manipopt {

namespace {

ceres::LinearSolverType ChooseLinearSolver(SolverSpec::LinearSolver choice, int num_parameters) {
  switch (choice) {
    case SolverSpec::LinearSolver::kDenseQr:
      return ceres::DENSE_QR;
    case SolverSpec::LinearSolver::kDenseNormalCholesky:
      return ceres::DENSE_NORMAL_CHOLESKY;
    case SolverSpec::LinearSolver::kSparseNormalCholesky:
      return ceres::SPARSE_NORMAL_CHOLESKY;
    case SolverSpec::LinearSolver::kAuto:
      break;
  }
  // Measured with manipopt_bench_planner (docs/results.md): dense normal equations win for
  // short chains, sparse Cholesky of the block-tridiagonal system for long ones.
  return num_parameters <= kAutoDenseMaxParameters ? ceres::DENSE_NORMAL_CHOLESKY
                                                   : ceres::SPARSE_NORMAL_CHOLESKY;
}

constexpr double kMinLmDiagonal = 1e4;

}  // namespace

ProblemBuilder::ProblemBuilder(const ProblemSpec& spec, std::shared_ptr<const RobotModel> robot,
                               double m_max, std::shared_ptr<const CollisionScene> scene)
    : spec_(spec), robot_(std::move(robot)), m_max_(m_max), scene_(std::move(scene)) {
  if (!robot_) throw Error("ProblemBuilder needs a robot model, got a null pointer", "", "robot");
  RequireGoalConfiguration(spec_, "ProblemBuilder");
  // Everything Build indexes or sizes by. (Not the feasibility checks: a reaching spec's goal
  // configuration is the planner's inverse-kinematics pick, held softly, and may lie in the
  // limits' margin, which the limit hinges then leave.)
  spec_.ValidateRanges(*robot_);
  if (spec_.CollisionActive() && !scene_) {
    throw Error(
        "collision is on: ProblemBuilder needs the problem's collision scene (MakeCollisionScene)",
        "", "collision");
  }
  if (!(m_max_ > 0.0) || !std::isfinite(m_max_)) {
    throw Error("ProblemBuilder needs a finite m_max > 0", "", "manipulability.m_max");
  }
}

int ProblemBuilder::num_parameters() const {
  return static_cast<int>(states_.size()) * 2 * robot_->num_joints();
}

int ProblemBuilder::num_residual_blocks() const {
  return problem_ ? problem_->NumResidualBlocks() : 0;
}

ceres::Problem& ProblemBuilder::problem() {
  if (!problem_) throw std::logic_error("ProblemBuilder::problem() before Build()");
  return *problem_;
}

int ProblemBuilder::num_residual_blocks(const std::string& group) const {
  const auto found = groups_.find(group);
  return found == groups_.end() ? 0 : static_cast<int>(found->second.size());
}

void ProblemBuilder::Add(const std::string& group, ceres::CostFunction* cost, int first_state,
                         bool two_states) {
  ceres::ResidualBlockId id =
      two_states ? problem_->AddResidualBlock(cost, nullptr, states_[first_state].data(),
                                              states_[first_state + 1].data())
                 : problem_->AddResidualBlock(cost, nullptr, states_[first_state].data());
  groups_[group].push_back(id);
}

// What the point factors share: the limit hinges, the manipulability cost and the obstacle
// hinge with its scene.
struct ProblemBuilder::PointCosts {
  LimitHinge position, velocity;
  ManipulabilityCost manipulability;
  bool collision_on = false;
  std::shared_ptr<const CollisionScene> scene;
  ObstacleHinge obstacle;
};

void ProblemBuilder::Build(const Trajectory& initial) {
  AddStates(initial);
  AddGpPriors();
  AddBoundaryPriors();
  BoundSupportStates();
  AddStatePriors(initial);
  const EvaluationSlots slots = ReserveSlots();
  AddTipTargets(slots);
  const PointCosts costs = MakePointCosts();
  AddSupportFactors(slots, costs);
  AddIntervalFactors(slots, costs);
}

// The support states [θᵢ; θ̇ᵢ] from the initial trajectory, each a parameter block.
void ProblemBuilder::AddStates(const Trajectory& initial) {
  const int n = robot_->num_joints();
  const int count = initial.num_support_states();
  if (initial.num_joints() != n || count != spec_.trajectory.support_states) {
    throw Error("the initial trajectory needs " + std::to_string(spec_.trajectory.support_states) +
                    " support states of " + std::to_string(n) + " joints",
                "", "initial");
  }
  times_ = initial.times();
  states_.assign(count, std::vector<double>(2 * n));
  for (int i = 0; i < count; ++i) {
    Eigen::Map<Eigen::VectorXd>(states_[i].data(), n) = initial.positions()[i];
    Eigen::Map<Eigen::VectorXd>(states_[i].data() + n, n) = initial.velocities()[i];
  }
  ceres::Problem::Options options;
  options.enable_fast_removal = false;
  // Ceres' per-block checks (block sizes, no repeated parameter block in a residual block) are
  // what Build guarantees by construction; tests/solver/problem_builder_test.cc checks them.
  options.disable_all_safety_checks = true;
  problem_ = std::make_unique<ceres::Problem>(options);
  groups_.clear();
  cache_ = std::make_shared<KinematicsCache>(robot_);
  for (int i = 0; i < count; ++i) problem_->AddParameterBlock(states_[i].data(), 2 * n);
}

void ProblemBuilder::AddGpPriors() {
  const int n = robot_->num_joints();
  const int count = static_cast<int>(states_.size());
  const Eigen::MatrixXd qc = spec_.QcMatrix(n);
  for (int i = 0; i + 1 < count; ++i) {
    Add("gp_prior", new GpPriorFactor(times_[i + 1] - times_[i], qc), i, true);
  }
}

void ProblemBuilder::AddBoundaryPriors() {
  const int n = robot_->num_joints();
  const int count = static_cast<int>(states_.size());
  auto boundary = [&](const BoundarySpec& b, int index, const std::string& group) {
    Eigen::VectorXd mean(2 * n), sigma(2 * n);
    mean.head(n) = b.position;
    mean.tail(n) = b.velocity.size() ? b.velocity : Eigen::VectorXd::Zero(n);
    sigma.head(n).setConstant(b.fixed ? INFINITY : std::sqrt(b.covariance));
    const bool velocity_prior = b.velocity_hold == BoundarySpec::VelocityHold::kPrior;
    const bool velocity_held = b.velocity_hold == BoundarySpec::VelocityHold::kExact;
    sigma.tail(n).setConstant(velocity_prior ? std::sqrt(b.velocity_covariance) : INFINITY);
    // Held components are set to their values and kept constant by a SubsetManifold.
    std::vector<int> constant;
    if (b.position_free) sigma.head(n).setConstant(INFINITY);  // no prior: the optimiser's
    if (b.fixed) {
      Eigen::Map<Eigen::VectorXd>(states_[index].data(), n) = b.position;
      for (int j = 0; j < n; ++j) constant.push_back(j);
    }
    if (velocity_held) {
      Eigen::Map<Eigen::VectorXd>(states_[index].data() + n, n) = mean.tail(n);
      for (int j = 0; j < n; ++j) constant.push_back(n + j);
    }
    if (!constant.empty()) {
      problem_->SetManifold(states_[index].data(), new ceres::SubsetManifold(2 * n, constant));
    }
    if ((!b.fixed && !b.position_free) || velocity_prior) {
      Add(group, new StatePriorFactor(mean, sigma), index);  // a free goal has no position prior
    }
  };
  boundary(spec_.start, 0, "start_prior");
  boundary(spec_.goal, count - 1, "goal_prior");
}

// Support states bounded as Ceres parameter bounds: positions within the joint limits,
// speeds within ±v_max. A step past them is projected back onto them and searched along,
// where a step into a stiff hinge was refused (the Gauss–Newton model of an inactive hinge
// cannot see it coming), and a tip goal at a joint limit could hold a support state past it.
// The hinges stay, pulling inside the margins, and they limit the interpolated states. Held
// components are constants and keep their values; Ceres starts from a feasible point.
void ProblemBuilder::BoundSupportStates() {
  const int n = robot_->num_joints();
  const int count = static_cast<int>(states_.size());
  auto bound = [&](int i, int k, double lower, double upper) {
    if (!std::isfinite(lower) || !std::isfinite(upper)) return;
    states_[i][k] = std::clamp(states_[i][k], lower, upper);
    problem_->SetParameterLowerBound(states_[i].data(), k, lower);
    problem_->SetParameterUpperBound(states_[i].data(), k, upper);
  };
  using Hold = BoundarySpec::VelocityHold;
  for (int i = 0; i < count; ++i) {
    const bool position_held =
        (i == 0 && spec_.start.fixed) || (i == count - 1 && spec_.goal.fixed);
    const bool velocity_held = (i == 0 && spec_.start.velocity_hold == Hold::kExact) ||
                               (i == count - 1 && spec_.goal.velocity_hold == Hold::kExact);
    for (int j = 0; j < n; ++j) {
      if (spec_.limits.position && !position_held) {
        bound(i, j, robot_->joints()[j].lower, robot_->joints()[j].upper);
      }
      if (spec_.limits.velocity && !velocity_held) {
        const double v = spec_.MaxVelocity(*robot_, j);
        bound(i, n + j, -v, v);
      }
    }
  }
}

void ProblemBuilder::AddStatePriors(const Trajectory& initial) {
  const int n = robot_->num_joints();
  for (const StatePriorSpec& p : spec_.state_priors) {
    Eigen::VectorXd mean(2 * n), sigma(2 * n);
    mean.head(n) = p.mean_from_initial ? initial.positions()[p.index] : p.position;
    mean.tail(n) = initial.velocities()[p.index];
    sigma.head(n).setConstant(std::sqrt(p.covariance));
    sigma.tail(n).setConstant(p.velocity_covariance ? std::sqrt(*p.velocity_covariance) : INFINITY);
    Add("state_prior", new StatePriorFactor(mean, sigma), p.index);
  }
}

// One kinematics-cache slot per evaluation point, shared by every factor on it.
ProblemBuilder::EvaluationSlots ProblemBuilder::ReserveSlots() {
  const int count = static_cast<int>(states_.size());
  const int per_interval = spec_.trajectory.interpolated_per_interval;
  const bool own_path_points = spec_.end_effector_path.enabled() && per_interval == 0;
  cache_->Reserve(count + (count - 1) * (own_path_points ? kPathPointsPerInterval : per_interval) +
                  static_cast<int>(spec_.end_effector_waypoints.size()));
  EvaluationSlots slots;
  std::vector<int>& support_slots = slots.support;
  std::vector<std::vector<int>>& interval_slots = slots.interval;
  support_slots.resize(count);
  interval_slots.resize(count - 1);
  for (int i = 0; i < count; ++i) support_slots[i] = cache_->AddSlot();
  for (int i = 0; i + 1 < count; ++i) {
    for (int k = 0; k < per_interval; ++k) interval_slots[i].push_back(cache_->AddSlot());
  }

  return slots;
}

// The tip targets: the end-effector goal, the timed waypoints and the tip path.
void ProblemBuilder::AddTipTargets(const EvaluationSlots& slots) {
  const int count = static_cast<int>(states_.size());
  const std::vector<int>& support_slots = slots.support;
  const std::vector<std::vector<int>>& interval_slots = slots.interval;
  const int per_interval = spec_.trajectory.interpolated_per_interval;
  // End-effector position goal.
  if (spec_.end_effector.enabled && spec_.end_effector.orientation) {
    const EndEffectorSpec& goal = spec_.end_effector;
    Add("end_effector",
        new EndEffectorPoseFactor(cache_, support_slots[spec_.EndEffectorIndex()],
                                  EvaluationPoint::Support(), goal.position, *goal.orientation,
                                  goal.free_axis, std::sqrt(goal.covariance),
                                  std::sqrt(goal.orientation_covariance)),
        spec_.EndEffectorIndex());
  } else if (spec_.end_effector.enabled) {
    Add("end_effector",
        new EndEffectorPositionFactor(cache_, support_slots[spec_.EndEffectorIndex()],
                                      EvaluationPoint::Support(), spec_.end_effector.position,
                                      std::sqrt(spec_.end_effector.covariance)),
        spec_.EndEffectorIndex());
  }

  // Tip waypoints: on the support state at their time, or on the interpolated state there.
  for (const TipWaypoint& w : spec_.end_effector_waypoints) {
    int i = 0;
    while (i + 2 < count && times_[i + 1] <= w.time) ++i;
    const double tau = w.time - times_[i], dt = times_[i + 1] - times_[i];
    const bool at_start = tau < 1e-9, at_end = dt - tau < 1e-9;
    const int state = at_end ? i + 1 : i;
    const bool support = at_start || at_end;
    const EvaluationPoint point =
        support ? EvaluationPoint::Support() : EvaluationPoint::Interpolated(tau, dt);
    const int slot = support ? support_slots[state] : cache_->AddSlot();
    ceres::CostFunction* factor =
        w.target.orientation
            ? static_cast<ceres::CostFunction*>(new EndEffectorPoseFactor(
                  cache_, slot, point, w.target.position, *w.target.orientation, w.target.free_axis,
                  std::sqrt(w.covariance), std::sqrt(w.orientation_covariance)))
            : new EndEffectorPositionFactor(cache_, slot, point, w.target.position,
                                            std::sqrt(w.covariance));
    Add("end_effector_waypoints", factor, support ? state : i, !support);
  }

  // A tip path: a factor on every support and interpolated state in its time span (sharing
  // the points' kinematics-cache slots with the manipulability factors).
  const TipPath& path = spec_.end_effector_path;
  if (path.enabled()) {
    const double position_sigma = std::sqrt(path.covariance);
    const double orientation_sigma = std::sqrt(path.orientation_covariance);
    auto fixed_state = [&](int i) {
      return (i == 0 && spec_.start.fixed) || (i == count - 1 && spec_.goal.fixed);
    };
    for (int i = 0; i < count; ++i) {
      if (fixed_state(i) || !path.Covers(times_[i])) continue;
      Add("end_effector_path",
          new TipPathFactor(cache_, {support_slots[i]}, {EvaluationPoint::Support()},
                            {path.At(times_[i])}, position_sigma, orientation_sigma),
          i);
    }
    // Without interpolated states the path still needs points between support states, or the
    // tip would be free there: kPathPointsPerInterval of its own.
    const int path_points = per_interval > 0 ? per_interval : kPathPointsPerInterval;
    for (int i = 0; i + 1 < count; ++i) {
      const double dt = times_[i + 1] - times_[i];
      std::vector<int> slots;
      std::vector<EvaluationPoint> points;
      std::vector<TipTarget> targets;
      for (int k = 1; k <= path_points; ++k) {
        const double tau = dt * k / (path_points + 1);
        if (!path.Covers(times_[i] + tau)) continue;
        slots.push_back(per_interval > 0 ? interval_slots[i][k - 1] : cache_->AddSlot());
        points.push_back(EvaluationPoint::Interpolated(tau, dt));
        targets.push_back(path.At(times_[i] + tau));
      }
      if (slots.empty()) continue;
      Add("end_effector_path",
          new TipPathFactor(cache_, slots, points, targets, position_sigma, orientation_sigma), i,
          true);
    }
  }
}

ProblemBuilder::PointCosts ProblemBuilder::MakePointCosts() const {
  const int n = robot_->num_joints();
  PointCosts costs;
  for (const Joint& joint : robot_->joints()) {
    costs.position.lower.push_back(joint.lower);
    costs.position.upper.push_back(joint.upper);
  }
  for (int j = 0; j < n; ++j) {
    const double v = spec_.MaxVelocity(*robot_, j);
    costs.velocity.lower.push_back(-v);
    costs.velocity.upper.push_back(v);
  }
  costs.position.margin = spec_.limits.margin;
  costs.velocity.margin = spec_.limits.velocity_margin;
  costs.position.sigma = costs.velocity.sigma = std::sqrt(spec_.limits.covariance);

  costs.manipulability.rows = spec_.manipulability.rows;
  costs.manipulability.m_max = m_max_;
  costs.manipulability.c = spec_.manipulability.c;
  costs.manipulability.covariance = spec_.manipulability.covariance;

  costs.collision_on = spec_.CollisionActive();
  costs.scene = scene_;
  if (costs.collision_on) {
    costs.obstacle.epsilon = spec_.collision.epsilon;
    costs.obstacle.self_epsilon = spec_.collision.self_epsilon;
    costs.obstacle.sigma = std::sqrt(spec_.collision.covariance);
  }
  return costs;
}

// A support state whose position is held fixed gets no position-only factors: they would be
// constants.
bool ProblemBuilder::FixedPosition(int i) const {
  const int count = static_cast<int>(states_.size());
  return (i == 0 && spec_.start.fixed) || (i == count - 1 && spec_.goal.fixed);
}

// Point factors on every support state.
void ProblemBuilder::AddSupportFactors(const EvaluationSlots& slots, const PointCosts& costs) {
  const int count = static_cast<int>(states_.size());
  const bool manipulability_on = spec_.manipulability.enabled;
  for (int i = 0; i < count; ++i) {
    const std::vector<EvaluationPoint> support = {EvaluationPoint::Support()};
    if (manipulability_on && !FixedPosition(i)) {
      Add("manipulability",
          new ManipulabilityFactor(cache_, slots.support[i], support[0], costs.manipulability), i);
    }
    if (costs.collision_on && !FixedPosition(i)) {
      Add("obstacles",
          new ObstacleFactor(cache_, {slots.support[i]}, support, costs.scene, costs.obstacle), i);
    }
    if (spec_.limits.position && !FixedPosition(i)) {
      Add("joint_limits",
          new LimitFactor(LimitFactor::Quantity::kPosition, costs.position, support), i);
    }
    if (spec_.limits.velocity) {
      Add("velocity_limits",
          new LimitFactor(LimitFactor::Quantity::kVelocity, costs.velocity, support), i);
    }
  }
}

// The factors of each interval: acceleration limits, exact peaks, and the interpolated states.
void ProblemBuilder::AddIntervalFactors(const EvaluationSlots& slots, const PointCosts& costs) {
  const int n = robot_->num_joints();
  const int count = static_cast<int>(states_.size());
  const int per_interval = spec_.trajectory.interpolated_per_interval;
  const bool manipulability_on = spec_.manipulability.enabled;
  // Acceleration limits: one factor per interval bounds θ̈ on all of it (factors/limit_factors.h).
  if (spec_.HasAccelerationLimits()) {
    LimitHinge acceleration_hinge;
    for (int j = 0; j < n; ++j) {
      acceleration_hinge.lower.push_back(-spec_.MaxAcceleration(j));
      acceleration_hinge.upper.push_back(spec_.MaxAcceleration(j));
    }
    acceleration_hinge.margin = spec_.limits.acceleration_margin;
    acceleration_hinge.sigma = std::sqrt(spec_.limits.covariance);
    for (int i = 0; i + 1 < count; ++i) {
      Add("acceleration_limits",
          new AccelerationLimitFactor(acceleration_hinge, times_[i + 1] - times_[i]), i, true);
    }
  }
  // Position (and, where times are fixed, speed) limits at each interval's exact peaks
  // (factors/limit_factors.h): the continuous trajectory, not only its evaluation points, is
  // held within them.
  for (int i = 0; i + 1 < count; ++i) {
    const double interval = times_[i + 1] - times_[i];
    if (spec_.limits.position) {
      Add("joint_limits", new PeakLimitFactor(costs.position, interval, PeakOf::kPosition), i,
          true);
    }
    // Where retiming may mend a speed overshoot it does, keeping the path (and m along it).
    if (spec_.limits.velocity && !spec_.MayRetime()) {
      Add("velocity_limits", new PeakLimitFactor(costs.velocity, interval, PeakOf::kSpeed), i,
          true);
    }
  }
  // Interpolated states: each kind bundles the points of one interval into one residual block
  // (factors/point_factor.h says why).
  for (int i = 0; per_interval > 0 && i + 1 < count; ++i) {
    const double dt = times_[i + 1] - times_[i];
    std::vector<EvaluationPoint> points;
    for (int k = 1; k <= per_interval; ++k) {
      points.push_back(EvaluationPoint::Interpolated(dt * k / (per_interval + 1), dt));
    }
    if (manipulability_on && spec_.manipulability.interpolated) {
      Add("manipulability",
          new ManipulabilityFactor(cache_, slots.interval[i], points, costs.manipulability), i,
          true);
    }
    if (costs.collision_on && spec_.collision.interpolated) {
      Add("obstacles",
          new ObstacleFactor(cache_, slots.interval[i], points, costs.scene, costs.obstacle), i,
          true);
    }
    if (spec_.limits.interpolated && spec_.limits.position) {
      Add("joint_limits", new LimitFactor(LimitFactor::Quantity::kPosition, costs.position, points),
          i, true);
    }
    if (spec_.limits.interpolated && spec_.limits.velocity) {
      Add("velocity_limits",
          new LimitFactor(LimitFactor::Quantity::kVelocity, costs.velocity, points), i, true);
    }
  }
}

Trajectory ProblemBuilder::CurrentTrajectory() const {
  const int n = robot_->num_joints();
  std::vector<Eigen::VectorXd> positions, velocities;
  for (const std::vector<double>& x : states_) {
    positions.push_back(Eigen::Map<const Eigen::VectorXd>(x.data(), n));
    velocities.push_back(Eigen::Map<const Eigen::VectorXd>(x.data() + n, n));
  }
  return Trajectory(times_, positions, velocities);
}

std::map<std::string, double> ProblemBuilder::FactorCosts() {
  // Block by block, summed in the group's order as Problem::Evaluate sums them: an Evaluate over
  // a subset of the blocks first builds a program of them, which costs more than the blocks.
  std::map<std::string, double> costs;
  for (const auto& [group, ids] : groups_) {
    double cost = 0.0;
    for (const ceres::ResidualBlockId id : ids) {
      double block_cost = 0.0;
      problem_->EvaluateResidualBlock(id, /*apply_loss_function=*/false, &block_cost, nullptr,
                                      nullptr);
      cost += block_cost;
    }
    costs[group] = cost;
  }
  return costs;
}

ceres::Solver::Options MakeSolverOptions(const SolverSpec& solver, int num_parameters) {
  ceres::Solver::Options options;
  options.minimizer_type = ceres::TRUST_REGION;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = ChooseLinearSolver(solver.linear_solver, num_parameters);
  options.max_num_iterations = solver.max_iterations;
  options.function_tolerance = solver.function_tolerance;
  options.gradient_tolerance = solver.gradient_tolerance;
  options.parameter_tolerance = solver.parameter_tolerance;
  options.initial_trust_region_radius = solver.initial_trust_region_radius;
  // Damp every parameter by at least kMinLmDiagonal/radius in unscaled units (as GTSAM's λI
  // does) instead of Ceres' default Jacobi-scaled damping: support velocities are only weakly
  // determined (Qc = 1e5 makes the GP prior nearly flat), so scaled damping lets the first LM
  // steps swing them by tens of rad/s into the velocity hinges, and the trust region then
  // collapses (docs/results.md, "LM damping").
  options.jacobi_scaling = false;
  options.min_lm_diagonal = kMinLmDiagonal;
  // With the support states bounded, Ceres searches along each projected step (an Armijo line
  // search). Bisection needs only costs; the default cubic interpolation also evaluates
  // Jacobians and, on Table I, took 92.5 median iterations and 55 ms against 52 and 33 ms.
  options.line_search_interpolation_type = ceres::BISECTION;
  options.num_threads = 1;  // the kinematics cache is shared by the factors
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  return options;
}

}  // namespace manipopt
