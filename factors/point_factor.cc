// PointFactor: interpolation of the state and the chain rule through Λ and Ψ, point by point.
#include <manipopt/factors/point_factor.h>

#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {
namespace {

// Largest per-point residual count times n.
constexpr int kMaxBlock = kMaxResidualsPerPoint * kMaxJoints;

}  // namespace

EvaluationPoint EvaluationPoint::Support() {
  EvaluationPoint p;
  p.weights = ComputeHermiteWeights(0.0, 1.0);
  return p;
}

EvaluationPoint EvaluationPoint::Interpolated(double tau, double dt) {
  EvaluationPoint p;
  p.interpolated = true;
  p.weights = ComputeHermiteWeights(tau, dt);
  return p;
}

PointFactor::PointFactor(int num_joints, int residuals_per_point,
                         std::vector<EvaluationPoint> points, Rows rows)
    : num_joints_(num_joints),
      residuals_per_point_(residuals_per_point),
      points_(std::move(points)),
      rows_(rows) {
  if (residuals_per_point > kMaxResidualsPerPoint || num_joints > kMaxJoints || points_.empty() ||
      (rows == Rows::kPooled && residuals_per_point != 1)) {
    throw std::invalid_argument(
        "PointFactor: 1+ points, at most kMaxResidualsPerPoint residuals, kMaxJoints joints; "
        "pooled rows need one residual per point");
  }
  const bool interpolated = points_.front().interpolated;
  for (const EvaluationPoint& p : points_) {
    if (p.interpolated != interpolated || (!interpolated && points_.size() > 1)) {
      throw std::invalid_argument("PointFactor: one support point, or interpolated points only");
    }
  }
  set_num_residuals(rows == Rows::kPooled ? 1 : residuals_per_point * num_points());
  mutable_parameter_block_sizes()->push_back(2 * num_joints);
  if (interpolated) mutable_parameter_block_sizes()->push_back(2 * num_joints);
}

bool PointFactor::Evaluate(double const* const* parameters, double* residuals,
                           double** jacobians) const {
  const int n = num_joints_;
  const int m = residuals_per_point_;
  const bool interpolated = points_.front().interpolated;
  const int blocks = interpolated ? 2 : 1;
  const bool want_jacobians = jacobians && (jacobians[0] || (interpolated && jacobians[1]));
  const bool pooled = rows_ == Rows::kPooled;
  const double* x0 = parameters[0];
  const double* x1 = interpolated ? parameters[1] : nullptr;
  std::array<double, kMaxJoints> position, velocity;
  std::array<double, kMaxBlock> d_position, d_velocity;
  // Pooled: Σ_p r_p² and Σ_p r_p·∂r_p/∂x_b, turned into R and ∂R at the end.
  double pooled_squares = 0.0;
  if (pooled && want_jacobians) {
    for (int b = 0; b < blocks; ++b) {
      if (jacobians[b]) std::fill(jacobians[b], jacobians[b] + 2 * n, 0.0);
    }
  }

  for (int p = 0; p < num_points(); ++p) {
    const EvaluationPoint& point = points_[p];
    if (interpolated) {
      const Eigen::Matrix2d& l = point.weights.lambda;
      const Eigen::Matrix2d& s = point.weights.psi;
      for (int j = 0; j < n; ++j) {
        position[j] = l(0, 0) * x0[j] + l(0, 1) * x0[n + j] + s(0, 0) * x1[j] + s(0, 1) * x1[n + j];
        velocity[j] = l(1, 0) * x0[j] + l(1, 1) * x0[n + j] + s(1, 0) * x1[j] + s(1, 1) * x1[n + j];
      }
    } else {
      std::memcpy(position.data(), x0, n * sizeof(double));
      std::memcpy(velocity.data(), x0 + n, n * sizeof(double));
    }
    double point_residual = 0.0;
    double* r = pooled ? &point_residual : residuals + p * m;
    if (!want_jacobians) {
      if (!EvaluateState(p, position.data(), velocity.data(), r, nullptr, nullptr)) return false;
      pooled_squares += point_residual * point_residual;
      continue;
    }
    std::fill(d_position.begin(), d_position.begin() + m * n, 0.0);
    std::fill(d_velocity.begin(), d_velocity.begin() + m * n, 0.0);
    if (!EvaluateState(p, position.data(), velocity.data(), r, d_position.data(),
                       d_velocity.data())) {
      return false;
    }
    pooled_squares += point_residual * point_residual;
    // A pooled point with r_p = 0 adds nothing to Σ_p r_p·∂r_p.
    if (pooled && point_residual == 0.0) continue;
    // ∂r/∂[θ_b; θ̇_b] = ∂r/∂θ · (weights of θ on block b) + ∂r/∂θ̇ · (weights of θ̇ on block b).
    for (int b = 0; b < blocks; ++b) {
      double* jacobian = jacobians[b];
      if (!jacobian) continue;
      Eigen::Matrix2d w = Eigen::Matrix2d::Identity();
      if (interpolated) w = b == 0 ? point.weights.lambda : point.weights.psi;
      if (pooled) w *= point_residual;
      for (int row = 0; row < m; ++row) {
        double* out = pooled ? jacobian : jacobian + (p * m + row) * 2 * n;
        for (int j = 0; j < n; ++j) {
          const double dp = d_position[row * n + j], dv = d_velocity[row * n + j];
          const double dq = dp * w(0, 0) + dv * w(1, 0), dqdot = dp * w(0, 1) + dv * w(1, 1);
          if (pooled) {
            out[j] += dq;
            out[n + j] += dqdot;
          } else {
            out[j] = dq;
            out[n + j] = dqdot;
          }
        }
      }
    }
  }
  if (pooled) {
    // R = (Σ r_p²)^½, ∂R = Σ r_p ∂r_p / R (zero where every point is zero).
    residuals[0] = std::sqrt(pooled_squares);
    if (want_jacobians) {
      const double scale = residuals[0] > 0.0 ? 1.0 / residuals[0] : 0.0;
      for (int b = 0; b < blocks; ++b) {
        if (!jacobians[b]) continue;
        for (int k = 0; k < 2 * n; ++k) jacobians[b][k] *= scale;
      }
    }
  }
  return true;
}

}  // namespace manipopt
