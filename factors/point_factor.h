// PointFactor: the base of every factor that is a function of the state at one time — a support
// state (one parameter block) or an interpolated state between two (two blocks). Subclasses
// write r(θ, θ̇) and its derivatives; the base interpolates and chains the Jacobians through the
// Hermite weights Λ, Ψ (core/gp_prior.h). Obstacle factors plug in the same way.
#pragma once

#include <ceres/cost_function.h>

#include "core/gp_prior.h"

namespace manipopt {

/// \brief Where a point factor is evaluated.
struct EvaluationPoint {
  /// A support state (one parameter block).
  static EvaluationPoint Support() { return EvaluationPoint{}; }
  /// τ ∈ (0, Δ) into the interval between two support states Δ apart (two parameter blocks).
  static EvaluationPoint Interpolated(double tau, double dt);

  bool interpolated = false;
  HermiteWeights weights{};
};

class PointFactor : public ceres::CostFunction {
 public:
  PointFactor(int num_joints, int num_residuals, const EvaluationPoint& point);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const final;

  int num_joints() const { return num_joints_; }
  const EvaluationPoint& point() const { return point_; }

 protected:
  /// \brief Residuals at (θ, θ̇). d_position and d_velocity (row-major, num_residuals × n) are
  /// null when no Jacobian is wanted, and arrive zeroed otherwise. Return false on failure.
  virtual bool EvaluateState(const double* position, const double* velocity, double* residuals,
                             double* d_position, double* d_velocity) const = 0;

 private:
  int num_joints_;
  EvaluationPoint point_;
};

}  // namespace manipopt
