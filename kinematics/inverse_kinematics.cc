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

// Rotation error weight in the IK step: 1 rad counts as 0.2 m (about an arm's wrist length).
constexpr double kRadianLength = 0.2;

// The error still to close, [position; kRadianLength · rotation vector] in the base frame (the
// rotation part zero for a position target).
Eigen::Matrix<double, 6, 1> Residual(const TipTarget& target, const Eigen::Isometry3d& tip) {
  Eigen::Matrix<double, 6, 1> error = Eigen::Matrix<double, 6, 1>::Zero();
  error.head<3>() = target.position - tip.translation();
  if (!target.orientation) return error;
  const Eigen::Matrix3d goal = target.orientation->toRotationMatrix();
  Eigen::Vector3d turn;
  if (target.free_axis == FreeAxis::kNone) {
    const Eigen::AngleAxisd left(goal * tip.linear().transpose());
    turn = left.angle() * left.axis();
  } else {
    const int k = static_cast<int>(target.free_axis) - 1;
    const Eigen::Vector3d a = tip.linear().col(k), b = goal.col(k);
    const Eigen::Vector3d cross = a.cross(b);
    const double angle = std::atan2(cross.norm(), a.dot(b));
    // Antipodal axes: any perpendicular turns them; take one.
    const Eigen::Vector3d axis =
        cross.norm() > 1e-12 ? Eigen::Vector3d(cross.normalized()) : a.unitOrthogonal();
    turn = angle * axis;
  }
  error.tail<3>() = kRadianLength * turn;
  return error;
}

bool Solved(const TipTarget& target, const Eigen::Isometry3d& tip,
            const PositionIkOptions& options) {
  const TipError e = MeasureTipError(tip, target);
  return e.distance < options.tolerance && e.angle < options.angle_tolerance;
}

// One LM descent from q (changed in place); true if the tip reaches the target.
bool Descend(const RobotModel& robot, const TipTarget& target, const PositionIkOptions& options,
             KinematicsData* data, Eigen::VectorXd* q) {
  const int n = robot.num_joints();
  const int rows = target.orientation ? 6 : 3;
  ComputeForwardKinematics(robot, *q, data);
  Eigen::Matrix<double, 6, 1> error = Residual(target, data->tip_pose);
  double lambda = 1e-2;  // damping λ² added to JJᵀ [m²]
  Eigen::VectorXd trial(n);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> jacobian(6, n);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (Solved(target, data->tip_pose, options)) return true;
    jacobian.topRows<3>() = data->jacobian.topRows<3>();
    jacobian.bottomRows<3>() = kRadianLength * data->jacobian.bottomRows<3>();
    const auto j = jacobian.topRows(rows);
    using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;  // no heap
    const Square damped = j * j.transpose() + lambda * Square::Identity(rows, rows);
    trial = *q + j.transpose() * damped.llt().solve(error.head(rows));
    for (int k = 0; k < n; ++k) {
      trial[k] = std::clamp(trial[k], robot.joints()[k].sampling_lower(),
                            robot.joints()[k].sampling_upper());
    }
    ComputeForwardKinematics(robot, trial, data);
    const Eigen::Matrix<double, 6, 1> trial_error = Residual(target, data->tip_pose);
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
  return Solved(target, data->tip_pose, options);
}

}  // namespace

TipError MeasureTipError(const Eigen::Isometry3d& tip, const TipTarget& target) {
  TipError e;
  e.distance = (tip.translation() - target.position).norm();
  if (target.orientation) {
    const Eigen::Matrix3d goal = target.orientation->toRotationMatrix();
    if (target.free_axis == FreeAxis::kNone) {
      e.angle = Eigen::AngleAxisd(goal.transpose() * tip.linear()).angle();
    } else {
      const int k = static_cast<int>(target.free_axis) - 1;
      e.angle = std::acos(std::clamp(tip.linear().col(k).dot(goal.col(k)), -1.0, 1.0));
    }
  }
  return e;
}

bool RefineTipIk(const RobotModel& robot, const TipTarget& target, const PositionIkOptions& options,
                 Eigen::VectorXd* q) {
  KinematicsData data(robot);
  return Descend(robot, target, options, &data, q);
}

PositionIkResult SolvePositionIk(const RobotModel& robot, const Eigen::Vector3d& target,
                                 const PositionIkOptions& options) {
  TipTarget position_only;
  position_only.position = target;
  return SolveTipIk(robot, position_only, options);
}

PositionIkResult SolveTipIk(const RobotModel& robot, const TipTarget& target,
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

Eigen::VectorXd WoundNearest(const RobotModel& robot, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& reference) {
  constexpr double kTurn = 2.0 * Joint::kPi;
  Eigen::VectorXd near = q;
  for (int j = 0; j < near.size(); ++j) {
    const Joint& joint = robot.joints()[j];
    if (!joint.is_revolute()) continue;
    const double wound = q[j] + std::round((reference[j] - q[j]) / kTurn) * kTurn;
    if (wound >= joint.sampling_lower() && wound <= joint.sampling_upper()) near[j] = wound;
  }
  return near;
}

}  // namespace manipopt
