// ManipulabilityFactor: index and gradient from the shared kinematics of its point.
#include <manipopt/factors/manipulability_factor.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace manipopt {

ManipulabilityFactor::ManipulabilityFactor(std::shared_ptr<KinematicsCache> cache, int slot,
                                           const EvaluationPoint& point,
                                           const ManipulabilityCost& cost)
    : ManipulabilityFactor(std::move(cache), std::vector<int>{slot},
                           std::vector<EvaluationPoint>{point}, cost) {}

ManipulabilityFactor::ManipulabilityFactor(std::shared_ptr<KinematicsCache> cache,
                                           std::vector<int> slots,
                                           std::vector<EvaluationPoint> points,
                                           const ManipulabilityCost& cost)
    : KinematicPointFactor("ManipulabilityFactor", std::move(cache), std::move(slots), 1,
                           std::move(points)),
      cost_(cost),
      inverse_sqrt_covariance_(1.0 / std::sqrt(cost.covariance)) {
  const auto positive = [](double x) { return x > 0.0 && std::isfinite(x); };
  if (!positive(cost.covariance) || !positive(cost.m_max) || !positive(cost.c)) {
    throw std::invalid_argument("ManipulabilityFactor: covariance, m_max and c must be > 0");
  }
}

double ManipulabilityFactor::LogCost(double m, const ManipulabilityCost& cost) {
  return std::log((cost.m_max + cost.c) / (m + cost.c));
}

bool ManipulabilityFactor::EvaluateState(int p, const double* position, const double*,
                                         double* residuals, double* d_position, double*) const {
  const int n = num_joints();
  bool current = false;
  ManipulabilityMemo& memo = MemoAt(p, position, &current);
  if (!current) {
    memo.m = ManipulabilityWithGradient(Kinematics(p, position), cost_.rows, &memo.gradient);
  }
  residuals[0] = LogCost(memo.m, cost_) * inverse_sqrt_covariance_;
  if (d_position) {
    const double scale = -inverse_sqrt_covariance_ / (memo.m + cost_.c);
    for (int j = 0; j < n; ++j) d_position[j] = scale * memo.gradient[j];
  }
  return std::isfinite(residuals[0]);
}

}  // namespace manipopt
