// Body–obstacle signed distance: FCL for separated cores, closed forms inside.
#include <manipopt/kinematics/signed_distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

namespace manipopt {

Shape Shape::Sphere(double radius) {
  Shape s;
  s.kind = Kind::kSphere;
  s.radius = radius;
  return s;
}

Shape Shape::Box(const Eigen::Vector3d& size) {
  Shape s;
  s.kind = Kind::kBox;
  s.size = size;
  return s;
}

Shape Shape::Cylinder(double radius, double length) {
  Shape s;
  s.kind = Kind::kCylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::Capsule(double radius, double length) {
  Shape s = Cylinder(radius, length);
  s.kind = Kind::kCapsule;
  return s;
}

Shape Shape::Convex(std::shared_ptr<const ConvexPolytope> polytope) {
  Shape s;
  s.kind = Kind::kConvex;
  s.convex = std::move(polytope);
  return s;
}

double Shape::BoundingRadius() const {
  switch (kind) {
    case Kind::kSphere:
      return radius;
    case Kind::kBox:
      return 0.5 * size.norm();
    case Kind::kCylinder:
      return std::hypot(radius, 0.5 * length);
    case Kind::kConvex: {
      double most = 0.0;
      for (const Eigen::Vector3d& v : convex->vertices) most = std::max(most, v.norm());
      return most;
    }
    case Kind::kCapsule:
      break;
  }
  return radius + 0.5 * length;
}

const char* ToString(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::kSphere:
      return "sphere";
    case Shape::Kind::kBox:
      return "box";
    case Shape::Kind::kCylinder:
      return "cylinder";
    case Shape::Kind::kConvex:
      return "convex";
    case Shape::Kind::kCapsule:
      break;
  }
  return "capsule";
}

ShapeSizes SizesOf(Shape::Kind kind) {
  ShapeSizes sizes;
  switch (kind) {
    case Shape::Kind::kSphere:
      sizes.radius = true;
      break;
    case Shape::Kind::kBox:
      sizes.size = true;
      break;
    case Shape::Kind::kCylinder:
      sizes.radius = sizes.length = true;
      sizes.min_length = 1e-6;
      break;
    case Shape::Kind::kCapsule:
      sizes.radius = sizes.length = true;
      break;
    case Shape::Kind::kConvex:  // sized by its vertices
      break;
  }
  return sizes;
}

bool ParseShapeKind(const std::string& text, Shape::Kind* kind) {
  for (Shape::Kind k :
       {Shape::Kind::kSphere, Shape::Kind::kBox, Shape::Kind::kCylinder, Shape::Kind::kCapsule}) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

namespace {

std::shared_ptr<const fcl::CollisionGeometry<double>> MakeFcl(const Shape& shape) {
  switch (shape.kind) {
    case Shape::Kind::kSphere:
      return std::make_shared<fcl::Sphered>(shape.radius);
    case Shape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
    case Shape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
    case Shape::Kind::kConvex: {
      // FCL's face list: the vertex count, then the indices, per face.
      auto faces = std::make_shared<std::vector<int>>();
      for (const std::array<int, 3>& t : shape.convex->triangles) {
        faces->insert(faces->end(), {3, t[0], t[1], t[2]});
      }
      return std::make_shared<fcl::Convexd>(
          std::make_shared<const std::vector<Eigen::Vector3d>>(shape.convex->vertices),
          static_cast<int>(shape.convex->triangles.size()), std::move(faces));
    }
    case Shape::Kind::kCapsule:
      break;
  }
  return std::make_shared<fcl::Capsuled>(shape.radius, shape.length);
}

Shape CoreOf(const Shape& body) {
  if (body.kind == Shape::Kind::kSphere) return Shape::Sphere(0.0);
  if (body.kind == Shape::Kind::kCapsule) return Shape::Capsule(0.0, body.length);
  throw std::invalid_argument("robot bodies are spheres or capsules");
}

// Unit vector along v, or along `fallback` where v vanishes (a point on a symmetry axis).
Eigen::Vector3d UnitOr(const Eigen::Vector3d& v, const Eigen::Vector3d& fallback) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : fallback;
}

// Signed distance from per-axis excesses past a convex shape's faces (box: |p| − half sizes;
// cylinder: radial and axial), with its gradient in those axes, signed by the point's side.
// Outside, the distance to the nearest surface point; inside, minus the depth to the nearest face.
template <int N>
double FromExcess(const Eigen::Matrix<double, N, 1>& excess,
                  const Eigen::Matrix<double, N, 1>& side, Eigen::Matrix<double, N, 1>* gradient) {
  if (excess.maxCoeff() > 0.0) {
    const Eigen::Matrix<double, N, 1> outside = excess.cwiseMax(0.0);
    *gradient = outside.normalized().cwiseProduct(side);
    return outside.norm();
  }
  int k = 0;
  excess.maxCoeff(&k);
  gradient->setZero();
  (*gradient)[k] = side[k];
  return excess[k];
}

double Side(double x) { return x < 0.0 ? -1.0 : 1.0; }

}  // namespace

Geometry::Geometry(const Shape& s) : shape(s), fcl(MakeFcl(s)) {}

BodyGeometry::BodyGeometry(const Shape& s) : shape(s), core(CoreOf(s)) {}

double PointSignedDistance(const Shape& shape, const Eigen::Vector3d& p,
                           Eigen::Vector3d* gradient) {
  switch (shape.kind) {
    case Shape::Kind::kSphere:
      *gradient = UnitOr(p, Eigen::Vector3d::UnitZ());
      return p.norm() - shape.radius;
    case Shape::Kind::kCapsule: {
      const double half = 0.5 * shape.length;
      const Eigen::Vector3d axis_point(0.0, 0.0, std::clamp(p.z(), -half, half));
      *gradient = UnitOr(p - axis_point, Eigen::Vector3d::UnitX());
      return (p - axis_point).norm() - shape.radius;
    }
    case Shape::Kind::kBox:
      return FromExcess<3>(p.cwiseAbs() - 0.5 * shape.size, p.unaryExpr(&Side), gradient);
    case Shape::Kind::kCylinder: {
      const Eigen::Vector2d radial(p.x(), p.y());
      const double rho = radial.norm();
      Eigen::Vector2d g;
      const double d =
          FromExcess<2>(Eigen::Vector2d(rho - shape.radius, std::abs(p.z()) - 0.5 * shape.length),
                        Eigen::Vector2d(1.0, Side(p.z())), &g);
      const Eigen::Vector2d out =
          rho > 0.0 ? Eigen::Vector2d(radial / rho) : Eigen::Vector2d::UnitX();
      *gradient = Eigen::Vector3d(g[0] * out.x(), g[0] * out.y(), g[1]);
      return d;
    }
    case Shape::Kind::kConvex:
      return shape.convex->SignedDistance(p, gradient);
  }
  return 0.0;
}

namespace {

fcl::DistanceRequestd PreciseRequest() {
  fcl::DistanceRequestd request(/*enable_nearest_points=*/true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  // FCL's default GJK tolerance (1e-6) leaves distance errors of ~2e-6, visible in the
  // obstacle factor's finite-difference checks; at 1e-10 they are ~1e-10.
  request.distance_tolerance = 1e-10;
  return request;
}

}  // namespace

SignedDistance ComputeBodyDistance(const BodyGeometry& a, const Eigen::Isometry3d& pose_a,
                                   const BodyGeometry& b, const Eigen::Isometry3d& pose_b,
                                   Eigen::Vector3d* point_b) {
  fcl::DistanceResultd result;
  fcl::distance(a.core.fcl.get(), pose_a, b.core.fcl.get(), pose_b, PreciseRequest(), result);
  SignedDistance d;
  // Points and segments: FCL's closed forms, exact; the distance is 0 (or −1) when they meet.
  const double core = std::max(result.min_distance, 0.0);
  d.distance = core - a.shape.radius - b.shape.radius;
  d.point = result.nearest_points[0];
  *point_b = result.nearest_points[1];
  d.direction =
      core > 1e-9 ? Eigen::Vector3d((d.point - *point_b) / core) : Eigen::Vector3d::Zero();
  return d;
}

SignedDistance ComputeSignedDistance(const BodyGeometry& body, const Eigen::Isometry3d& body_pose,
                                     const Geometry& obstacle,
                                     const Eigen::Isometry3d& obstacle_pose) {
  const double radius = body.shape.radius;
  fcl::DistanceResultd result;
  fcl::distance(body.core.fcl.get(), body_pose, obstacle.fcl.get(), obstacle_pose, PreciseRequest(),
                result);
  SignedDistance d;
  // Separated by more than rounding: FCL's distance and witness points are exact.
  if (result.min_distance > 1e-9) {
    d.distance = result.min_distance - radius;
    d.point = result.nearest_points[0];
    d.direction =
        UnitOr(result.nearest_points[0] - result.nearest_points[1], Eigen::Vector3d::Zero());
    return d;
  }
  // The core touches or enters the obstacle. The signed distance to a convex set is convex, so
  // along a segment core it has a single minimum: golden-section search on t ∈ [0, 1].
  const Eigen::Isometry3d to_obstacle = obstacle_pose.inverse() * body_pose;
  const double half = body.shape.kind == Shape::Kind::kCapsule ? 0.5 * body.shape.length : 0.0;
  auto at = [&](double t) {
    return Eigen::Vector3d(to_obstacle * Eigen::Vector3d(0, 0, (2 * t - 1) * half));
  };
  Eigen::Vector3d gradient;
  auto f = [&](double t) { return PointSignedDistance(obstacle.shape, at(t), &gradient); };
  double t = 0.5;
  if (half > 0.0) {
    constexpr double kInverseGolden = 0.6180339887498949;
    double lo = 0.0, hi = 1.0;
    double x1 = hi - kInverseGolden * (hi - lo), x2 = lo + kInverseGolden * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    while (hi - lo > 1e-12) {
      if (f1 <= f2) {
        hi = x2, x2 = x1, f2 = f1;
        x1 = hi - kInverseGolden * (hi - lo), f1 = f(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2;
        x2 = lo + kInverseGolden * (hi - lo), f2 = f(x2);
      }
    }
    t = 0.5 * (lo + hi);
    // The minimum may sit at an end point, which the interior search only approaches.
    for (double end : {0.0, 1.0}) {
      if (f(end) <= f(t)) t = end;
    }
  }
  d.distance = f(t) - radius;
  d.point = obstacle_pose * at(t);
  Eigen::Vector3d direction = gradient;
  if (half > 0.0) {
    // At a minimum on a ridge of the distance field (two faces equally near), the one-sided
    // gradients differ; translating the body moves the minimiser along the segment, and the
    // derivative is the blend of the two whose component along the segment vanishes (Danskin).
    const double eta = 1e-7;
    const Eigen::Vector3d along = to_obstacle.linear() * Eigen::Vector3d(0, 0, 2 * half);
    f(std::max(0.0, t - eta));
    const Eigen::Vector3d before = gradient;
    f(std::min(1.0, t + eta));
    const Eigen::Vector3d after = gradient;
    const double a = before.dot(along), b = after.dot(along);
    if (a < 0.0 && b > 0.0) {
      const double lambda = b / (b - a);
      direction = lambda * before + (1.0 - lambda) * after;
    }
  }
  d.direction = obstacle_pose.linear() * direction;
  return d;
}

}  // namespace manipopt
