// PointFactor: interpolation of the state and the chain rule through Λ and Ψ.
#include "factors/point_factor.h"

#include <array>
#include <cstring>
#include <stdexcept>

#include "kinematics/robot_model.h"

namespace manipopt {
namespace {

// Largest residual count of a point factor times n: joint-limit factors have n residuals.
constexpr int kMaxBlock = kMaxJoints * kMaxJoints;

}  // namespace

EvaluationPoint EvaluationPoint::Interpolated(double tau, double dt) {
  EvaluationPoint p;
  p.interpolated = true;
  p.weights = ComputeHermiteWeights(tau, dt);
  return p;
}

PointFactor::PointFactor(int num_joints, int num_residuals, const EvaluationPoint& point)
    : num_joints_(num_joints), point_(point) {
  if (num_residuals > kMaxJoints || num_joints > kMaxJoints) {
    throw std::invalid_argument("PointFactor: at most kMaxJoints residuals and joints");
  }
  set_num_residuals(num_residuals);
  mutable_parameter_block_sizes()->push_back(2 * num_joints);
  if (point.interpolated) mutable_parameter_block_sizes()->push_back(2 * num_joints);
}

bool PointFactor::Evaluate(double const* const* parameters, double* residuals,
                           double** jacobians) const {
  const int n = num_joints_;
  const int m = num_residuals();
  std::array<double, kMaxJoints> position, velocity;
  const double* q0 = parameters[0];
  if (point_.interpolated) {
    const Eigen::Matrix2d& l = point_.weights.lambda;
    const Eigen::Matrix2d& p = point_.weights.psi;
    const double* q1 = parameters[1];
    for (int j = 0; j < n; ++j) {
      position[j] = l(0, 0) * q0[j] + l(0, 1) * q0[n + j] + p(0, 0) * q1[j] + p(0, 1) * q1[n + j];
      velocity[j] = l(1, 0) * q0[j] + l(1, 1) * q0[n + j] + p(1, 0) * q1[j] + p(1, 1) * q1[n + j];
    }
  } else {
    std::memcpy(position.data(), q0, n * sizeof(double));
    std::memcpy(velocity.data(), q0 + n, n * sizeof(double));
  }

  const bool want_jacobians = jacobians && (jacobians[0] || (point_.interpolated && jacobians[1]));
  if (!want_jacobians) {
    return EvaluateState(position.data(), velocity.data(), residuals, nullptr, nullptr);
  }
  std::array<double, kMaxBlock> d_position{}, d_velocity{};
  if (!EvaluateState(position.data(), velocity.data(), residuals, d_position.data(),
                     d_velocity.data())) {
    return false;
  }
  // ∂r/∂[θ_b; θ̇_b] = ∂r/∂θ · (weights of θ on block b) + ∂r/∂θ̇ · (weights of θ̇ on block b).
  const int blocks = point_.interpolated ? 2 : 1;
  for (int b = 0; b < blocks; ++b) {
    double* jacobian = jacobians[b];
    if (!jacobian) continue;
    Eigen::Matrix2d w = Eigen::Matrix2d::Identity();
    if (point_.interpolated) w = b == 0 ? point_.weights.lambda : point_.weights.psi;
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < n; ++j) {
        const double dp = d_position[r * n + j], dv = d_velocity[r * n + j];
        jacobian[r * 2 * n + j] = dp * w(0, 0) + dv * w(1, 0);
        jacobian[r * 2 * n + n + j] = dp * w(0, 1) + dv * w(1, 1);
      }
    }
  }
  return true;
}

}  // namespace manipopt
