// Running a Table I baseline on a scenario (`planner: zhang_qp | chiaverini_dls`): the
// controller drives the tip to the goal (goal.end_effector, or the goal configuration's tip),
// and its run becomes a PlanResult with the same report and outputs as the optimiser's.
#pragma once

#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/planning_method.h>
#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// \brief The controller's steps at output.dt from the start, as the optimised trajectory (and,
/// there being no other, as the initial one too). Requirements: target_reached (tip within
/// requirements.tip_tolerance), velocity_limits, position_limits.
/// `scene`: the spec's MakeCollisionScene when the caller has it (else made when needed).
PlanResult PlanWithBaseline(const ProblemSpec& spec, const RobotModel& robot,
                            const CollisionScene* scene = nullptr);

/// The baselines as a planning method (PlanWithBaseline). A warm start does not apply to a
/// controller: the report's warnings say it was not used.
class BaselineMethod final : public PlanningMethod {
 public:
  PlanResult Plan(const MethodContext& context, const Trajectory* warm_start) const override;
};

}  // namespace manipopt
