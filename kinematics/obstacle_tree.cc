// ObstacleTree: median splits along the widest axis of the sphere centres.
#include <manipopt/kinematics/obstacle_tree.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace manipopt {

ObstacleTree::ObstacleTree(std::vector<Eigen::Vector4d> spheres)
    : size_(static_cast<int>(spheres.size())) {
  if (spheres.empty()) return;
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> radii;
  for (const Eigen::Vector4d& sphere : spheres) {
    // Not finite (only reachable from C++): no tree, so queries fall back to a scan, which
    // reports what such an obstacle gives.
    if (!sphere.allFinite()) {
      size_ = -1;
      return;
    }
    centres.push_back(sphere.head<3>());
    radii.push_back(sphere[3]);
  }
  indexed_ = std::move(spheres);
  order_.resize(indexed_.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * indexed_.size());
  Build(centres, radii, 0, size_);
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
