// The Planner: validates once, makes the collision scene once, and plans through the method the
// spec names (solver/planning_method.h).
#include <manipopt/solver/planner.h>

#include <string>
#include <utility>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/solver/gp_method.h>
#include <manipopt/solver/run_baseline.h>

namespace manipopt {
namespace {

std::shared_ptr<const PlanningMethod> MethodFor(MethodSpec::Kind kind) {
  if (kind == MethodSpec::Kind::kGpManipulability) return std::make_shared<const GpMethod>();
  return std::make_shared<const BaselineMethod>();
}

}  // namespace

Planner::Planner(ProblemSpec spec, std::shared_ptr<const RobotModel> robot,
                 std::shared_ptr<const RobotGeometry> geometry)
    : spec_(std::move(spec)), robot_(std::move(robot)), geometry_(std::move(geometry)) {
  if (!robot_) throw Error("the planner needs a robot model, got a null pointer", "", "robot");
  if (!geometry_) geometry_ = std::make_shared<const RobotGeometry>(RobotGeometry::None(*robot_));
  spec_.initialization.kind = spec_.InitializationKind();
  spec_.ValidateRanges(*robot_);
  spec_.ValidateGeometry(*robot_, *geometry_);
  if (spec_.CollisionActive()) {
    scene_ = std::make_shared<const CollisionScene>(MakeCollisionScene(spec_, *robot_, *geometry_));
  }
  spec_.ValidateFeasibility(*robot_, *geometry_, scene_.get());
  method_ = MethodFor(spec_.planner.kind);
}

PlanResult Planner::Plan() const {
  return method_->Plan({spec_, robot_, scene_, figures_}, nullptr);
}

PlanResult Planner::Plan(const Trajectory& initial) const {
  const int n = robot_->num_joints();
  bool usable = initial.num_support_states() >= 2 && initial.num_joints() == n &&
                initial.end_time() > initial.start_time();
  for (int i = 0; usable && i < initial.num_support_states(); ++i) {
    usable = initial.positions()[i].allFinite() && initial.velocities()[i].allFinite();
  }
  if (!usable) {
    throw Error("a warm start needs at least two finite states of " + std::to_string(n) +
                    " joints over a positive time span",
                "", "initial");
  }
  return method_->Plan({spec_, robot_, scene_, figures_}, &initial);
}

}  // namespace manipopt
