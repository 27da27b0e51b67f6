// Default self-collision pairs by sampling.
#include <manipopt/kinematics/self_collision.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/kinematics.h>

namespace manipopt {

void AppendBodyPairs(const std::vector<RobotBody>& bodies, int link_a, int link_b,
                     std::vector<std::pair<int, int>>* pairs) {
  for (size_t i = 0; i < bodies.size(); ++i) {
    for (size_t j = 0; j < bodies.size(); ++j) {
      if (bodies[i].link == link_a && bodies[j].link == link_b) {
        pairs->emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
  }
}

SelfCollisionPairs SampleSelfCollisionPairs(const RobotModel& robot,
                                            const std::vector<RobotBody>& bodies,
                                            const SelfCollisionSampling& sampling) {
  // The candidates: links with bodies, moved by joints at least two apart (adjacent links
  // touch at their joint by construction).
  std::vector<int> linked;
  for (const RobotBody& body : bodies) linked.push_back(body.link);
  std::sort(linked.begin(), linked.end());
  linked.erase(std::unique(linked.begin(), linked.end()), linked.end());
  struct Candidate {
    int a, b;
    std::vector<std::pair<int, int>> bodies;
    double nearest = INFINITY;
    int touching = 0;
  };
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < linked.size(); ++i) {
    for (size_t k = i + 1; k < linked.size(); ++k) {
      const int a = linked[i], b = linked[k];
      if (std::abs(robot.links()[a].joint - robot.links()[b].joint) < 2) continue;
      Candidate c{a, b, {}};
      AppendBodyPairs(bodies, a, b, &c.bodies);
      candidates.push_back(std::move(c));
    }
  }
  std::vector<std::pair<int, int>> all;
  for (const Candidate& c : candidates) all.insert(all.end(), c.bodies.begin(), c.bodies.end());

  const int n = robot.num_joints();
  std::mt19937 generator(sampling.seed);
  KinematicsData data(robot);
  std::vector<PairClearance> clearances;
  Eigen::VectorXd q(n);
  for (int s = 0; s < sampling.samples && !all.empty(); ++s) {
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot.joints()[j];
      q[j] = UniformReal(joint.sampling_lower(), joint.sampling_upper())(generator);
    }
    ComputeForwardKinematics(robot, q, &data);
    ComputePairClearances(robot, data, bodies, all, sampling.never_near, &clearances);
    size_t next = 0;
    for (Candidate& c : candidates) {
      double least = INFINITY;
      for (size_t k = 0; k < c.bodies.size(); ++k)
        least = std::min(least, clearances[next++].distance);
      c.nearest = std::min(c.nearest, least);
      c.touching += least <= 0.0;
    }
  }
  // The robot's zero configuration (clamped into the limits), as MoveIt's "default" rule: a
  // pair that touches there overlaps by the bodies' fit, not by a motion.
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int j = 0; j < n; ++j) {
    zero[j] =
        std::clamp(0.0, robot.joints()[j].sampling_lower(), robot.joints()[j].sampling_upper());
  }
  ComputeForwardKinematics(robot, zero, &data);
  ComputePairClearances(robot, data, bodies, all, 0.0, &clearances);
  std::vector<bool> at_zero;
  for (size_t next = 0, k = 0; k < candidates.size(); ++k) {
    bool touching = false;
    for (size_t b = 0; b < candidates[k].bodies.size(); ++b) {
      touching = touching || clearances[next++].distance <= 0.0;
    }
    at_zero.push_back(touching);
  }
  SelfCollisionPairs chosen;
  for (size_t k = 0; k < candidates.size(); ++k) {
    const Candidate& c = candidates[k];
    if (at_zero[k]) {
      ++chosen.touching_at_zero;
    } else if (!(c.nearest <= sampling.never_near)) {
      ++chosen.never_near;
    } else if (c.touching == sampling.samples) {
      ++chosen.always_touching;
    } else {
      chosen.links.emplace_back(c.a, c.b);
      chosen.bodies.insert(chosen.bodies.end(), c.bodies.begin(), c.bodies.end());
    }
  }
  return chosen;
}

const std::vector<std::pair<int, int>>& SampledSelfPairs(const RobotModel& robot,
                                                         const RobotGeometry& geometry) {
  RobotGeometry::Derived& derived = geometry.derived();
  std::call_once(derived.self_pairs_once, [&] {
    derived.self_pairs = SampleSelfCollisionPairs(robot, BodiesFromUrdf(robot, geometry)).links;
  });
  return derived.self_pairs;
}

}  // namespace manipopt
