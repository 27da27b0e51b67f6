// Chiaverini's damped least squares with numerical filtering.
#include <manipopt/solver/baselines/chiaverini_dls.h>

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include <manipopt/kinematics/kinematics.h>

namespace manipopt {

Eigen::MatrixXd FilteredDampedPseudoInverse(const Eigen::MatrixXd& jacobian,
                                            const DlsOptions& options) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();  // descending
  const int k = static_cast<int>(sigma.size());
  const double beta2 = options.beta * options.beta;
  const double smallest = sigma[k - 1];
  const double ratio = smallest / options.epsilon;
  const double lambda2 = smallest >= options.epsilon
                             ? 0.0
                             : (1.0 - ratio * ratio) * options.lambda_max * options.lambda_max;
  Eigen::VectorXd weights(k);
  for (int i = 0; i < k; ++i) {
    const double damping = beta2 + (i == k - 1 ? lambda2 : 0.0);
    // σ/(σ² + damping), with 0 for an exactly singular, undamped direction.
    const double denominator = sigma[i] * sigma[i] + damping;
    weights[i] = denominator > 0.0 ? sigma[i] / denominator : 0.0;
  }
  return svd.matrixV() * weights.asDiagonal() * svd.matrixU().transpose();
}

ControllerRun RunChiaveriniDls(const RobotModel& robot, const Eigen::VectorXd& start,
                               const Eigen::Vector3d& target, const Eigen::VectorXd& max_velocity,
                               const DlsOptions& options) {
  const int n = robot.num_joints();
  TipTarget position;
  position.position = target;
  return RunController(robot, start, position, options.loop, options.gain,
                       [&](KinematicsData* data, const Eigen::VectorXd& tip_velocity) {
                         const Eigen::MatrixXd jv = data->jacobian.topRows<3>();
                         Eigen::VectorXd velocity =
                             FilteredDampedPseudoInverse(jv, options) * tip_velocity;
                         // Uniform scaling keeps the direction of the joint motion.
                         double scale = 1.0;
                         for (int j = 0; j < n; ++j)
                           scale = std::max(scale, std::abs(velocity[j]) / max_velocity[j]);
                         return Eigen::VectorXd(velocity / scale);
                       });
}

}  // namespace manipopt
