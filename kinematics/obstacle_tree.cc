// ObstacleTree: median splits along the widest axis of the sphere centres.
#include <manipopt/kinematics/obstacle_tree.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <manipopt/kinematics/collision_model.h>

namespace manipopt {

ObstacleTree::ObstacleTree(const std::vector<Obstacle>& obstacles)
    : size_(static_cast<int>(obstacles.size())) {
  if (obstacles.empty()) return;
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> radii;
  for (const Obstacle& o : obstacles) {
    // Not finite (only reachable from C++): no tree, so queries fall back to a scan, which
    // reports what such an obstacle gives.
    if (!o.pose.translation().allFinite() || !std::isfinite(o.bounding_radius)) {
      size_ = -1;
      return;
    }
    centres.push_back(o.pose.translation());
    radii.push_back(o.bounding_radius);
    indexed_.emplace_back(centres.back().x(), centres.back().y(), centres.back().z(),
                          o.bounding_radius);
  }
  order_.resize(obstacles.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * obstacles.size());
  Build(centres, radii, 0, size_);
}

bool ObstacleTree::Indexes(const std::vector<Obstacle>& obstacles) const {
  if (size_ < 0 || static_cast<size_t>(size_) != obstacles.size()) return false;
  for (size_t o = 0; o < obstacles.size(); ++o) {
    const Eigen::Vector3d& c = obstacles[o].pose.translation();
    const Eigen::Vector4d now(c.x(), c.y(), c.z(), obstacles[o].bounding_radius);
    if (now != indexed_[o]) return false;
  }
  return true;
}

int ObstacleTree::Build(const std::vector<Eigen::Vector3d>& centres,
                        const std::vector<double>& radii, int first, int count) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Eigen::Vector3d lower = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d upper = Eigen::Vector3d::Constant(-INFINITY);
  double max_radius = 0.0;
  for (int k = first; k < first + count; ++k) {
    const Eigen::Vector3d& c = centres[order_[k]];
    lower = lower.cwiseMin(c);
    upper = upper.cwiseMax(c);
    max_radius = std::max(max_radius, radii[order_[k]]);
  }
  nodes_[index].lower = lower;
  nodes_[index].upper = upper;
  nodes_[index].max_radius = max_radius;
  if (count <= kLeafSize) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  int axis = 0;
  (upper - lower).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count,
                   [&](int a, int b) { return centres[a][axis] < centres[b][axis]; });
  const int left = Build(centres, radii, first, half);
  const int right = Build(centres, radii, first + half, count - half);
  nodes_[index].children[0] = left;
  nodes_[index].children[1] = right;
  return index;
}

double ObstacleTree::Bound(const Node& node, const Eigen::Vector3d& point, double radius) const {
  // |point − c| ≥ distance to the centres' box, so |point − c| − radius − r_o is at least this.
  const Eigen::Vector3d outside =
      (node.lower - point).cwiseMax(point - node.upper).cwiseMax(Eigen::Vector3d::Zero());
  return outside.norm() - radius - node.max_radius;
}

}  // namespace manipopt
