// Limit hinges.
#include <manipopt/factors/limit_factors.h>

#include <cmath>
#include <stdexcept>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

void EvaluateLimitHinge(const LimitHinge& hinge, const double* x, double* residual, double* d) {
  const int n = static_cast<int>(hinge.lower.size());
  double squared = 0.0;
  for (int j = 0; j < n; ++j) {
    const double lo = hinge.lower[j] + hinge.margin;
    const double hi = hinge.upper[j] - hinge.margin;
    // Signed excess: ∂‖c‖²/∂x_j = 2·excess_j.
    const double excess = x[j] < lo ? x[j] - lo : x[j] > hi ? x[j] - hi : 0.0;
    squared += excess * excess;
    if (d) d[j] = excess;
  }
  const double norm = std::sqrt(squared);
  residual[0] = norm / hinge.sigma;
  if (d) {
    const double scale = norm > 0.0 ? 1.0 / (norm * hinge.sigma) : 0.0;
    for (int j = 0; j < n; ++j) d[j] *= scale;
  }
}

void EvaluateLargestAndRest(const LimitHinge& hinge, const double* x, double* residuals,
                            double* d) {
  const int n = static_cast<int>(hinge.lower.size());
  double excess[kMaxJoints] = {};
  int largest = 0;
  for (int j = 0; j < n; ++j) {
    const double lo = hinge.lower[j] + hinge.margin;
    const double hi = hinge.upper[j] - hinge.margin;
    excess[j] = x[j] < lo ? x[j] - lo : x[j] > hi ? x[j] - hi : 0.0;
    if (std::abs(excess[j]) > std::abs(excess[largest])) largest = j;  // ties: the first joint
  }
  // Magnitudes, so that the rows do not jump where two joints swap places.
  residuals[0] = std::abs(excess[largest]) / hinge.sigma;
  double rest = 0.0;
  for (int j = 0; j < n; ++j) {
    if (j != largest) rest += excess[j] * excess[j];
  }
  rest = std::sqrt(rest);
  residuals[1] = rest / hinge.sigma;
  if (!d) return;
  if (excess[largest] != 0.0) d[largest] = std::copysign(1.0 / hinge.sigma, excess[largest]);
  for (int j = 0; rest > 0.0 && j < n; ++j) {
    if (j != largest) d[n + j] = excess[j] / (rest * hinge.sigma);
  }
}

namespace {

int CheckedSize(const LimitHinge& hinge) {
  if (hinge.lower.size() != hinge.upper.size() || !(hinge.sigma > 0.0) || !(hinge.margin >= 0.0)) {
    throw std::invalid_argument("LimitHinge: sizes must match, sigma > 0, margin >= 0");
  }
  return static_cast<int>(hinge.lower.size());
}

}  // namespace

LimitFactor::LimitFactor(Quantity quantity, const LimitHinge& hinge,
                         std::vector<EvaluationPoint> points)
    : PointFactor(CheckedSize(hinge), quantity == Quantity::kPosition ? 1 : 2, std::move(points),
                  quantity == Quantity::kPosition ? Rows::kPooled : Rows::kPerPoint),
      quantity_(quantity),
      hinge_(hinge) {}

bool LimitFactor::EvaluateState(int, const double* position, const double* velocity,
                                double* residuals, double* d_position, double* d_velocity) const {
  if (quantity_ == Quantity::kPosition) {
    EvaluateLimitHinge(hinge_, position, residuals, d_position);
  } else {
    EvaluateLargestAndRest(hinge_, velocity, residuals, d_velocity);
  }
  return true;
}

AccelerationLimitFactor::AccelerationLimitFactor(const LimitHinge& hinge, double interval)
    : hinge_(hinge), dt_(interval), n_(CheckedSize(hinge)) {
  if (!(interval > 0.0) || !std::isfinite(interval) || n_ > kMaxJoints) {
    throw std::invalid_argument("AccelerationLimitFactor: interval > 0, at most kMaxJoints");
  }
  set_num_residuals(4);
  mutable_parameter_block_sizes()->assign(2, 2 * n_);
}

bool AccelerationLimitFactor::Evaluate(double const* const* parameters, double* residuals,
                                       double** jacobians) const {
  const int n = n_;
  const double* x0 = parameters[0];
  const double* x1 = parameters[1];
  const double inv = 1.0 / dt_, inv2 = inv * inv;
  // θ̈ at both ends of the interval (fixed capacity: nothing allocates per evaluation).
  double start[kMaxJoints], end[kMaxJoints];
  for (int j = 0; j < n; ++j) {
    const double rise = x1[j] - x0[j];
    start[j] = 6.0 * rise * inv2 - (4.0 * x0[n + j] + 2.0 * x1[n + j]) * inv;
    end[j] = -6.0 * rise * inv2 + (2.0 * x0[n + j] + 4.0 * x1[n + j]) * inv;
  }
  const bool want = jacobians && (jacobians[0] || jacobians[1]);
  // Two rows per end (the largest excess, the rest): d_ends[e] is 2 × n, row-major.
  double d_ends[2][2 * kMaxJoints] = {};
  EvaluateLargestAndRest(hinge_, start, &residuals[0], want ? d_ends[0] : nullptr);
  EvaluateLargestAndRest(hinge_, end, &residuals[2], want ? d_ends[1] : nullptr);
  if (!want) {
    return std::isfinite(residuals[0]) && std::isfinite(residuals[1]) &&
           std::isfinite(residuals[2]) && std::isfinite(residuals[3]);
  }
  // ∂θ̈/∂(θᵢ, θ̇ᵢ, θᵢ₊₁, θ̇ᵢ₊₁) per joint, for each end:
  //   start: (−6/Δ², −4/Δ, 6/Δ², −2/Δ);  end: (6/Δ², 2/Δ, −6/Δ², 4/Δ).
  const double d_by[2][2][2] = {{{-6.0 * inv2, -4.0 * inv}, {6.0 * inv2, -2.0 * inv}},
                                {{6.0 * inv2, 2.0 * inv}, {-6.0 * inv2, 4.0 * inv}}};
  for (int b = 0; b < 2; ++b) {
    double* J = jacobians[b];  // 4 × 2n, row-major
    if (!J) continue;
    for (int e = 0; e < 2; ++e) {
      for (int row = 0; row < 2; ++row) {
        double* out = J + (2 * e + row) * 2 * n;
        for (int j = 0; j < n; ++j) {
          const double d = d_ends[e][row * n + j];
          out[j] = d * d_by[e][b][0];
          out[n + j] = d * d_by[e][b][1];
        }
      }
    }
  }
  return std::isfinite(residuals[0]) && std::isfinite(residuals[1]) &&
         std::isfinite(residuals[2]) && std::isfinite(residuals[3]);
}

}  // namespace manipopt
