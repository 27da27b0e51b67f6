// StatePriorFactor: one whitened residual per constrained component.
#include <manipopt/factors/state_prior_factor.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace manipopt {

StatePriorFactor::StatePriorFactor(const Eigen::VectorXd& mean, const Eigen::VectorXd& sigma) {
  if (mean.size() != sigma.size() || mean.size() % 2 != 0) {
    throw std::invalid_argument("StatePriorFactor: mean and sigma must both have 2n values");
  }
  for (int i = 0; i < mean.size(); ++i) {
    if (std::isinf(sigma[i])) continue;
    if (!(sigma[i] > 0.0)) throw std::invalid_argument("StatePriorFactor: sigma must be > 0");
    components_.push_back(i);
    mean_.push_back(mean[i]);
    inverse_sigma_.push_back(1.0 / sigma[i]);
  }
  if (components_.empty()) throw std::invalid_argument("StatePriorFactor: nothing constrained");
  set_num_residuals(static_cast<int>(components_.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(mean.size()));
}

bool StatePriorFactor::Evaluate(double const* const* parameters, double* residuals,
                                double** jacobians) const {
  const int m = num_residuals();
  const int size = parameter_block_sizes()[0];
  for (int r = 0; r < m; ++r) {
    residuals[r] = (parameters[0][components_[r]] - mean_[r]) * inverse_sigma_[r];
  }
  if (jacobians && jacobians[0]) {
    std::fill(jacobians[0], jacobians[0] + m * size, 0.0);
    for (int r = 0; r < m; ++r) jacobians[0][r * size + components_[r]] = inverse_sigma_[r];
  }
  return true;
}

}  // namespace manipopt
