// Robot bodies, obstacles and clearances.
#include <manipopt/kinematics/collision_model.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

// A geometry read for another model would index past its links.
void CheckGeometryFits(const RobotModel& model, const RobotGeometry& geometry) {
  if (geometry.links.size() != model.links().size()) {
    throw Error("the robot geometry has " + std::to_string(geometry.links.size()) +
                " links, the model '" + model.name() + "' " + std::to_string(model.links().size()) +
                ": read it for this model");
  }
}

}  // namespace

RobotBody::RobotBody(std::string body_name, int body_link, const Eigen::Isometry3d& body_origin,
                     const Shape& shape)
    : name(std::move(body_name)),
      link(body_link),
      origin(body_origin),
      geometry(shape),
      bounding_radius(shape.BoundingRadius()) {}

Obstacle::Obstacle(std::string obstacle_name, const Shape& shape, const Eigen::Isometry3d& at,
                   int part_of)
    : name(std::move(obstacle_name)),
      group(part_of),
      pose(at),
      pose_inverse(at.inverse()),
      geometry(shape),
      bounding_radius(shape.BoundingRadius()) {}

RobotMesh::RobotMesh(std::string mesh_name, int mesh_link, std::shared_ptr<const TriangleMesh> m)
    : name(std::move(mesh_name)), link(mesh_link), mesh(std::move(m)) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  for (const std::array<int, 3>& t : mesh->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(mesh->vertices, triangles);
  model->endModel();
  bvh = model;
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh->vertices) box.extend(v);
  centre = box.center();
  radius = 0.0;
  for (const Eigen::Vector3d& v : mesh->vertices) radius = std::max(radius, (v - centre).norm());
}

std::vector<RobotMesh> MeshesFromUrdf(const RobotModel& model, const RobotGeometry& geometry,
                                      const std::vector<std::string>& ignore_links) {
  CheckGeometryFits(model, geometry);
  std::vector<RobotMesh> meshes;
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Link& link = model.links()[l];
    const std::vector<LinkMesh>& link_meshes = geometry.links[l].meshes;
    if (link_meshes.empty() || link.joint < 0 ||
        std::find(ignore_links.begin(), ignore_links.end(), link.name) != ignore_links.end()) {
      continue;
    }
    // One hierarchy per link over all its meshes.
    auto all = std::make_shared<TriangleMesh>();
    for (const LinkMesh& m : link_meshes) {
      const int offset = static_cast<int>(all->vertices.size());
      all->vertices.insert(all->vertices.end(), m.mesh->vertices.begin(), m.mesh->vertices.end());
      for (std::array<int, 3> t : m.mesh->triangles) {
        for (int& v : t) v += offset;
        all->triangles.push_back(t);
      }
    }
    meshes.emplace_back(link.name, static_cast<int>(l), all);
  }
  return meshes;
}

double LeastMeshClearance(const RobotModel& model, const KinematicsData& data,
                          const std::vector<RobotMesh>& meshes,
                          const std::vector<Obstacle>& obstacles, int* mesh, int* obstacle) {
  double least = std::numeric_limits<double>::infinity();
  *mesh = *obstacle = -1;
  fcl::DistanceRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  for (size_t m = 0; m < meshes.size(); ++m) {
    const Eigen::Isometry3d pose = LinkPose(model, data, meshes[m].link);
    const Eigen::Vector3d centre = pose * meshes[m].centre;
    for (size_t o = 0; o < obstacles.size(); ++o) {
      const Obstacle& ob = obstacles[o];
      if ((centre - ob.pose.translation()).norm() - meshes[m].radius - ob.bounding_radius > least) {
        continue;
      }
      fcl::DistanceResultd result;
      fcl::distance(meshes[m].bvh.get(), pose, ob.geometry.fcl.get(), ob.pose, request, result);
      double d = result.min_distance;
      if (!(d > 1e-9)) {
        // In contact: the depth of the deepest vertex inside (FCL gives no depth for meshes).
        d = 0.0;
        Eigen::Vector3d unused;
        for (const Eigen::Vector3d& v : meshes[m].mesh->vertices) {
          d = std::min(
              d, PointSignedDistance(ob.geometry.shape, ob.pose_inverse * (pose * v), &unused));
        }
      }
      if (d < least) {
        least = d;
        *mesh = static_cast<int>(m);
        *obstacle = static_cast<int>(o);
      }
    }
  }
  return least;
}

std::vector<RobotBody> BodiesFromUrdf(const RobotModel& model, const RobotGeometry& geometry,
                                      const std::vector<std::string>& ignore_links,
                                      bool fixed_to_base) {
  CheckGeometryFits(model, geometry);
  std::vector<RobotBody> bodies;
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Link& link = model.links()[l];
    if (std::find(ignore_links.begin(), ignore_links.end(), link.name) != ignore_links.end() ||
        (link.joint < 0 && !fixed_to_base)) {
      continue;
    }
    const std::vector<CollisionPrimitive>& collisions = geometry.links[l].collisions;
    for (size_t k = 0; k < collisions.size(); ++k) {
      const std::string name =
          collisions.size() == 1 ? link.name : link.name + "/" + std::to_string(k);
      bodies.emplace_back(name, static_cast<int>(l), collisions[k].origin, collisions[k].shape);
    }
  }
  return bodies;
}

// f, the obstacle's point distance, is convex along the core (the obstacle is convex), so it lies
// above its tangent lines at the core's ends; the bound is where they meet, or an end where f
// rises or falls along the whole core.
double DistanceLowerBound(const RobotBody& body, const Eigen::Isometry3d& pose,
                          const Obstacle& obstacle) {
  const Shape& shape = body.geometry.shape;
  const Shape& other = obstacle.geometry.shape;
  Eigen::Vector3d g0, g1;
  if (shape.kind != Shape::Kind::kCapsule) {
    return PointSignedDistance(other, obstacle.pose_inverse * pose.translation(), &g0) -
           shape.radius;
  }
  const Eigen::Isometry3d to_obstacle = obstacle.pose_inverse * pose;
  const Eigen::Vector3d half = to_obstacle.linear().col(2) * (0.5 * shape.length);
  const Eigen::Vector3d a = to_obstacle.translation() - half, b = to_obstacle.translation() + half;
  const double f0 = PointSignedDistance(other, a, &g0), f1 = PointSignedDistance(other, b, &g1);
  const double s0 = g0.dot(b - a), s1 = g1.dot(b - a);  // slopes in t ∈ [0, 1] at the ends
  double least;
  if (s0 >= 0.0) {
    least = f0;
  } else if (s1 <= 0.0) {
    least = f1;
  } else {
    const double t = std::clamp((f1 - s1 - f0) / (s0 - s1), 0.0, 1.0);
    least = std::max(f0 + s0 * t, f1 + s1 * (t - 1.0));
  }
  // Less a margin for the rounding of f against FCL's exact distance.
  return least - shape.radius - 1e-9;
}

const ObstacleTree* CurrentTree(const CollisionScene& scene) {
  return scene.obstacle_tree.Indexes(scene.obstacles) ? &scene.obstacle_tree : nullptr;
}

Eigen::Isometry3d BodyPose(const RobotModel& model, const KinematicsData& data,
                           const RobotBody& body) {
  return LinkPose(model, data, body.link) * body.origin;
}

namespace {

// Below this many obstacles a scan is cheaper than the tree's node tests
// (manipopt_bench_kinematics, BM_ur10_Clearances_*: 980 against 1366 ns at 40 obstacles,
// 4.2 against 2.2 µs at 300, 43 against 3.8 µs at 3000).
constexpr int kTreeFrom = 100;

// Calls visit(o) for the obstacles that may lie within the cutoff of a body (centre, radius):
// those the tree finds when it indexes these obstacles (and there are many), else every one.
// visit returns the cutoff for the rest.
template <typename Visit>
void ForNearbyObstacles(const std::vector<Obstacle>& obstacles, const ObstacleTree* tree,
                        const Eigen::Vector3d& centre, double radius, double cutoff, Visit visit) {
  if (tree && tree->size() == static_cast<int>(obstacles.size()) && tree->size() >= kTreeFrom) {
    tree->Query(centre, radius, cutoff, visit);
    return;
  }
  for (size_t o = 0; o < obstacles.size(); ++o) visit(static_cast<int>(o));
}

}  // namespace

void ComputeClearances(const RobotModel& model, const KinematicsData& data,
                       const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                       double range, std::vector<BodyClearance>* clearances,
                       const ObstacleTree* tree) {
  ComputeNearestClearances(model, data, bodies, obstacles, range, 1, clearances, tree);
}

void ComputeNearestClearances(const RobotModel& model, const KinematicsData& data,
                              const std::vector<RobotBody>& bodies,
                              const std::vector<Obstacle>& obstacles, double range, int per_body,
                              std::vector<BodyClearance>* clearances, const ObstacleTree* tree) {
  const size_t k_max = static_cast<size_t>(std::max(per_body, 1));
  clearances->assign(bodies.size() * k_max, BodyClearance());
  for (size_t b = 0; b < bodies.size(); ++b) {
    const RobotBody& body = bodies[b];
    const Eigen::Isometry3d pose = BodyPose(model, data, body);
    const double body_radius = body.bounding_radius;
    // The body's slots, kept in ascending distance; the last one bounds what can still enter.
    BodyClearance* kept = clearances->data() + b * k_max;
    auto cutoff = [&] { return std::min(range, kept[k_max - 1].distance); };
    auto kept_group = [&](size_t slot) {
      const int o = kept[slot].obstacle;
      return obstacles[o].group >= 0 ? obstacles[o].group : -2 - o;
    };
    ForNearbyObstacles(obstacles, tree, pose.translation(), body_radius, range, [&](int o) {
      const Obstacle& obstacle = obstacles[o];
      // Two bounds from below before the exact query: bounding spheres, then (tighter) the
      // tangent bound from the core's ends.
      const double spheres = (pose.translation() - obstacle.pose.translation()).norm() -
                             body_radius - obstacle.bounding_radius;
      if (spheres > cutoff() || DistanceLowerBound(body, pose, obstacle) > cutoff()) {
        return cutoff();
      }
      const SignedDistance d =
          ComputeSignedDistance(body.geometry, pose, obstacle.geometry, obstacle.pose);
      // One slot per obstacle: a part replaces its obstacle's slot only when it is nearer.
      const int group = obstacle.group >= 0 ? obstacle.group : -2 - o;
      size_t slot = 0;
      while (slot < k_max && !(kept[slot].obstacle >= 0 && kept_group(slot) == group)) ++slot;
      if (slot == k_max) slot = k_max - 1;  // a new obstacle: it may take the farthest slot
      if (!(d.distance < kept[slot].distance)) return cutoff();
      for (; slot > 0 && d.distance < kept[slot - 1].distance; --slot) kept[slot] = kept[slot - 1];
      kept[slot].distance = d.distance;
      kept[slot].obstacle = o;
      kept[slot].point = d.point;
      kept[slot].direction = d.direction;
      return cutoff();
    });
  }
}

double LeastClearance(const RobotModel& model, const KinematicsData& data,
                      const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                      int* body, int* obstacle, const ObstacleTree* tree) {
  double least = std::numeric_limits<double>::infinity();
  *body = *obstacle = -1;
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Eigen::Isometry3d pose = BodyPose(model, data, bodies[b]);
    const double body_radius = bodies[b].bounding_radius;
    ForNearbyObstacles(obstacles, tree, pose.translation(), body_radius, least, [&](int o) {
      const Obstacle& ob = obstacles[o];
      if ((pose.translation() - ob.pose.translation()).norm() - body_radius - ob.bounding_radius >
              least ||
          DistanceLowerBound(bodies[b], pose, ob) > least) {
        return least;
      }
      const double d =
          ComputeSignedDistance(bodies[b].geometry, pose, ob.geometry, ob.pose).distance;
      if (d < least) {
        least = d;
        *body = static_cast<int>(b);
        *obstacle = o;
      }
      return least;
    });
  }
  return least;
}

bool ClearOfObstacles(const RobotModel& model, const KinematicsData& data,
                      const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                      double needed, const ObstacleTree* tree, int* first_try) {
  const int count = static_cast<int>(bodies.size());
  const int first = first_try && *first_try >= 0 && *first_try < count ? *first_try : 0;
  bool clear = true;
  for (int k = 0; clear && k < count; ++k) {
    const int b = (first + k) % count;  // from the hinted body on, round to the one before it
    const RobotBody& body = bodies[b];
    const Eigen::Isometry3d pose = BodyPose(model, data, body);
    // A cutoff of -inf ends the tree's query once one obstacle is too near.
    ForNearbyObstacles(
        obstacles, tree, pose.translation(), body.bounding_radius, needed, [&](int o) {
          if (!clear) return -std::numeric_limits<double>::infinity();
          const Obstacle& ob = obstacles[o];
          if ((pose.translation() - ob.pose.translation()).norm() - body.bounding_radius -
                      ob.bounding_radius >
                  needed ||
              DistanceLowerBound(body, pose, ob) > needed) {
            return needed;
          }
          clear =
              ComputeSignedDistance(body.geometry, pose, ob.geometry, ob.pose).distance > needed;
          return clear ? needed : -std::numeric_limits<double>::infinity();
        });
    if (!clear && first_try) *first_try = b;
  }
  return clear;
}

bool PairsApart(const RobotModel& model, const KinematicsData& data,
                const std::vector<RobotBody>& bodies,
                const std::vector<std::pair<int, int>>& pairs) {
  if (pairs.empty()) return true;
  // Each body's pose once, not once per pair (a body is in many pairs); the thread's workspace.
  thread_local std::vector<Eigen::Isometry3d> poses;
  poses.resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) poses[i] = BodyPose(model, data, bodies[i]);
  Eigen::Vector3d point_b;
  for (const auto& [first, second] : pairs) {
    const RobotBody& a = bodies[first];
    const RobotBody& b = bodies[second];
    if ((poses[first].translation() - poses[second].translation()).norm() >
        a.bounding_radius + b.bounding_radius) {
      continue;
    }
    if (!(ComputeBodyDistance(a.geometry, poses[first], b.geometry, poses[second], &point_b)
              .distance > 0.0)) {
      return false;
    }
  }
  return true;
}

void ComputePairClearances(const RobotModel& model, const KinematicsData& data,
                           const std::vector<RobotBody>& bodies,
                           const std::vector<std::pair<int, int>>& pairs, double range,
                           std::vector<PairClearance>* clearances) {
  clearances->assign(pairs.size(), PairClearance());
  if (pairs.empty()) return;
  // Each body's pose once, not once per pair (a body is in many pairs). The workspace is the
  // thread's, grown once and reused.
  thread_local std::vector<Eigen::Isometry3d> poses;
  poses.resize(bodies.size());
  for (size_t i = 0; i < bodies.size(); ++i) poses[i] = BodyPose(model, data, bodies[i]);
  for (size_t k = 0; k < pairs.size(); ++k) {
    const RobotBody& a = bodies[pairs[k].first];
    const RobotBody& b = bodies[pairs[k].second];
    const Eigen::Isometry3d& pose_a = poses[pairs[k].first];
    const Eigen::Isometry3d& pose_b = poses[pairs[k].second];
    const double spheres = (pose_a.translation() - pose_b.translation()).norm() -
                           a.bounding_radius - b.bounding_radius;
    if (spheres > range) continue;
    PairClearance& c = (*clearances)[k];
    const SignedDistance d =
        ComputeBodyDistance(a.geometry, pose_a, b.geometry, pose_b, &c.point_b);
    c.distance = d.distance;
    c.point_a = d.point;
    c.direction = d.direction;
  }
}

}  // namespace manipopt
