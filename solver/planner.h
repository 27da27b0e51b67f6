// Planner: initialise, build, solve, and report — the library entry point a user embeds, and
// what `manipopt solve` runs. It plans through the method the spec names (planner.kind): the GP
// optimiser (solver/gp_method.h) or a Table I baseline (solver/run_baseline.h), both behind one
// interface (solver/planning_method.h).
#pragma once

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/report.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

struct CollisionScene;
class PlanningMethod;

class Planner {
 public:
  /// \param[in] spec a spec that passed spec.Validate(*robot, *geometry) (the constructor checks
  /// again).
  /// \param[in] geometry the robot's collision geometry, read with GeometryOptionsFor(spec)
  /// (LoadSharedGeometry or RobotGeometry::FromUrdfFile); null: none, for a spec that checks no
  /// collision or gives its own collision.bodies (with collision on and neither, Validate
  /// refuses it). Throws manipopt::Error for a null robot or a spec that fails Validate. The
  /// collision scene (robot bodies and obstacles) is made here, once, and shared by every plan.
  Planner(ProblemSpec spec, std::shared_ptr<const RobotModel> robot,
          std::shared_ptr<const RobotGeometry> geometry = nullptr);

  PlanResult Plan() const;

  /// \brief Plans from `initial` instead of the configured initialisation: a warm start, e.g. the
  /// previous plan when replanning after the goal or an obstacle moved. `initial` is stretched
  /// over the spec's duration and resampled on its support grid; held start and goal states
  /// take the spec's values; with goal.end_effector its last configuration is the goal
  /// configuration (no inverse kinematics). Throws manipopt::Error (key "initial") if it has the
  /// wrong joint count, fewer than two states, no time span or a non-finite value.
  PlanResult Plan(const Trajectory& initial) const;

  /// \brief Off: plans compute no dense figures (the report's manipulability, σ_min and
  /// tip-speed statistics stay zero and PlanResult's samples hold their times only), for loops
  /// that need only the trajectory, such as replanning. Requirements are checked all the same.
  /// On by default; the writers (solver/io) need it on.
  void set_figures(bool on) { figures_ = on; }

  const ProblemSpec& spec() const { return spec_; }
  const RobotModel& robot() const { return *robot_; }
  const RobotGeometry& geometry() const { return *geometry_; }

 private:
  ProblemSpec spec_;
  std::shared_ptr<const RobotModel> robot_;
  std::shared_ptr<const RobotGeometry> geometry_;  ///< never null (RobotGeometry::None)
  std::shared_ptr<const CollisionScene> scene_;    ///< null when collision is not active
  std::shared_ptr<const PlanningMethod> method_;   ///< chosen by planner.kind
  bool figures_ = true;                            ///< set_figures
};

}  // namespace manipopt
