// ObstacleTree: the broadphase for scenes with many obstacles. A static bounding-volume
// hierarchy over the obstacles' bounding spheres, built once per scene, so that a clearance
// query visits only the obstacles that can come within range of a body instead of testing
// every one. A node keeps the box around its spheres' centres and their largest radius: then
// (distance from the body's centre to the box) − body radius − largest radius bounds every
// signed distance below it from below, in penetration too, where a box around the spheres
// themselves would not (a body deep inside an obstacle is nearer than −body radius).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace manipopt {

class ObstacleTree {
 public:
  ObstacleTree() = default;
  /// Indexes `obstacles` (Obstacle, kinematics/collision_model.h: anything with a pose and a
  /// bounding_radius) by their bounding spheres (centre = pose translation).
  template <typename Obstacles>
  explicit ObstacleTree(const Obstacles& obstacles) : ObstacleTree(Spheres(obstacles)) {}
  /// The same from the spheres (x, y, z, radius) themselves.
  explicit ObstacleTree(std::vector<Eigen::Vector4d> spheres);

  /// Number of obstacles indexed (−1 when a pose was not finite: nothing is); a query is only
  /// meaningful for that same list.
  int size() const { return size_; }

  /// \brief True when the tree indexes exactly these obstacles: the same count, centres and
  /// bounding radii, compared bit for bit (O(n)). A scene whose obstacles were edited or
  /// replaced after the tree was built fails it; CurrentTree() then falls back to a scan.
  template <typename Obstacles>
  bool Indexes(const Obstacles& obstacles) const {
    if (size_ < 0 || static_cast<size_t>(size_) != obstacles.size()) return false;
    for (size_t o = 0; o < obstacles.size(); ++o) {
      if (Sphere(obstacles[o]) != indexed_[o]) return false;
    }
    return true;
  }

  /// \brief Calls `visit(o)` for (at least) every obstacle o whose bounding sphere's signed
  /// distance to the sphere (centre, radius) may be at most `cutoff`, leaf by leaf, nearer leaves
  /// first. `visit` returns the cutoff for the rest of the query (it may shrink as closer
  /// obstacles are found). Allocation-free.
  template <typename Visit>
  void Query(const Eigen::Vector3d& centre, double radius, double cutoff, Visit visit) const;

 private:
  template <typename O>
  static Eigen::Vector4d Sphere(const O& obstacle) {
    const Eigen::Vector3d c = obstacle.pose.translation();
    return Eigen::Vector4d(c.x(), c.y(), c.z(), obstacle.bounding_radius);
  }
  template <typename Obstacles>
  static std::vector<Eigen::Vector4d> Spheres(const Obstacles& obstacles) {
    std::vector<Eigen::Vector4d> spheres;
    spheres.reserve(obstacles.size());
    for (const auto& o : obstacles) spheres.push_back(Sphere(o));
    return spheres;
  }
  struct Node {
    Eigen::Vector3d lower, upper;  ///< box around the sphere centres below this node
    double max_radius = 0.0;       ///< their largest bounding radius
    int first = 0, count = 0;      ///< a leaf's obstacles: order_[first, first + count)
    int children[2] = {-1, -1};    ///< inner nodes only
  };
  static constexpr int kLeafSize = 4;
  static constexpr int kMaxDepth = 64;  ///< median splits: depth ≤ log2(size) + 1

  int Build(const std::vector<Eigen::Vector3d>& centres, const std::vector<double>& radii,
            int first, int count);
  /// A lower bound on the signed distance from a sphere (point, radius) to every obstacle
  /// below the node.
  double Bound(const Node& node, const Eigen::Vector3d& point, double radius) const;

  std::vector<Node> nodes_;
  std::vector<int> order_;
  std::vector<Eigen::Vector4d> indexed_;  ///< each obstacle's centre and bounding radius
  int size_ = 0;
};

template <typename Visit>
void ObstacleTree::Query(const Eigen::Vector3d& centre, double radius, double cutoff,
                         Visit visit) const {
  if (nodes_.empty()) return;
  std::array<int, 2 * kMaxDepth> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (Bound(node, centre, radius) > cutoff) continue;
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) cutoff = visit(order_[k]);
      continue;
    }
    // Push the farther child first, so the nearer one is visited next.
    const Node& a = nodes_[node.children[0]];
    const Node& b = nodes_[node.children[1]];
    const bool a_nearer = Bound(a, centre, radius) <= Bound(b, centre, radius);
    stack[top++] = node.children[a_nearer ? 1 : 0];
    stack[top++] = node.children[a_nearer ? 0 : 1];
  }
}

}  // namespace manipopt
