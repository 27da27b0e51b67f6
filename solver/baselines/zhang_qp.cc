// The Zhang et al. QP controller, one active-set QP per step.
#include <manipopt/solver/baselines/zhang_qp.h>

#include <algorithm>
#include <cmath>

#include <manipopt/kinematics/manipulability.h>
#include <manipopt/solver/baselines/active_set_qp.h>

namespace manipopt {

namespace {

// One step of the QP: J_v θ̇ = s·u for the commanded tip velocity u.
VelocityLaw ZhangQpLaw(const RobotModel& robot, const Eigen::VectorXd& max_velocity,
                       const ZhangQpOptions& options) {
  const int n = robot.num_joints();
  // Variables [θ̇; s]: H = diag(I, W), g = [−κ∇m; −W] (½W(1 − s)² up to a constant).
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(n + 1, n + 1);
  H(n, n) = options.elastic_weight;
  return [&robot, max_velocity, options, H, n](KinematicsData* data,
                                               const Eigen::VectorXd& tip_velocity) {
    const int rows = static_cast<int>(tip_velocity.size());  // 3: position, 6: pose
    JointVector gradient;
    ManipulabilityWithGradient(*data, ManipulabilityRows::kAll, &gradient);
    Eigen::VectorXd g(n + 1), lower(n + 1), upper(n + 1);
    g.head(n) = -options.kappa * gradient;
    g[n] = -options.elastic_weight;
    Eigen::MatrixXd A(rows, n + 1);
    A.leftCols(n) = data->jacobian.topRows(rows);
    A.col(n) = -tip_velocity;
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot.joints()[j];
      const double q = data->q[j];
      lower[j] = -max_velocity[j];
      upper[j] = max_velocity[j];
      if (joint.has_position_limits()) {
        lower[j] = std::max(lower[j], options.mu * (joint.lower - q));
        upper[j] = std::min(upper[j], options.mu * (joint.upper - q));
      }
    }
    lower[n] = 0.0;
    upper[n] = 1.0;
    // θ̇ = 0, s = 0 is feasible: θ is within its limits, so ξ⁻ ≤ 0 ≤ ξ⁺.
    const QpResult qp = SolveBoundedQp(H, g, A, Eigen::VectorXd::Zero(rows), lower, upper,
                                       Eigen::VectorXd::Zero(n + 1));
    return Eigen::VectorXd(qp.x.head(n));
  };
}

}  // namespace

ControllerRun RunZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                         const TipTarget& target, const Eigen::VectorXd& max_velocity,
                         const ZhangQpOptions& options, double orientation_tolerance) {
  return RunController(robot, start, target, options.loop, options.beta,
                       ZhangQpLaw(robot, max_velocity, options), orientation_tolerance);
}

ControllerRun RunZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                         const Eigen::Vector3d& target, const Eigen::VectorXd& max_velocity,
                         const ZhangQpOptions& options) {
  TipTarget position;
  position.position = target;
  return RunZhangQp(robot, start, position, max_velocity, options);
}

ControllerRun TrackZhangQp(const RobotModel& robot, const Eigen::VectorXd& start,
                           const TipReference& reference, int steps,
                           const Eigen::VectorXd& max_velocity, const ZhangQpOptions& options) {
  return RunTrackingController(robot, start, reference, steps, options.loop, options.tracking_gain,
                               ZhangQpLaw(robot, max_velocity, options));
}

}  // namespace manipopt
