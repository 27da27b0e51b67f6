// StatePriorFactor: a Gaussian prior on the position and/or velocity of one support state,
// r = (θᵢ − μ)/σ_θ and/or (θ̇ᵢ − μ̇)/σ_θ̇ (start, goal and intermediate priors).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <ceres/cost_function.h>

namespace manipopt {

class StatePriorFactor : public ceres::CostFunction {
 public:
  /// \param[in] mean 2n values [θ; θ̇]. \param[in] sigma 2n standard deviations; components
  /// whose σ is +inf are left free (no residual). At least one must be finite and positive.
  StatePriorFactor(const Eigen::VectorXd& mean, const Eigen::VectorXd& sigma);

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  std::vector<int> components_;
  std::vector<double> mean_;
  std::vector<double> inverse_sigma_;
};

}  // namespace manipopt
