// Dense collision check.
#include <manipopt/kinematics/collision_check.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inverse_kinematics.h>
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

// One configuration measured as the dense check measures each sample: bodies against obstacles
// (with meshes, the links that have them by their meshes), and the self-collision pairs. The
// workspace is kept between calls.
class ConfigurationMeter {
 public:
  ConfigurationMeter(const RobotModel& robot, const CollisionScene& scene)
      : robot_(robot), scene_(scene), tree_(CurrentTree(scene)), data_(robot) {
    for (const RobotBody& body : scene.bodies) {
      bool meshed = false;
      for (const RobotMesh& mesh : scene.meshes) meshed = meshed || mesh.link == body.link;
      if (!meshed) unmeshed_.push_back(body);
    }
  }
  const KinematicsData& data() const { return data_; }

  // The least clearance at q; `report` is told each candidate (distance, body, other).
  template <typename Report>
  double Measure(const Eigen::VectorXd& q, const Report& report) {
    ComputeForwardKinematics(robot_, q, &data_);
    const std::vector<RobotBody>& measured = scene_.meshes.empty() ? scene_.bodies : unmeshed_;
    int body = -1, obstacle = -1, mesh = -1, mesh_obstacle = -1;
    const double nearest =
        LeastClearance(robot_, data_, measured, scene_.obstacles, &body, &obstacle, tree_);
    double least = kAll;
    auto update = [&](double distance, const std::string& a, const std::string& b,
                      bool self = false) {
      least = std::min(least, distance);
      report(distance, a, b, self);
    };
    if (body >= 0) update(nearest, measured[body].name, scene_.obstacles[obstacle].name);
    if (!scene_.meshes.empty()) {
      const double nearest_mesh =
          LeastMeshClearance(robot_, data_, scene_.meshes, scene_.obstacles, &mesh, &mesh_obstacle);
      if (mesh >= 0) {
        update(nearest_mesh, scene_.meshes[mesh].name + " (mesh)",
               scene_.obstacles[mesh_obstacle].name);
      }
    }
    ComputePairClearances(robot_, data_, scene_.bodies, scene_.self_pairs, kAll, &pairs_);
    for (size_t k = 0; k < pairs_.size(); ++k) {
      update(pairs_[k].distance, scene_.bodies[scene_.self_pairs[k].first].name,
             scene_.bodies[scene_.self_pairs[k].second].name + " (self)", true);
    }
    return least;
  }

 private:
  static constexpr double kAll = std::numeric_limits<double>::infinity();
  const RobotModel& robot_;
  const CollisionScene& scene_;
  const ObstacleTree* tree_;
  KinematicsData data_;
  std::vector<RobotBody> unmeshed_;
  std::vector<PairClearance> pairs_;
};

}  // namespace

bool LineTouchesItself(const RobotModel& robot, const CollisionScene& scene,
                       const Eigen::VectorXd& from, const Eigen::VectorXd& to, int steps) {
  if (scene.self_pairs.empty()) return false;
  KinematicsData data(robot);
  std::vector<PairClearance> pairs;
  for (int k = 0; k <= steps; ++k) {
    ComputeForwardKinematics(robot, from + (to - from) * (static_cast<double>(k) / steps), &data);
    ComputePairClearances(robot, data, scene.bodies, scene.self_pairs, 0.0, &pairs);
    for (const PairClearance& pair : pairs) {
      if (pair.distance <= 0.0) return true;
    }
  }
  return false;
}

Eigen::VectorXd UnfoldedNearest(const RobotModel& robot, const CollisionScene& scene,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& start) {
  const Eigen::VectorXd near = WoundNearest(robot, q, start);
  if (!LineTouchesItself(robot, scene, start, near)) return near;
  constexpr double kTurn = 2.0 * Joint::kPi;
  for (int j = 0; j < near.size(); ++j) {
    const Joint& joint = robot.joints()[j];
    Eigen::VectorXd other = near;
    other[j] += near[j] > start[j] ? -kTurn : kTurn;
    if (!joint.is_revolute() || other[j] < joint.sampling_lower() ||
        other[j] > joint.sampling_upper()) {
      continue;
    }
    if (!LineTouchesItself(robot, scene, start, other)) return other;
  }
  return near;
}

ConfigurationClearance MeasureConfiguration(const RobotModel& robot, const CollisionScene& scene,
                                            const Eigen::VectorXd& q) {
  ConfigurationClearance result;
  ConfigurationMeter(robot, scene)
      .Measure(q,
               [&](double distance, const std::string& body, const std::string& other, bool self) {
                 if (distance < result.clearance) {
                   result.clearance = distance;
                   result.body = body;
                   result.other = other;
                 }
                 if (!self)
                   result.obstacle_clearance = std::min(result.obstacle_clearance, distance);
               });
  return result;
}

ClearanceCheck CheckClearance(const Trajectory& trajectory, const RobotModel& robot,
                              const CollisionScene& scene, const std::vector<double>& times,
                              double max_step, double max_samples) {
  ClearanceCheck check;
  ConfigurationMeter meter(robot, scene);
  const KinematicsData& data = meter.data();
  std::vector<Eigen::Vector3d> previous_points, points;
  Eigen::VectorXd q, v, a;
  // Least clearance at time t; updates the overall minimum.
  auto at = [&](double t) {
    trajectory.Evaluate(t, &q, &v, &a);
    ++check.samples;
    return meter.Measure(
        q, [&](double distance, const std::string& body, const std::string& other, bool) {
          if (distance < check.min_clearance) {
            check.min_clearance = distance;
            check.time = t;
            check.body = body;
            check.obstacle = other;
          }
        });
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
