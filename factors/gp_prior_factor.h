// GpPriorFactor: the constant-velocity GP prior between consecutive support states,
// r = W(Φ(Δ)xᵢ − xᵢ₊₁) with WᵀW = Q(Δ)⁻¹. Linear: its Jacobians WΦ and −W are fixed at
// construction.
#pragma once

#include <Eigen/Core>
#include <ceres/cost_function.h>

namespace manipopt {

class GpPriorFactor : public ceres::CostFunction {
 public:
  /// \param[in] dt Δ > 0 between the two states; \param[in] qc n×n SPD power-spectral density.
  GpPriorFactor(double dt, const Eigen::MatrixXd& qc);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor w_phi_;    // ∂r/∂xᵢ
  RowMajor minus_w_;  // ∂r/∂xᵢ₊₁
};

}  // namespace manipopt
