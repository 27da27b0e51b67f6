// The shared controller loops: reaching a target, tracking a path.
#include <manipopt/solver/baselines/controller.h>

#include <algorithm>

#include <Eigen/Geometry>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

// θ ← θ + T·θ̇, clamped to the joint limits.
void Step(const RobotModel& robot, double dt, const Eigen::VectorXd& velocity, Eigen::VectorXd* q) {
  *q += dt * velocity;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& joint = robot.joints()[j];
    if (joint.has_position_limits()) (*q)[j] = std::clamp((*q)[j], joint.lower, joint.upper);
  }
}

}  // namespace

ControllerRun RunController(const RobotModel& robot, const Eigen::VectorXd& start,
                            const TipTarget& target, const ControllerLoop& loop, double gain,
                            const VelocityLaw& law, double orientation_tolerance) {
  if (target.free_axis != FreeAxis::kNone) {
    throw Error(
        "the baseline controllers servo a full pose or a position; a free axis needs "
        "planner: gp_manipulability",
        "", "planner");
  }
  const int n = robot.num_joints();
  ControllerRun run;
  KinematicsData data(robot);
  Eigen::VectorXd q = start;
  Eigen::VectorXd command(target.orientation ? 6 : 3);
  for (int step = 0;; ++step) {
    ComputeForwardKinematics(robot, q, &data);
    const Eigen::Vector3d error = target.position - data.tip_pose.translation();
    run.positions.push_back(q);
    run.tip_error = error.norm();
    command.head<3>() = gain * error;
    double angle = 0.0;
    if (target.orientation) {
      const Eigen::AngleAxisd turn(*target.orientation *
                                   Eigen::Quaterniond(data.tip_pose.linear()).conjugate());
      angle = turn.angle();
      command.tail<3>() = gain * turn.angle() * turn.axis();
    }
    if (run.tip_error < loop.tolerance && angle < orientation_tolerance) {
      run.reached = true;
      break;
    }
    if (step == loop.max_steps) break;
    const Eigen::VectorXd velocity = law(&data, command);
    run.velocities.push_back(velocity);
    Step(robot, loop.dt, velocity, &q);
  }
  run.velocities.push_back(Eigen::VectorXd::Zero(n));
  return run;
}

ControllerRun RunTrackingController(const RobotModel& robot, const Eigen::VectorXd& start,
                                    const TipReference& reference, int steps,
                                    const ControllerLoop& loop, double gain,
                                    const VelocityLaw& law) {
  const int n = robot.num_joints();
  ControllerRun run;
  run.reached = true;
  KinematicsData data(robot);
  Eigen::VectorXd q = start;
  Eigen::Vector3d wanted, feedforward;
  for (int step = 0;; ++step) {
    reference(step * loop.dt, &wanted, &feedforward);
    ComputeForwardKinematics(robot, q, &data);
    const Eigen::Vector3d error = wanted - data.tip_pose.translation();
    run.positions.push_back(q);
    run.tip_error = std::max(run.tip_error, error.norm());
    if (step == steps) break;
    const Eigen::VectorXd velocity = law(&data, Eigen::VectorXd(feedforward + gain * error));
    run.velocities.push_back(velocity);
    Step(robot, loop.dt, velocity, &q);
  }
  run.velocities.push_back(Eigen::VectorXd::Zero(n));
  return run;
}

}  // namespace manipopt
