// Limit hinges.
#include "factors/limit_factors.h"

#include <stdexcept>

namespace manipopt {

void EvaluateLimitHinge(const LimitHinge& hinge, const double* x, double* residuals, double* d) {
  const int n = static_cast<int>(hinge.lower.size());
  const double inverse_sigma = 1.0 / hinge.sigma;
  for (int j = 0; j < n; ++j) {
    const double lo = hinge.lower[j] + hinge.margin;
    const double hi = hinge.upper[j] - hinge.margin;
    double r = 0.0, slope = 0.0;
    if (x[j] < lo) {
      r = lo - x[j];
      slope = -1.0;
    } else if (x[j] > hi) {
      r = x[j] - hi;
      slope = 1.0;
    }
    residuals[j] = r * inverse_sigma;
    if (d) d[j * n + j] = slope * inverse_sigma;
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

JointLimitFactor::JointLimitFactor(const LimitHinge& hinge, const EvaluationPoint& point)
    : PointFactor(CheckedSize(hinge), CheckedSize(hinge), point), hinge_(hinge) {}

bool JointLimitFactor::EvaluateState(const double* position, const double*, double* residuals,
                                     double* d_position, double*) const {
  EvaluateLimitHinge(hinge_, position, residuals, d_position);
  return true;
}

VelocityLimitFactor::VelocityLimitFactor(const LimitHinge& hinge, const EvaluationPoint& point)
    : PointFactor(CheckedSize(hinge), CheckedSize(hinge), point), hinge_(hinge) {}

bool VelocityLimitFactor::EvaluateState(const double*, const double* velocity,
                                        double* residuals, double*, double* d_velocity) const {
  EvaluateLimitHinge(hinge_, velocity, residuals, d_velocity);
  return true;
}

}  // namespace manipopt
