// ObstacleFactor: hinge on each body's clearance, gradient through the witness point.
#include "factors/obstacle_factor.h"

#include <stdexcept>

namespace manipopt {

ObstacleFactor::ObstacleFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                               std::vector<EvaluationPoint> points,
                               std::shared_ptr<const CollisionScene> scene,
                               const ObstacleHinge& hinge)
    : PointFactor(cache->model().num_joints(), static_cast<int>(scene->bodies.size()),
                  std::move(points)),
      cache_(std::move(cache)), slots_(std::move(slots)), scene_(std::move(scene)),
      hinge_(hinge), memos_(slots_.size()) {
  if (static_cast<int>(slots_.size()) != num_points() || scene_->bodies.empty() ||
      !(hinge.sigma > 0.0) || !(hinge.epsilon >= 0.0)) {
    throw std::invalid_argument("ObstacleFactor: one slot per point, bodies, sigma > 0, epsilon >= 0");
  }
}

bool ObstacleFactor::EvaluateState(int p, const double* position, const double*,
                                   double* residuals, double* d_position, double*) const {
  const RobotModel& model = cache_->model();
  const int n = num_joints();
  const KinematicsData& data = cache_->Get(slots_[p], position, false);
  Memo& memo = memos_[p];
  const Eigen::Map<const Eigen::VectorXd> theta(position, n);
  if (memo.clearances.empty() || memo.theta != theta) {
    ComputeClearances(model, data, scene_->bodies, scene_->obstacles, hinge_.epsilon,
                      &memo.clearances);
    memo.theta = theta;
  }
  PointJacobian point_jacobian(3, n);
  for (size_t b = 0; b < memo.clearances.size(); ++b) {
    const BodyClearance& c = memo.clearances[b];
    const double excess = hinge_.epsilon - c.distance;  // −inf when nothing is in range
    residuals[b] = excess > 0.0 ? excess / hinge_.sigma : 0.0;
    if (!d_position || excess <= 0.0) continue;
    ComputePointJacobian(model, data, scene_->bodies[b].link, c.point, &point_jacobian);
    const JointVector row = -(c.direction.transpose() * point_jacobian).transpose() / hinge_.sigma;
    for (int j = 0; j < n; ++j) d_position[b * n + j] = row[j];
  }
  return true;
}

}  // namespace manipopt
