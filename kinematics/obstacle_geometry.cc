// Mesh pieces and voxel boxes as convex obstacle parts.
#include <manipopt/kinematics/obstacle_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include <manipopt/core/error.h>

namespace manipopt {

std::vector<ObstaclePart> MeshObstacleParts(const TriangleMesh& mesh) {
  std::vector<ObstaclePart> parts;
  for (std::vector<Eigen::Vector3d>& piece : ConnectedPieces(mesh)) {
    if (piece.size() == 3) {
      // A lone triangle: thicken it by 1 µm along its normal so that it has a hull.
      const Eigen::Vector3d normal = (piece[1] - piece[0]).cross(piece[2] - piece[0]);
      if (!(normal.norm() > 0.0)) continue;  // a degenerate sliver has no area to hit
      piece.push_back((piece[0] + piece[1] + piece[2]) / 3.0 + 1e-6 * normal.normalized());
    }
    if (piece.size() < 4) continue;
    if (static_cast<long>(parts.size()) >= kMaxObstacleParts) {
      throw Error("the mesh has more than " + std::to_string(kMaxObstacleParts) +
                  " separate pieces");
    }
    ObstaclePart part;
    part.shape = Shape::Convex(std::make_shared<const ConvexPolytope>(ConvexHull(piece)));
    parts.push_back(part);
  }
  if (parts.empty()) throw Error("the mesh has no piece with an area");
  return parts;
}

std::vector<ObstaclePart> VoxelObstacleParts(const std::vector<Eigen::Vector3d>& points,
                                             double resolution) {
  constexpr double kMaxReach = 1e3;  // [m]
  // Cells keyed (y, z, x), so that a run along x is consecutive after sorting.
  std::vector<std::array<int64_t, 3>> cells;
  cells.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxReach) {
      throw Error("a point is farther than 1e3 m from the cloud's frame (units?)");
    }
    const Eigen::Vector3d cell = (p / resolution).array().floor();
    cells.push_back({static_cast<int64_t>(cell.y()), static_cast<int64_t>(cell.z()),
                     static_cast<int64_t>(cell.x())});
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::vector<ObstaclePart> parts;
  for (size_t i = 0; i < cells.size();) {
    size_t j = i + 1;
    while (j < cells.size() && cells[j][0] == cells[i][0] && cells[j][1] == cells[i][1] &&
           cells[j][2] == cells[j - 1][2] + 1) {
      ++j;
    }
    if (static_cast<long>(parts.size()) >= kMaxObstacleParts) {
      throw Error("the cloud occupies more than " + std::to_string(kMaxObstacleParts) +
                  " voxel boxes at this resolution: make it coarser");
    }
    const double run = static_cast<double>(j - i);
    ObstaclePart part;
    part.shape = Shape::Box(Eigen::Vector3d(run * resolution, resolution, resolution));
    part.offset.translation() =
        resolution * Eigen::Vector3d(static_cast<double>(cells[i][2]) + 0.5 * run,
                                     static_cast<double>(cells[i][0]) + 0.5,
                                     static_cast<double>(cells[i][1]) + 0.5);
    parts.push_back(part);
    i = j;
  }
  return parts;
}

}  // namespace manipopt
