// ManipulabilityFactor: index and gradient from the shared kinematics of its point.
#include "factors/manipulability_factor.h"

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
    : PointFactor(cache->model().num_joints(), 1, std::move(points)),
      cache_(std::move(cache)), slots_(std::move(slots)), cost_(cost),
      inverse_sqrt_covariance_(1.0 / std::sqrt(cost.covariance)) {
  if (static_cast<int>(slots_.size()) != num_points()) {
    throw std::invalid_argument("ManipulabilityFactor: one cache slot per point");
  }
}

double ManipulabilityFactor::LogCost(double m, const ManipulabilityCost& cost) {
  return std::log((cost.m_max + cost.c) / (m + cost.c));
}

bool ManipulabilityFactor::EvaluateState(int p, const double* position, const double*,
                                         double* residuals, double* d_position,
                                         double*) const {
  const KinematicsData& data = cache_->Get(slots_[p], position);
  if (!d_position) {
    const double m = Manipulability(data.jacobian, cost_.rows);
    residuals[0] = LogCost(m, cost_) * inverse_sqrt_covariance_;
    return std::isfinite(residuals[0]);
  }
  JointVector gradient;
  const double m = ManipulabilityWithGradient(data, cost_.rows, &gradient);
  residuals[0] = LogCost(m, cost_) * inverse_sqrt_covariance_;
  const double scale = -inverse_sqrt_covariance_ / (m + cost_.c);
  for (int j = 0; j < num_joints(); ++j) d_position[j] = scale * gradient[j];
  return std::isfinite(residuals[0]);
}

}  // namespace manipopt
