// The end-effector factors: position, pose and path, one residual written by TipResidual.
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
  return TipResidual(Kinematics(0, position), goal_, nullptr, FreeAxis::kNone, inverse_sigma_, 1.0,
                     num_joints(), residuals, d_position);
}

namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

}  // namespace

bool TipResidual(const KinematicsData& data, const Eigen::Vector3d& goal_position,
                 const Eigen::Matrix3d* goal_rotation, FreeAxis free_axis,
                 double inverse_position_sigma, double inverse_orientation_sigma, int n,
                 double* residuals, double* d_position) {
  const Eigen::Vector3d r_position =
      (data.tip_pose.translation() - goal_position) * inverse_position_sigma;
  for (int i = 0; i < 3; ++i) residuals[i] = r_position[i];
  if (d_position) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < n; ++j)
        d_position[i * n + j] = data.jacobian(i, j) * inverse_position_sigma;
    }
  }
  if (!goal_rotation) return true;
  const Eigen::Matrix3d rotation = data.tip_pose.linear();
  Eigen::Vector3d r_rotation;
  // ∂(rotation residual)/∂ω (ω the tip's angular velocity in the base frame), before 1/σ_r.
  Eigen::Matrix3d by_omega;
  if (free_axis == FreeAxis::kNone) {
    Eigen::Matrix3d inverse_right_jacobian;
    r_rotation =
        RotationError(rotation, *goal_rotation, d_position ? &inverse_right_jacobian : nullptr);
    if (d_position) by_omega = inverse_right_jacobian * rotation.transpose();
  } else {
    const int k = free_axis == FreeAxis::kX ? 0 : free_axis == FreeAxis::kY ? 1 : 2;
    const Eigen::Vector3d axis = rotation.col(k);
    r_rotation = axis - goal_rotation->col(k);
    if (d_position) by_omega = -Hat(axis);  // d(R a)/dt = ω × R a
  }
  r_rotation *= inverse_orientation_sigma;
  for (int i = 0; i < 3; ++i) residuals[3 + i] = r_rotation[i];
  if (d_position) {
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d omega = data.jacobian.block<3, 1>(3, j);
      const Eigen::Vector3d d_rotation = by_omega * omega * inverse_orientation_sigma;
      for (int i = 0; i < 3; ++i) d_position[(3 + i) * n + j] = d_rotation[i];
    }
  }
  return residuals[3] == residuals[3];  // false for a NaN rotation (a non-finite θ)
}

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
  return TipResidual(Kinematics(0, position), goal_position_, &goal_rotation_, free_axis_,
                     inverse_position_sigma_, inverse_orientation_sigma_, num_joints(), residuals,
                     d_position);
}

TipPathFactor::TipPathFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                             std::vector<EvaluationPoint> points,
                             const std::vector<TipTarget>& targets, double position_sigma,
                             double orientation_sigma)
    : KinematicPointFactor("TipPathFactor", std::move(cache), std::move(slots),
                           !targets.empty() && targets.front().orientation ? 6 : 3,
                           std::move(points)),
      inverse_position_sigma_(1.0 / position_sigma),
      inverse_orientation_sigma_(1.0 / orientation_sigma) {
  const bool finite_sigmas = std::isfinite(position_sigma) && std::isfinite(orientation_sigma);
  if (!(position_sigma > 0.0) || !(orientation_sigma > 0.0) || !finite_sigmas ||
      static_cast<int>(targets.size()) != num_points()) {
    throw std::invalid_argument("TipPathFactor: sigmas > 0 and one target per point");
  }
  const bool oriented = targets.front().orientation.has_value();
  for (const TipTarget& target : targets) {
    if (target.orientation.has_value() != oriented || !target.position.allFinite() ||
        (oriented && !(target.orientation->norm() > 1e-9))) {
      throw std::invalid_argument(
          "TipPathFactor: finite targets, all with an orientation or all without");
    }
    positions_.push_back(target.position);
    rotations_.push_back(oriented ? target.orientation->normalized().toRotationMatrix()
                                  : Eigen::Matrix3d::Identity());
    free_axes_.push_back(target.free_axis);
  }
  oriented_ = oriented;
}

bool TipPathFactor::EvaluateState(int p, const double* position, const double*, double* residuals,
                                  double* d_position, double*) const {
  return TipResidual(Kinematics(p, position), positions_[p], oriented_ ? &rotations_[p] : nullptr,
                     free_axes_[p], inverse_position_sigma_, inverse_orientation_sigma_,
                     num_joints(), residuals, d_position);
}

}  // namespace manipopt
