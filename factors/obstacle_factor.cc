// ObstacleFactor: hinge on each body's clearance, gradient through the witness point.
#include "factors/obstacle_factor.h"

#include <stdexcept>

namespace manipopt {

ObstacleFactor::ObstacleFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                               std::vector<EvaluationPoint> points,
                               std::shared_ptr<const CollisionScene> scene,
                               const ObstacleHinge& hinge)
    : PointFactor(cache->model().num_joints(),
                  static_cast<int>(scene->bodies.size() + scene->self_pairs.size()),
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
  const KinematicsData& data = cache_->Get(slots_[p], position);
  Memo& memo = memos_[p];
  const Eigen::Map<const Eigen::VectorXd> theta(position, n);
  if (!memo.valid || memo.theta != theta) {
    ComputeClearances(model, data, scene_->bodies, scene_->obstacles, hinge_.epsilon,
                      &memo.clearances, &scene_->obstacle_tree);
    ComputePairClearances(model, data, scene_->bodies, scene_->self_pairs, hinge_.epsilon,
                          &memo.pairs);
    memo.theta = theta;
    memo.valid = true;
  }
  PointJacobian jacobian_a(3, n), jacobian_b(3, n);
  const size_t num_bodies = memo.clearances.size();
  for (size_t b = 0; b < num_bodies; ++b) {
    const BodyClearance& c = memo.clearances[b];
    const double excess = hinge_.epsilon - c.distance;  // −inf when nothing is in range
    residuals[b] = excess > 0.0 ? excess / hinge_.sigma : 0.0;
    if (!d_position || excess <= 0.0) continue;
    ComputePointJacobian(model, data, scene_->bodies[b].link, c.point, &jacobian_a);
    const JointVector row = -(c.direction.transpose() * jacobian_a).transpose() / hinge_.sigma;
    for (int j = 0; j < n; ++j) d_position[b * n + j] = row[j];
  }
  for (size_t k = 0; k < memo.pairs.size(); ++k) {
    const PairClearance& c = memo.pairs[k];
    const size_t r = num_bodies + k;
    const double excess = hinge_.epsilon - c.distance;
    residuals[r] = excess > 0.0 ? excess / hinge_.sigma : 0.0;
    if (!d_position || excess <= 0.0) continue;
    ComputePointJacobian(model, data, scene_->bodies[scene_->self_pairs[k].first].link, c.point_a,
                         &jacobian_a);
    ComputePointJacobian(model, data, scene_->bodies[scene_->self_pairs[k].second].link,
                         c.point_b, &jacobian_b);
    const JointVector row =
        -(c.direction.transpose() * (jacobian_a - jacobian_b)).transpose() / hinge_.sigma;
    for (int j = 0; j < n; ++j) d_position[r * n + j] = row[j];
  }
  return true;
}

}  // namespace manipopt
