// The GP optimiser as a planning method: resolve a tip goal by inverse kinematics, initialise
// (solver/gp/initialization.h), build the factor graph (solver/gp/problem_builder.h), solve it
// with Levenberg–Marquardt (stiffen-and-resume where a target or limit is missed, coarse to fine
// on large grids, many starts with the planner's initialisation), and evaluate the optimum.
#pragma once

#include <manipopt/solver/planning_method.h>

namespace manipopt {

class GpMethod final : public PlanningMethod {
 public:
  PlanResult Plan(const MethodContext& context, const Trajectory* warm_start) const override;
};

}  // namespace manipopt
