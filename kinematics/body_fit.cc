// Fitting capsules and spheres to a mesh by recursive splitting (docs/collision.md).
#include <manipopt/kinematics/body_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include <Eigen/Eigenvalues>

namespace manipopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Polygon = std::vector<Eigen::Vector3d>;  // convex, planar: a triangle or a clipped one

// A capsule (or sphere, length 0) on the line through `centre` along `axis`.
struct Candidate {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of the core
  double radius = 0.0, length = 0.0;
  double Volume() const {
    return kPi * radius * radius * length + 4.0 / 3.0 * kPi * std::pow(radius, 3);
  }
};

// The smallest circle around 2-D points (Welzl's incremental form; the points come in a fixed
// pseudo-random order, so the result is deterministic).
std::pair<Eigen::Vector2d, double> EnclosingCircle(std::vector<Eigen::Vector2d> p) {
  uint64_t state = 0x9E3779B97F4A7C15ull;
  for (size_t i = p.size(); i > 1; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(p[i - 1], p[(state >> 33) % i]);
  }
  Eigen::Vector2d c = p[0];
  double r = 0.0;
  auto outside = [&](const Eigen::Vector2d& q) { return (q - c).norm() > r * (1 + 1e-12) + 1e-15; };
  for (size_t i = 1; i < p.size(); ++i) {
    if (!outside(p[i])) continue;
    c = p[i], r = 0.0;
    for (size_t j = 0; j < i; ++j) {
      if (!outside(p[j])) continue;
      c = 0.5 * (p[i] + p[j]), r = 0.5 * (p[i] - p[j]).norm();
      for (size_t k = 0; k < j; ++k) {
        if (!outside(p[k])) continue;
        // The circle through p[i], p[j], p[k]; for (nearly) collinear ones, the widest pair's.
        const Eigen::Vector2d a = p[j] - p[i], b = p[k] - p[i];
        const double d = 2.0 * (a.x() * b.y() - a.y() * b.x());
        if (std::abs(d) < 1e-18) {
          std::pair<Eigen::Vector2d, Eigen::Vector2d> widest{p[i], p[j]};
          for (const auto& [u, v] : {std::make_pair(p[i], p[k]), std::make_pair(p[j], p[k])}) {
            if ((u - v).norm() > (widest.first - widest.second).norm()) widest = {u, v};
          }
          c = 0.5 * (widest.first + widest.second), r = 0.5 * (widest.first - widest.second).norm();
          continue;
        }
        const Eigen::Vector2d offset((b.y() * a.squaredNorm() - a.y() * b.squaredNorm()) / d,
                                     (a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) / d);
        c = p[i] + offset, r = offset.norm();
      }
    }
  }
  return {c, r};
}

// Two unit vectors completing `axis` to an orthonormal frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> Perpendiculars(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = axis.cross(helper).normalized();
  return {u, axis.cross(u)};
}

// The least-volume capsule along `axis` that contains the points: its line through the centre
// of the points' smallest enclosing circle across the axis, then the radius searched between
// the circle's (longest core) and the one where the core vanishes (a sphere).
Candidate FitAlong(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& axis) {
  const auto [u, v] = Perpendiculars(axis);
  std::vector<Eigen::Vector2d> across(points.size());
  for (size_t i = 0; i < points.size(); ++i) across[i] = {u.dot(points[i]), v.dot(points[i])};
  const Eigen::Vector2d c2 = EnclosingCircle(across).first;
  std::vector<double> t(points.size()), rho2(points.size());
  double rho2_max = 0.0, t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (size_t i = 0; i < points.size(); ++i) {
    t[i] = axis.dot(points[i]);
    rho2[i] = (across[i] - c2).squaredNorm();
    rho2_max = std::max(rho2_max, rho2[i]);
    t_min = std::min(t_min, t[i]), t_max = std::max(t_max, t[i]);
  }
  // For radius r the core is [lo, hi]: every point within r of it.
  auto core = [&](double r, double* lo, double* hi) {
    *lo = std::numeric_limits<double>::infinity(), *hi = -*lo;
    for (size_t i = 0; i < points.size(); ++i) {
      const double h = std::sqrt(std::max(0.0, r * r - rho2[i]));
      *lo = std::min(*lo, t[i] + h), *hi = std::max(*hi, t[i] - h);
    }
  };
  const double r_min = std::sqrt(rho2_max);
  const double r_max = std::sqrt(rho2_max + 0.25 * (t_max - t_min) * (t_max - t_min));
  auto volume = [&](double r) {
    double lo, hi;
    core(r, &lo, &hi);
    const double length = std::max(0.0, hi - lo);
    return kPi * r * r * length + 4.0 / 3.0 * kPi * r * r * r;
  };
  // A grid, then a finer one around its best.
  double best_r = r_min, best_v = volume(r_min);
  constexpr int kSteps = 24;
  double step = (r_max - r_min) / kSteps;
  for (int pass = 0; pass < 2 && step > 0.0; ++pass) {
    const double from = std::max(r_min, best_r - (pass ? step * kSteps / 8 : 0.0));
    const double to = pass ? std::min(r_max, best_r + step * kSteps / 8) : r_max;
    step = (to - from) / kSteps;
    for (int k = 0; k <= kSteps; ++k) {
      const double r = from + k * step;
      const double vol = volume(r);
      if (vol < best_v) best_v = vol, best_r = r;
    }
  }
  Candidate c;
  c.axis = axis;
  c.radius = best_r;
  double lo, hi;
  core(best_r, &lo, &hi);
  const double middle = 0.5 * (lo + hi);
  c.length = std::max(0.0, hi - lo);
  c.centre = middle * axis + c2.x() * u + c2.y() * v;
  return c;
}

std::vector<Eigen::Vector3d> DistinctPoints(const std::vector<Polygon>& polygons) {
  std::vector<Eigen::Vector3d> points;
  for (const Polygon& p : polygons) points.insert(points.end(), p.begin(), p.end());
  std::sort(points.begin(), points.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// Principal axes of the points (largest spread first).
Eigen::Matrix3d PrincipalAxes(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Matrix3d axes = solver.eigenvectors().rowwise().reverse();
  // Fix each axis' sign (eigenvectors come with either), so that the fit is deterministic.
  for (int k = 0; k < 3; ++k) {
    int largest = 0;
    axes.col(k).cwiseAbs().maxCoeff(&largest);
    if (axes(largest, k) < 0.0) axes.col(k) *= -1.0;
  }
  return axes;
}

// The best body for a part: the least-volume capsule along its principal axes and the frame's
// axes (a housing is a sphere when the core comes out 0).
Candidate FitPart(const std::vector<Eigen::Vector3d>& points) {
  const Eigen::Matrix3d principal = PrincipalAxes(points);
  Candidate best;
  double best_volume = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(principal.col(0)), Eigen::Vector3d(principal.col(1)),
        Eigen::Vector3d(principal.col(2)), Eigen::Vector3d(Eigen::Vector3d::UnitX()),
        Eigen::Vector3d(Eigen::Vector3d::UnitY()), Eigen::Vector3d(Eigen::Vector3d::UnitZ())}) {
    const Candidate c = FitAlong(points, axis);
    if (c.Volume() < best_volume) best_volume = c.Volume(), best = c;
  }
  return best;
}

// Splits convex polygons by the plane normal·x = offset (Sutherland–Hodgman): each side gets
// its part of every polygon, so the two sides' bodies together still cover the whole surface.
void Clip(const std::vector<Polygon>& polygons, const Eigen::Vector3d& normal, double offset,
          std::vector<Polygon>* below, std::vector<Polygon>* above) {
  for (const Polygon& polygon : polygons) {
    Polygon lower, upper;
    for (size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector3d& a = polygon[i];
      const Eigen::Vector3d& b = polygon[(i + 1) % polygon.size()];
      const double sa = normal.dot(a) - offset, sb = normal.dot(b) - offset;
      if (sa <= 0.0) lower.push_back(a);
      if (sa >= 0.0) upper.push_back(a);
      if ((sa < 0.0 && sb > 0.0) || (sa > 0.0 && sb < 0.0)) {
        const Eigen::Vector3d cut = a + (b - a) * (sa / (sa - sb));
        lower.push_back(cut);
        upper.push_back(cut);
      }
    }
    if (!lower.empty()) below->push_back(std::move(lower));
    if (!upper.empty()) above->push_back(std::move(upper));
  }
}

struct Part {
  std::vector<Polygon> polygons;
  Candidate body;
  // The best split found for it (gain ≤ 0: none worth making).
  double split_gain = 0.0;
  std::vector<Polygon> split_below, split_above;
  Candidate body_below, body_above;
};

// Fits the part and looks for its best split: planes across its body's axis and across its
// principal axis, at seven positions along each.
Part MakePart(std::vector<Polygon> polygons) {
  Part part;
  part.polygons = std::move(polygons);
  const std::vector<Eigen::Vector3d> points = DistinctPoints(part.polygons);
  part.body = FitPart(points);
  if (points.size() < 8) return part;
  const Eigen::Vector3d principal = PrincipalAxes(points).col(0);
  for (const Eigen::Vector3d& axis : {part.body.axis, principal}) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Eigen::Vector3d& p : points)
      lo = std::min(lo, axis.dot(p)), hi = std::max(hi, axis.dot(p));
    for (int k = 1; k < 8; ++k) {
      const double offset = lo + (hi - lo) * k / 8.0;
      std::vector<Polygon> below, above;
      Clip(part.polygons, axis, offset, &below, &above);
      if (below.empty() || above.empty()) continue;
      const Candidate a = FitPart(DistinctPoints(below)), b = FitPart(DistinctPoints(above));
      const double gain = part.body.Volume() - a.Volume() - b.Volume();
      if (gain > part.split_gain) {
        part.split_gain = gain;
        part.split_below = std::move(below), part.split_above = std::move(above);
        part.body_below = a, part.body_above = b;
      }
    }
    if ((axis - principal).norm() < 1e-9) break;
  }
  return part;
}

FittedBody ToBody(const Candidate& c, double padding) {
  FittedBody body;
  body.shape = c.length > 0.0 ? Shape::Capsule(c.radius + padding, c.length)
                              : Shape::Sphere(c.radius + padding);
  body.origin = Eigen::Isometry3d::Identity();
  body.origin.translation() = c.centre;
  body.origin.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), c.axis).toRotationMatrix();
  return body;
}

bool IsClosed(const TriangleMesh& mesh) {
  std::map<std::pair<int, int>, int> edges;
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, count] : edges) {
    if (count != 2) return false;
  }
  return !edges.empty();
}

// The volume of the bodies' union: the share of a 40³ grid of cell centres over their bounding
// box that falls inside one (a body's own box is tested first: most centres miss most bodies).
double UnionVolume(const std::vector<FittedBody>& bodies) {
  Eigen::AlignedBox3d box;
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const FittedBody& b : bodies) {
    const double r = b.shape.radius;
    const Eigen::Vector3d half = b.origin.linear().col(2) * (0.5 * b.shape.length);
    Eigen::AlignedBox3d own;
    for (const Eigen::Vector3d& end : {Eigen::Vector3d(b.origin.translation() - half),
                                       Eigen::Vector3d(b.origin.translation() + half)}) {
      own.extend(end - Eigen::Vector3d::Constant(r));
      own.extend(end + Eigen::Vector3d::Constant(r));
    }
    boxes.push_back(own);
    box.extend(own);
  }
  constexpr int kCells = 40;
  const Eigen::Vector3d cell = box.sizes() / kCells;
  long inside = 0;
  for (int i = 0; i < kCells; ++i) {
    for (int j = 0; j < kCells; ++j) {
      for (int k = 0; k < kCells; ++k) {
        const Eigen::Vector3d p =
            box.min() + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        for (size_t b = 0; b < bodies.size(); ++b) {
          if (boxes[b].contains(p) && DistanceToBody(bodies[b], p) <= 0.0) {
            ++inside;
            break;
          }
        }
      }
    }
  }
  return box.volume() * static_cast<double>(inside) / std::pow(kCells, 3);
}

}  // namespace

double DistanceToBody(const FittedBody& body, const Eigen::Vector3d& point) {
  // The distance to the core segment (centre ± half · local z) less the radius.
  const double half = body.shape.kind == Shape::Kind::kCapsule ? 0.5 * body.shape.length : 0.0;
  const Eigen::Vector3d from_centre = point - body.origin.translation();
  const Eigen::Vector3d axis = body.origin.linear().col(2);
  const double along = std::clamp(axis.dot(from_centre), -half, half);
  return (from_centre - along * axis).norm() - body.shape.radius;
}

BodyFit FitBodies(const TriangleMesh& mesh, const FitOptions& options) {
  std::vector<Polygon> triangles;
  for (const std::array<int, 3>& t : mesh.triangles) {
    triangles.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
  }
  BodyFit fit;
  fit.mesh_closed = IsClosed(mesh);
  fit.mesh_volume = fit.mesh_closed ? EnclosedVolume(mesh) : 0.0;
  if (!(fit.mesh_volume > 0.0)) {
    try {
      fit.mesh_volume = ConvexHull(mesh.vertices).volume;
    } catch (const std::exception&) {
      fit.mesh_volume = 0.0;  // fewer than four distinct points: nothing to compare with
    }
  }

  // Greedy: split the part whose split saves the most volume, until the count is reached, the
  // bodies are within volume_ratio of the mesh, or no split saves 2 % of the total.
  std::vector<Part> parts;
  parts.push_back(MakePart(std::move(triangles)));
  auto total = [&] {
    double v = 0.0;
    for (const Part& p : parts) v += p.body.Volume();
    return v;
  };
  while (static_cast<int>(parts.size()) < options.max_bodies) {
    if (fit.mesh_volume > 0.0 && total() <= options.volume_ratio * fit.mesh_volume) break;
    size_t best = 0;
    for (size_t k = 1; k < parts.size(); ++k) {
      if (parts[k].split_gain > parts[best].split_gain) best = k;
    }
    if (parts[best].split_gain <= 0.02 * total()) break;
    Part below = MakePart(std::move(parts[best].split_below));
    Part above = MakePart(std::move(parts[best].split_above));
    parts[best] = std::move(below);
    parts.insert(parts.begin() + static_cast<long>(best) + 1, std::move(above));
  }
  for (const Part& p : parts) fit.bodies.push_back(ToBody(p.body, options.padding));
  for (const Eigen::Vector3d& v : mesh.vertices) {
    double least = std::numeric_limits<double>::infinity();
    for (const FittedBody& b : fit.bodies) least = std::min(least, DistanceToBody(b, v));
    fit.max_outside = std::max(fit.max_outside, least);
  }
  fit.bodies_volume = UnionVolume(fit.bodies);
  return fit;
}

}  // namespace manipopt
