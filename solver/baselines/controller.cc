// The shared controller loop.
#include <manipopt/solver/baselines/controller.h>

#include <algorithm>

namespace manipopt {

ControllerRun RunController(const RobotModel& robot, const Eigen::VectorXd& start,
                            const Eigen::Vector3d& target, const ControllerLoop& loop,
                            const VelocityLaw& law) {
  const int n = robot.num_joints();
  ControllerRun run;
  KinematicsData data(robot);
  Eigen::VectorXd q = start;
  for (int step = 0;; ++step) {
    ComputeForwardKinematics(robot, q, &data);
    const Eigen::Vector3d error = target - data.tip_pose.translation();
    run.positions.push_back(q);
    run.tip_error = error.norm();
    if (run.tip_error < loop.tolerance) {
      run.reached = true;
      break;
    }
    if (step == loop.max_steps) break;
    const Eigen::VectorXd velocity = law(&data, error);
    run.velocities.push_back(velocity);
    q += loop.dt * velocity;
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot.joints()[j];
      if (joint.has_position_limits()) q[j] = std::clamp(q[j], joint.lower, joint.upper);
    }
  }
  run.velocities.push_back(Eigen::VectorXd::Zero(n));
  return run;
}

}  // namespace manipopt
