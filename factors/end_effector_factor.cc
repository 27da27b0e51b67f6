// EndEffectorPositionFactor.
#include <manipopt/factors/end_effector_factor.h>

#include <cmath>
#include <stdexcept>

namespace manipopt {

EndEffectorPositionFactor::EndEffectorPositionFactor(std::shared_ptr<KinematicsCache> cache,
                                                     int slot, const EvaluationPoint& point,
                                                     const Eigen::Vector3d& goal, double sigma)
    : KinematicPointFactor("EndEffectorPositionFactor", std::move(cache), {slot}, 3, {point}),
      goal_(goal),
      inverse_sigma_(1.0 / sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma) || !goal.allFinite()) {
    throw std::invalid_argument("EndEffectorPositionFactor: sigma > 0 and a finite goal");
  }
}

bool EndEffectorPositionFactor::EvaluateState(int, const double* position, const double*,
                                              double* residuals, double* d_position,
                                              double*) const {
  const KinematicsData& data = Kinematics(0, position);
  const Eigen::Vector3d r = (data.tip_pose.translation() - goal_) * inverse_sigma_;
  for (int i = 0; i < 3; ++i) residuals[i] = r[i];
  if (d_position) {
    const int n = num_joints();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < n; ++j) d_position[i * n + j] = data.jacobian(i, j) * inverse_sigma_;
    }
  }
  return true;
}

namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

Eigen::Vector3d RotationError(const Eigen::Matrix3d& rotation, const Eigen::Matrix3d& goal,
                              Eigen::Matrix3d* d_body) {
  // Eigen's AngleAxis takes the axis from the symmetric part near π, where the skew part
  // vanishes, so the log stays accurate up to a rotation of π.
  const Eigen::AngleAxisd error(goal.transpose() * rotation);
  const double angle = error.angle();
  const Eigen::Vector3d phi = angle * error.axis();
  if (d_body) {
    // J_r⁻¹(φ) = I + ½[φ]× + (1/θ² − cot(θ/2)/(2θ))[φ]×²; the coefficient → 1/12 as θ → 0 and
    // is 1/π² at θ = π (cot(π/2) = 0).
    const double coefficient =
        angle < 1e-4
            ? 1.0 / 12.0 + angle * angle / 720.0
            : 1.0 / (angle * angle) - std::cos(angle / 2) / (2.0 * angle * std::sin(angle / 2));
    const Eigen::Matrix3d hat = Hat(phi);
    *d_body = Eigen::Matrix3d::Identity() + 0.5 * hat + coefficient * hat * hat;
  }
  return phi;
}

EndEffectorPoseFactor::EndEffectorPoseFactor(std::shared_ptr<KinematicsCache> cache, int slot,
                                             const EvaluationPoint& point,
                                             const Eigen::Vector3d& position,
                                             const Eigen::Quaterniond& orientation,
                                             FreeAxis free_axis, double position_sigma,
                                             double orientation_sigma)
    : KinematicPointFactor("EndEffectorPoseFactor", std::move(cache), {slot}, 6, {point}),
      goal_position_(position),
      goal_rotation_(orientation.normalized().toRotationMatrix()),
      free_axis_(free_axis),
      inverse_position_sigma_(1.0 / position_sigma),
      inverse_orientation_sigma_(1.0 / orientation_sigma) {
  const bool finite_sigmas = std::isfinite(position_sigma) && std::isfinite(orientation_sigma);
  if (!(position_sigma > 0.0) || !(orientation_sigma > 0.0) || !finite_sigmas ||
      !position.allFinite() || !orientation.coeffs().allFinite() || !(orientation.norm() > 1e-9)) {
    throw std::invalid_argument(
        "EndEffectorPoseFactor: sigmas > 0, a finite position and a non-zero quaternion");
  }
}

bool EndEffectorPoseFactor::EvaluateState(int, const double* position, const double*,
                                          double* residuals, double* d_position, double*) const {
  const KinematicsData& data = Kinematics(0, position);
  const Eigen::Matrix3d rotation = data.tip_pose.linear();
  const Eigen::Vector3d r_position =
      (data.tip_pose.translation() - goal_position_) * inverse_position_sigma_;
  Eigen::Vector3d r_rotation;
  // ∂(rotation residual)/∂ω (ω the tip's angular velocity in the base frame), before 1/σ_r.
  Eigen::Matrix3d by_omega;
  if (free_axis_ == FreeAxis::kNone) {
    Eigen::Matrix3d inverse_right_jacobian;
    r_rotation =
        RotationError(rotation, goal_rotation_, d_position ? &inverse_right_jacobian : nullptr);
    if (d_position) by_omega = inverse_right_jacobian * rotation.transpose();
  } else {
    const int k = free_axis_ == FreeAxis::kX ? 0 : free_axis_ == FreeAxis::kY ? 1 : 2;
    const Eigen::Vector3d axis = rotation.col(k);
    r_rotation = axis - goal_rotation_.col(k);
    if (d_position) by_omega = -Hat(axis);  // d(R a)/dt = ω × R a
  }
  r_rotation *= inverse_orientation_sigma_;
  for (int i = 0; i < 3; ++i) {
    residuals[i] = r_position[i];
    residuals[3 + i] = r_rotation[i];
  }
  if (d_position) {
    const int n = num_joints();
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d omega = data.jacobian.block<3, 1>(3, j);
      const Eigen::Vector3d d_rotation = by_omega * omega * inverse_orientation_sigma_;
      for (int i = 0; i < 3; ++i) {
        d_position[i * n + j] = data.jacobian(i, j) * inverse_position_sigma_;
        d_position[(3 + i) * n + j] = d_rotation[i];
      }
    }
  }
  return residuals[3] == residuals[3];  // false for a NaN rotation (a non-finite θ)
}

}  // namespace manipopt
