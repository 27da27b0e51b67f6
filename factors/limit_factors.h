// Joint-position and joint-velocity limit hinges (GPMP2 style, with a safety margin μ), on a
// support or interpolated state. Per joint the hinge is c_j = (lo+μ) − x below lo+μ,
// x − (hi−μ) above hi−μ, 0 between.
//
// Joint limits fold a point's joints into ONE residual, r_p = ‖c‖/σ: the cost ½‖c‖²/σ² is
// that of one residual per joint, and the Gauss–Newton curvature too while at most one joint
// of the point is at a limit. They also pool an interval's points into one residual,
// R = (Σ_p r_p²)^½ (PointFactor::Rows::kPooled): exact curvature while at most one hinge of
// the interval is active. Joint limits are rarely reached, and these rows would otherwise make
// up most of the Jacobian (Fig. 3's solve: 2.87 → 2.76 ms, the same iterates).
//
// Speed limits bind over whole stretches of reaching motions, several joints at once: one
// folded row's rank-one curvature models only one of them, and pooling the points too stalled
// LM (a warm replan in tests/solver/planner_test.cc stopped 3 mm off its tip goal). So each
// point has two rows: its largest excess |c_j|/σ, and the other joints folded. The curvature
// is exact while at most two joints of a point are over. On Table I this raised m avg on
// every robot, nearly as much as a row per joint, for a third of their cost on Fig. 3
// (docs/results.md, "Table I").
// Hinge residuals rather than parameter bounds let interpolated states be limited too; the
// support states' positions and speeds are bounded as well (ProblemBuilder, docs/method.md §7).
#pragma once

#include <vector>

#include <ceres/cost_function.h>

#include <manipopt/factors/point_factor.h>

namespace manipopt {

struct LimitHinge {
  std::vector<double> lower;  ///< per joint; -inf for none
  std::vector<double> upper;  ///< per joint; +inf for none
  double margin = 0.0;        ///< μ ≥ 0, moved inside the limits
  double sigma = 1e-2;        ///< σ > 0
};

/// A limit hinge on θ (joint limits) or on θ̇ (speed limits: lower = −v_max, upper = v_max).
class LimitFactor : public PointFactor {
 public:
  enum class Quantity { kPosition, kVelocity };

  LimitFactor(Quantity quantity, const LimitHinge& hinge, std::vector<EvaluationPoint> points);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  Quantity quantity_;
  LimitHinge hinge_;
};

/// \brief Acceleration limits on one interval [tᵢ, tᵢ₊₁] of length Δ (lower = −a_max, upper =
/// a_max). The GP mean between two support states is the cubic Hermite curve, so θ̈ is linear
/// in time on the interval and its extremes are its two ends:
///   θ̈(tᵢ⁺)   =  6(θᵢ₊₁ − θᵢ)/Δ² − (4θ̇ᵢ + 2θ̇ᵢ₊₁)/Δ,
///   θ̈(tᵢ₊₁⁻) = −6(θᵢ₊₁ − θᵢ)/Δ² + (2θ̇ᵢ + 4θ̇ᵢ₊₁)/Δ.
/// Four residuals, two at each end as for speeds (EvaluateLargestAndRest): bounding them
/// bounds θ̈ on the whole interval, which is why no interpolated state needs an acceleration
/// hinge. The blocks are the two support states [θ; θ̇] (2n values each). One folded row per
/// end, ‖c‖/σ, had given `ur10_acceleration_limits` m avg 0.2917 against 0.3152 now.
class AccelerationLimitFactor : public ceres::CostFunction {
 public:
  AccelerationLimitFactor(const LimitHinge& hinge, double interval);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  LimitHinge hinge_;
  double dt_;
  int n_;
};

/// Which quantity a PeakLimitFactor bounds.
enum class PeakOf { kPosition, kSpeed };

/// \brief Position (or speed) limits between two support states, at the exact peaks of the
/// continuous trajectory. On [tᵢ, tᵢ₊₁] each joint's θ(τ) is a cubic: its interior stationary
/// points are the roots in (0, Δ) of the quadratic θ̇(τ) = 0, and θ̇'s one extreme is where the
/// linear θ̈ vanishes. Per joint the excess is how far the highest peak rises above
/// max(hi − μ, end values) (or the lowest dips below min(lo + μ, end values)), so it is zero,
/// not a jump, as a peak leaves the interval through an end, and the ends are the support
/// hinges' (the larger of the two excesses if a joint has both). Hinges at evaluation points
/// alone let the curve peak between them: a crossing by a few mrad (or a few 0.01 rad/s) that
/// stiffening them could not move. At the peak the quantity's own time derivative is zero, so
/// its derivative with respect to the states is the Hermite weights of θ (or θ̇) at τ*, less the
/// end's unit row where an end is the reference. Two residuals, the largest excess and the rest
/// (EvaluateLargestAndRest); blocks: the two support states [θ; θ̇] (2n values each).
class PeakLimitFactor : public ceres::CostFunction {
 public:
  PeakLimitFactor(const LimitHinge& hinge, double interval, PeakOf quantity);
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  LimitHinge hinge_;
  double dt_;
  PeakOf quantity_;
  int n_;
};

/// The hinge itself: the residual ‖c(x)‖/σ and, if d is not null,
/// its gradient ∂r/∂x (n values; zero where no hinge is active).
void EvaluateLimitHinge(const LimitHinge& hinge, const double* x, double* residual, double* d);

/// The hinges of one point (speeds) or one interval end (accelerations), n ≤ kMaxJoints, in two
/// residuals: the largest |c_j|/σ, and the root of the other joints' squares over σ. If d is
/// not null, their Jacobian (2 × n, row-major), written only where a hinge is active: d must
/// arrive zeroed.
void EvaluateLargestAndRest(const LimitHinge& hinge, const double* x, double* residuals, double* d);

/// The same two residuals from signed excesses already computed (n ≤ kMaxJoints values).
void FoldLargestAndRest(const double* excess, int n, double sigma, double* residuals, double* d);

}  // namespace manipopt
