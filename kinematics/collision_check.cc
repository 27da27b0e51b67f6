// Dense collision check.
#include <manipopt/kinematics/collision_check.h>

#include <algorithm>
#include <cmath>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>

namespace manipopt {
namespace {

// The points whose motion bounds a body's motion: its centre, or its core's end points.
void KeyPoints(const RobotModel& robot, const KinematicsData& data, const CollisionScene& scene,
               std::vector<Eigen::Vector3d>* points) {
  points->clear();
  for (const RobotBody& body : scene.bodies) {
    const Eigen::Isometry3d pose = BodyPose(robot, data, body);
    const double half =
        body.geometry.shape.kind == Shape::Kind::kCapsule ? 0.5 * body.geometry.shape.length : 0.0;
    points->push_back(pose * Eigen::Vector3d(0, 0, -half));
    points->push_back(pose * Eigen::Vector3d(0, 0, half));
  }
}

}  // namespace

ClearanceCheck CheckClearance(const Trajectory& trajectory, const RobotModel& robot,
                              const CollisionScene& scene, const std::vector<double>& times,
                              double max_step, double max_samples) {
  ClearanceCheck check;
  const ObstacleTree* tree = CurrentTree(scene);
  // With meshes, the links that have them are measured by them; the other links by bodies.
  std::vector<RobotBody> unmeshed;
  for (const RobotBody& body : scene.bodies) {
    bool meshed = false;
    for (const RobotMesh& mesh : scene.meshes) meshed = meshed || mesh.link == body.link;
    if (!meshed) unmeshed.push_back(body);
  }
  const std::vector<RobotBody>& measured = scene.meshes.empty() ? scene.bodies : unmeshed;
  KinematicsData data(robot);
  std::vector<PairClearance> pairs;
  std::vector<Eigen::Vector3d> previous_points, points;
  Eigen::VectorXd q, v, a;
  constexpr double kAll = std::numeric_limits<double>::infinity();
  // Least clearance at time t; updates the overall minimum.
  auto at = [&](double t) {
    trajectory.Evaluate(t, &q, &v, &a);
    ComputeForwardKinematics(robot, q, &data);
    int body = -1, obstacle = -1, mesh = -1, mesh_obstacle = -1;
    const double nearest =
        LeastClearance(robot, data, measured, scene.obstacles, &body, &obstacle, tree);
    const double nearest_mesh =
        scene.meshes.empty()
            ? kAll
            : LeastMeshClearance(robot, data, scene.meshes, scene.obstacles, &mesh, &mesh_obstacle);
    ++check.samples;
    double least = kAll;
    auto update = [&](double distance, const std::string& body, const std::string& other) {
      least = std::min(least, distance);
      if (distance < check.min_clearance) {
        check.min_clearance = distance;
        check.time = t;
        check.body = body;
        check.obstacle = other;
      }
    };
    if (body >= 0) update(nearest, measured[body].name, scene.obstacles[obstacle].name);
    if (mesh >= 0) {
      update(nearest_mesh, scene.meshes[mesh].name + " (mesh)",
             scene.obstacles[mesh_obstacle].name);
    }
    ComputePairClearances(robot, data, scene.bodies, scene.self_pairs, kAll, &pairs);
    for (size_t k = 0; k < pairs.size(); ++k) {
      update(pairs[k].distance, scene.bodies[scene.self_pairs[k].first].name,
             scene.bodies[scene.self_pairs[k].second].name + " (self)");
    }
    return least;
  };
  for (size_t k = 0; k < times.size(); ++k) {
    check.at_times.push_back(at(times[k]));
    KeyPoints(robot, data, scene, &points);
    if (k > 0) {
      double chord = 0.0;
      for (size_t i = 0; i < points.size(); ++i) {
        chord = std::max(chord, (points[i] - previous_points[i]).norm());
      }
      const double pieces = std::ceil(chord / max_step);
      // A pathological trajectory must neither stall the check nor pass it unchecked: past the
      // budget the sub-steps stop and the check says so (the collision requirement then fails);
      // the samples at `times` are still taken, for the outputs' clearance column.
      if (check.complete && !(check.samples + pieces <= max_samples)) {
        check.complete = false;
        check.incomplete_at = times[k - 1];
      }
      for (int i = 1; check.complete && i < pieces; ++i) {
        at(times[k - 1] + (times[k] - times[k - 1]) * i / pieces);
      }
      // `at` moved `data` on: the key points of times[k] are still in `points`.
    }
    previous_points.swap(points);
  }
  return check;
}

}  // namespace manipopt
