// The one interface the Planner plans through: a method turns a validated problem into a
// PlanResult. The GP optimiser (solver/gp_method.h) and the Table I baselines (solver/
// run_baseline.h) implement it; the Planner (solver/planner.h) picks one by planner.kind. A
// new method implements Plan and is added to the Planner's choice; nothing below includes
// planner.h.
#pragma once

#include <memory>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// What a method plans with: the Planner's validated spec, robot and collision scene.
struct MethodContext {
  const ProblemSpec& spec;
  const std::shared_ptr<const RobotModel>& robot;
  const std::shared_ptr<const CollisionScene>& scene;  ///< null when collision is not active
  bool figures = true;                                 ///< Planner::set_figures
};

class PlanningMethod {
 public:
  virtual ~PlanningMethod() = default;
  /// \brief One plan of context.spec, with its report. `warm_start`: the trajectory to start
  /// from (already checked by the Planner), or null for the spec's initialisation.
  virtual PlanResult Plan(const MethodContext& context, const Trajectory* warm_start) const = 0;
};

}  // namespace manipopt
