// Joint-position and joint-velocity limit hinges (GPMP2 style, with a safety margin μ), on a
// support or interpolated state: per joint, residual ((lo+μ) − x)/σ below lo+μ, (x − (hi−μ))/σ
// above hi−μ, 0 between. Hinge residuals rather than parameter bounds keep LM free of line
// searches and let interpolated states be limited too.
#pragma once

#include <vector>

#include "factors/point_factor.h"

namespace manipopt {

struct LimitHinge {
  std::vector<double> lower;  ///< per joint; -inf for none
  std::vector<double> upper;  ///< per joint; +inf for none
  double margin = 0.0;        ///< μ ≥ 0, moved inside the limits
  double sigma = 1e-2;        ///< σ > 0
};

/// Limits on θ.
class JointLimitFactor : public PointFactor {
 public:
  JointLimitFactor(const LimitHinge& hinge, const EvaluationPoint& point);

 protected:
  bool EvaluateState(const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  LimitHinge hinge_;
};

/// Limits on θ̇ (lower = −v_max, upper = v_max).
class VelocityLimitFactor : public PointFactor {
 public:
  VelocityLimitFactor(const LimitHinge& hinge, const EvaluationPoint& point);

 protected:
  bool EvaluateState(const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  LimitHinge hinge_;
};

/// The hinge itself, shared by both factors: residuals and, if d is not null, ∂r/∂x (diagonal,
/// written into a row-major n×n block).
void EvaluateLimitHinge(const LimitHinge& hinge, const double* x, double* residuals, double* d);

}  // namespace manipopt
