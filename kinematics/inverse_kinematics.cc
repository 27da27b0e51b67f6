// Multi-start damped least squares for a tip position.
#include <manipopt/kinematics/inverse_kinematics.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Cholesky>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/kinematics.h>

namespace manipopt {
namespace {

// One LM descent from q (changed in place); true if the tip reaches the target.
bool Descend(const RobotModel& robot, const Eigen::Vector3d& target,
             const PositionIkOptions& options, KinematicsData* data, Eigen::VectorXd* q) {
  const int n = robot.num_joints();
  ComputeForwardKinematics(robot, *q, data);
  Eigen::Vector3d error = target - data->tip_pose.translation();
  double lambda = 1e-2;  // damping λ² added to JJᵀ [m²]
  Eigen::VectorXd trial(n);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (error.norm() < options.tolerance) return true;
    const auto jv = data->jacobian.topRows<3>();
    const Eigen::Matrix3d damped = jv * jv.transpose() + lambda * Eigen::Matrix3d::Identity();
    trial = *q + jv.transpose() * damped.llt().solve(error);
    for (int j = 0; j < n; ++j) {
      trial[j] = std::clamp(trial[j], robot.joints()[j].sampling_lower(),
                            robot.joints()[j].sampling_upper());
    }
    ComputeForwardKinematics(robot, trial, data);
    const Eigen::Vector3d trial_error = target - data->tip_pose.translation();
    if (trial_error.norm() < error.norm()) {
      *q = trial;
      error = trial_error;
      lambda = std::max(lambda * 0.3, 1e-9);
    } else {
      ComputeForwardKinematics(robot, *q, data);  // back to q's kinematics
      lambda *= 10.0;
      if (lambda > 1e6) break;  // stuck at a limit or a local minimum
    }
  }
  return error.norm() < options.tolerance;
}

}  // namespace

PositionIkResult SolvePositionIk(const RobotModel& robot, const Eigen::Vector3d& target,
                                 const PositionIkOptions& options) {
  PositionIkResult result;
  const int n = robot.num_joints();
  std::mt19937 rng(options.seed);
  KinematicsData data(robot);
  Eigen::VectorXd q(n);
  while (result.attempts < options.attempts &&
         static_cast<int>(result.solutions.size()) < options.solutions) {
    ++result.attempts;
    for (int j = 0; j < n; ++j) {
      UniformReal u(robot.joints()[j].sampling_lower(), robot.joints()[j].sampling_upper());
      q[j] = u(rng);
    }
    if (!Descend(robot, target, options, &data, &q)) continue;
    const bool distinct = std::none_of(
        result.solutions.begin(), result.solutions.end(),
        [&](const Eigen::VectorXd& s) { return (s - q).norm() < options.min_separation; });
    if (distinct) result.solutions.push_back(q);
  }
  return result;
}

}  // namespace manipopt
