// PointFactor: the base of every factor that is a function of the state at given times — a
// support state (one parameter block), or one or more interpolated states inside the same
// interval (two blocks). Subclasses write r(θ, θ̇) and its derivatives for one point; the base
// interpolates and chains the Jacobians through the Hermite weights Λ, Ψ (core/gp_prior.h).
// Obstacle factors plug in the same way.
//
// Bundling all interpolated points of an interval into one residual block (instead of one block
// per point) keeps the paper's factor per point — one residual set each — while Ceres sees a few
// large blocks: forming JᵀJ and evaluating blocks has a per-block cost that dominated solves.
#pragma once

#include <vector>

#include <ceres/cost_function.h>

#include <manipopt/core/gp_prior.h>

namespace manipopt {

/// Most residuals a point factor may have per point (an obstacle factor has one per robot
/// body).
constexpr int kMaxResidualsPerPoint = 32;

/// \brief Where a point factor is evaluated.
struct EvaluationPoint {
  /// A support state (one parameter block); its weights are those of τ = 0 (Λ = I, Ψ = 0).
  static EvaluationPoint Support();
  /// τ ∈ (0, Δ) into the interval between two support states Δ apart (two parameter blocks).
  static EvaluationPoint Interpolated(double tau, double dt);

  bool interpolated = false;
  HermiteWeights weights{};
};

class PointFactor : public ceres::CostFunction {
 public:
  /// How the points' residuals reach Ceres.
  enum class Rows {
    kPerPoint,  ///< residuals_per_point rows for each point
    kPooled,    ///< one row for all points, R = (Σ_p r_p²)^½ (residuals_per_point must be 1)
  };

  /// \param[in] residuals_per_point residuals of the factor at one point.
  /// \param[in] points one support point, or interpolated points of a single interval.
  /// \param[in] rows kPooled gives the same cost ½Σ_p r_p² and gradient with one Jacobian row
  /// instead of one per point; its Gauss–Newton curvature is exact while at most one point has
  /// r_p ≠ 0 (for hinges that are mostly inactive, as the limit factors).
  PointFactor(int num_joints, int residuals_per_point, std::vector<EvaluationPoint> points,
              Rows rows = Rows::kPerPoint);

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const final;

  int num_joints() const { return num_joints_; }
  int num_points() const { return static_cast<int>(points_.size()); }
  const EvaluationPoint& point(int p) const { return points_[p]; }

 protected:
  /// \brief Residuals at point p, state (θ, θ̇). d_position and d_velocity (row-major,
  /// residuals_per_point × n) are null when no Jacobian is wanted, and arrive zeroed otherwise.
  /// Return false on failure.
  virtual bool EvaluateState(int p, const double* position, const double* velocity,
                             double* residuals, double* d_position, double* d_velocity) const = 0;

 private:
  int num_joints_;
  int residuals_per_point_;
  std::vector<EvaluationPoint> points_;
  Rows rows_;
};

}  // namespace manipopt
