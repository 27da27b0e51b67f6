// Robot bodies, obstacles and clearances.
#include "kinematics/collision_model.h"

#include <cmath>

namespace manipopt {

RobotBody::RobotBody(std::string body_name, int body_link, const Eigen::Isometry3d& body_origin,
                     const Shape& shape)
    : name(std::move(body_name)), link(body_link), origin(body_origin), geometry(shape) {}

Obstacle::Obstacle(std::string obstacle_name, const Shape& shape, const Eigen::Isometry3d& at)
    : name(std::move(obstacle_name)), pose(at), geometry(shape) {}

std::vector<RobotBody> BodiesFromUrdf(const RobotModel& model) {
  std::vector<RobotBody> bodies;
  for (size_t l = 0; l < model.links().size(); ++l) {
    const Link& link = model.links()[l];
    for (size_t k = 0; k < link.collisions.size(); ++k) {
      const std::string name =
          link.collisions.size() == 1 ? link.name : link.name + "/" + std::to_string(k);
      bodies.emplace_back(name, static_cast<int>(l), link.collisions[k].origin,
                          link.collisions[k].shape);
    }
  }
  return bodies;
}

Eigen::Isometry3d BodyPose(const RobotModel& model, const KinematicsData& data,
                           const RobotBody& body) {
  return LinkPose(model, data, body.link) * body.origin;
}

void ComputeClearances(const RobotModel& model, const KinematicsData& data,
                       const std::vector<RobotBody>& bodies,
                       const std::vector<Obstacle>& obstacles, double range,
                       std::vector<BodyClearance>* clearances) {
  clearances->assign(bodies.size(), BodyClearance());
  for (size_t b = 0; b < bodies.size(); ++b) {
    const RobotBody& body = bodies[b];
    const Eigen::Isometry3d pose = BodyPose(model, data, body);
    const double body_radius = body.geometry.shape.BoundingRadius();
    BodyClearance& best = (*clearances)[b];
    for (size_t o = 0; o < obstacles.size(); ++o) {
      const Obstacle& obstacle = obstacles[o];
      // Bounding spheres give a lower bound on the distance: skip what cannot be in range.
      const double lower_bound = (pose.translation() - obstacle.pose.translation()).norm() -
                                 body_radius - obstacle.geometry.shape.BoundingRadius();
      if (lower_bound > range || lower_bound > best.distance) continue;
      const SignedDistance d =
          ComputeSignedDistance(body.geometry, pose, obstacle.geometry, obstacle.pose);
      if (d.distance < best.distance) {
        best.distance = d.distance;
        best.obstacle = static_cast<int>(o);
        best.point = d.point;
        best.direction = d.direction;
      }
    }
  }
}

}  // namespace manipopt
