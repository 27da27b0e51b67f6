// ProblemBuilder: ProblemSpec + robot + initial trajectory → ceres::Problem, one parameter
// block [θᵢ; θ̇ᵢ] per support state, every paper factor as a residual block (docs/config.md
// lists which keys add which factors).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ceres/problem.h>
#include <ceres/solver.h>

#include <manipopt/core/trajectory.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// linear_solver: auto uses dense normal equations up to this many parameters, sparse Cholesky
/// above (measured: docs/results.md).
constexpr int kAutoDenseMaxParameters = 48;

/// With trajectory.interpolated_per_interval: 0, an end_effector_path still holds the tip at
/// this many points inside each interval.
constexpr int kPathPointsPerInterval = 8;

/// The Ceres options the planner solves with (LM, damping, tolerances, linear solver).
ceres::Solver::Options MakeSolverOptions(const SolverSpec& solver, int num_parameters);

class ProblemBuilder {
 public:
  /// \param[in] m_max the resolved manipulability bound (the spec's, or the estimate).
  /// \param[in] scene the spec's MakeCollisionScene, shared; needed when collision is on (the
  /// scene holds the robot's bodies, read from its geometry), else ignored.
  ProblemBuilder(const ProblemSpec& spec, std::shared_ptr<const RobotModel> robot, double m_max,
                 std::shared_ptr<const CollisionScene> scene = nullptr);

  /// \brief Creates the problem around a copy of `initial`'s support states.
  void Build(const Trajectory& initial);

  /// The problem Build made. Precondition: Build was called (else std::logic_error).
  ceres::Problem& problem();
  /// The parameter block [θᵢ; θ̇ᵢ] of support state i (0 ≤ i < support_states, after Build).
  double* state_block(int i) { return states_.at(i).data(); }
  /// The support states as the solver leaves them.
  Trajectory CurrentTrajectory() const;
  /// ½Σ‖r‖² of each factor type ("gp_prior", "start_prior", "goal_prior", "state_prior",
  /// "manipulability", "joint_limits", "velocity_limits", "end_effector", "obstacles") at the
  /// current states.
  std::map<std::string, double> FactorCosts();
  int num_parameters() const;
  int num_residual_blocks() const;
  /// Residual blocks of one factor type (a name FactorCosts uses; 0 for one not added).
  int num_residual_blocks(const std::string& group) const;

 private:
  /// The kinematics-cache slots of the support states and of each interval's interpolated ones.
  struct EvaluationSlots {
    std::vector<int> support;
    std::vector<std::vector<int>> interval;
  };
  struct PointCosts;  // problem_builder.cc

  void Add(const std::string& group, ceres::CostFunction* cost, int first_state,
           bool two_states = false);
  // Build's phases, in the order the residual blocks are added.
  void AddStates(const Trajectory& initial);
  void AddGpPriors();
  void AddBoundaryPriors();
  void BoundSupportStates();
  void AddStatePriors(const Trajectory& initial);
  EvaluationSlots ReserveSlots();
  void AddTipTargets(const EvaluationSlots& slots);
  PointCosts MakePointCosts() const;
  bool FixedPosition(int i) const;
  void AddSupportFactors(const EvaluationSlots& slots, const PointCosts& costs);
  void AddIntervalFactors(const EvaluationSlots& slots, const PointCosts& costs);

  ProblemSpec spec_;  // a copy: the builder may outlive the spec it was given
  std::shared_ptr<const RobotModel> robot_;
  double m_max_;
  std::shared_ptr<const CollisionScene> scene_;
  std::vector<double> times_;
  std::vector<std::vector<double>> states_;
  std::shared_ptr<KinematicsCache> cache_;
  std::unique_ptr<ceres::Problem> problem_;
  std::map<std::string, std::vector<ceres::ResidualBlockId>> groups_;
};

}  // namespace manipopt
