// Limit hinges.
#include <manipopt/factors/limit_factors.h>

#include <cmath>
#include <stdexcept>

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
    : PointFactor(CheckedSize(hinge), 1, std::move(points),
                  quantity == Quantity::kPosition ? Rows::kPooled : Rows::kPerPoint),
      quantity_(quantity),
      hinge_(hinge) {}

bool LimitFactor::EvaluateState(int, const double* position, const double* velocity,
                                double* residuals, double* d_position, double* d_velocity) const {
  if (quantity_ == Quantity::kPosition) {
    EvaluateLimitHinge(hinge_, position, residuals, d_position);
  } else {
    EvaluateLimitHinge(hinge_, velocity, residuals, d_velocity);
  }
  return true;
}

}  // namespace manipopt
