// ObstacleFactor: hinge on each body's clearance, gradient through the witness point.
#include <manipopt/factors/obstacle_factor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace manipopt {
namespace {

int NumHinges(const std::shared_ptr<const CollisionScene>& scene) {
  if (!scene) throw std::invalid_argument("ObstacleFactor: null collision scene");
  return static_cast<int>(scene->bodies.size() + scene->self_pairs.size());
}

}  // namespace

ObstacleFactor::ObstacleFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                               std::vector<EvaluationPoint> points,
                               std::shared_ptr<const CollisionScene> scene,
                               const ObstacleHinge& hinge)
    : KinematicPointFactor("ObstacleFactor", std::move(cache), std::move(slots),
                           std::min(NumHinges(scene), kObstacleRowsPerPoint), std::move(points)),
      scene_(std::move(scene)),
      tree_(CurrentTree(*scene_)),
      hinge_(hinge),
      num_hinges_(NumHinges(scene_)) {
  if (scene_->bodies.empty() || num_hinges_ > kMaxCollisionHinges || !(hinge.sigma > 0.0) ||
      !(hinge.epsilon >= 0.0) || !(hinge.self_epsilon >= 0.0)) {
    throw std::invalid_argument(
        "ObstacleFactor: 1 to kMaxCollisionHinges bodies and pairs, sigma > 0, epsilon >= 0");
  }
}

bool ObstacleFactor::EvaluateState(int p, const double* position, const double*, double* residuals,
                                   double* d_position, double*) const {
  const RobotModel& model = this->model();
  const int n = num_joints();
  const KinematicsData& data = Kinematics(p, position);
  // A non-finite trial point is a failed evaluation (Ceres then shrinks the step), never a
  // distance query: FCL's GJK asserts on non-finite poses.
  if (!Eigen::Map<const Eigen::VectorXd>(position, n).allFinite()) return false;
  bool current = false;
  ObstacleMemo& memo = MemoAt(p, position, &current);
  if (!current) {
    ComputeNearestClearances(model, data, scene_->bodies, scene_->obstacles, hinge_.epsilon,
                             kObstaclesPerBody, &memo.clearances, tree_);
    ComputePairClearances(model, data, scene_->bodies, scene_->self_pairs, hinge_.self_epsilon,
                          &memo.pairs);
  }
  // Every hinge (bodies, then pairs) and, where active and wanted, its gradient row.
  std::array<double, kMaxCollisionHinges> hinges;
  std::array<JointVector, kMaxCollisionHinges> rows;
  PointJacobian jacobian_a(3, n), jacobian_b(3, n);
  const int num_bodies = static_cast<int>(scene_->bodies.size());
  for (int h = 0; h < num_hinges_; ++h) {
    if (h < num_bodies) {
      // The body's hinges on its nearest obstacles, pooled: (Σ r²)^½ and Σ r ∂r / (Σ r²)^½.
      double squares = 0.0;
      const BodyClearance* nearest = memo.clearances.data() + h * kObstaclesPerBody;
      for (int k = 0; k < kObstaclesPerBody; ++k) {
        const double excess = hinge_.epsilon - nearest[k].distance;  // −inf: nothing in range
        if (excess > 0.0) squares += excess * excess;
      }
      hinges[h] = std::sqrt(squares) / hinge_.sigma;
      if (!d_position || squares == 0.0) continue;
      rows[h].setZero(n);
      for (int k = 0; k < kObstaclesPerBody; ++k) {
        const double excess = hinge_.epsilon - nearest[k].distance;
        if (!(excess > 0.0)) continue;
        ComputePointJacobian(model, data, scene_->bodies[h].link, nearest[k].point, &jacobian_a);
        // ∂r_bo = −nᵀJ/σ, weighted by r_bo / r_b = excess / √squares.
        rows[h] -= (excess / std::sqrt(squares) / hinge_.sigma) *
                   (nearest[k].direction.transpose() * jacobian_a).transpose();
      }
      continue;
    }
    const PairClearance& c = memo.pairs[h - num_bodies];
    const double excess = hinge_.self_epsilon - c.distance;  // −inf when nothing is in range
    hinges[h] = excess > 0.0 ? excess / hinge_.sigma : 0.0;
    if (!d_position || excess <= 0.0) continue;
    const std::pair<int, int>& pair = scene_->self_pairs[h - num_bodies];
    ComputePointJacobian(model, data, scene_->bodies[pair.first].link, c.point_a, &jacobian_a);
    ComputePointJacobian(model, data, scene_->bodies[pair.second].link, c.point_b, &jacobian_b);
    rows[h] = -(c.direction.transpose() * (jacobian_a - jacobian_b)).transpose() / hinge_.sigma;
  }

  // Hinges in row order: as they are when each has a row, else largest first.
  const int num_rows = std::min(num_hinges_, kObstacleRowsPerPoint);
  std::array<int, kMaxCollisionHinges> order;
  std::iota(order.begin(), order.begin() + num_hinges_, 0);
  if (num_hinges_ > num_rows) {
    // The largest first (ties by index, as a stable sort would leave them); only the rows
    // ahead of the pooled one need their place, and partial_sort does not allocate.
    std::partial_sort(
        order.begin(), order.begin() + num_rows - 1, order.begin() + num_hinges_,
        [&](int a, int b) { return hinges[a] > hinges[b] || (hinges[a] == hinges[b] && a < b); });
  }
  for (int k = 0; k < num_rows; ++k) {
    const bool pooled_row = k == num_rows - 1 && num_hinges_ > num_rows;
    if (!pooled_row) {
      const int h = order[k];
      residuals[k] = hinges[h];
      if (d_position && hinges[h] > 0.0) {
        for (int j = 0; j < n; ++j) d_position[k * n + j] = rows[h][j];
      }
      continue;
    }
    // The rest pooled: R = (Σ r²)^½, ∂R = Σ r ∂r / R.
    double squares = 0.0;
    for (int i = k; i < num_hinges_; ++i) squares += hinges[order[i]] * hinges[order[i]];
    residuals[k] = std::sqrt(squares);
    if (!d_position || residuals[k] == 0.0) continue;
    for (int i = k; i < num_hinges_; ++i) {
      const int h = order[i];
      if (hinges[h] == 0.0) continue;
      const double weight = hinges[h] / residuals[k];
      for (int j = 0; j < n; ++j) d_position[k * n + j] += weight * rows[h][j];
    }
  }
  return true;
}

}  // namespace manipopt
