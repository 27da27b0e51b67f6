// The broadphase: the tree finds every obstacle a brute-force scan finds within range, skips
// the far ones, and the clearances computed through it equal those of a scan.
#include <manipopt/kinematics/obstacle_tree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/self_collision.h>
#include "test_support.h"

namespace manipopt {
namespace {

Eigen::Isometry3d At(const Eigen::Vector3d& p) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = p;
  return pose;
}

// Spheres, boxes and capsules scattered over a 6 m cube around the robot, seeded.
std::vector<Obstacle> Clutter(int count, std::mt19937* rng) {
  UniformReal coordinate(-3.0, 3.0), size(0.02, 0.3);
  std::vector<Obstacle> obstacles;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p(coordinate(*rng), coordinate(*rng), coordinate(*rng));
    const Shape shape = i % 3 == 0 ? Shape::Sphere(size(*rng))
                        : i % 3 == 1
                            ? Shape::Box(Eigen::Vector3d(size(*rng), size(*rng), size(*rng)))
                            : Shape::Capsule(size(*rng), 2 * size(*rng));
    obstacles.emplace_back("o" + std::to_string(i), shape, At(p));
  }
  return obstacles;
}

TEST(ObstacleTreeTest, FindsEveryObstacleWithinRangeAndSkipsFarOnes) {
  std::mt19937 rng(5);
  const std::vector<Obstacle> obstacles = Clutter(500, &rng);
  const ObstacleTree tree(obstacles);
  ASSERT_EQ(tree.size(), 500);
  UniformReal coordinate(-3.5, 3.5);
  long visited = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d centre(coordinate(rng), coordinate(rng), coordinate(rng));
    // Negative cutoffs too: a body deep inside an obstacle (the case a box around the spheres
    // themselves would miss).
    const double radius = 0.1, cutoff = std::array<double, 3>{0.05, 0.5, -0.15}[trial % 3];
    std::set<int> found;
    tree.Query(centre, radius, cutoff, [&](int o) {
      found.insert(o);
      return cutoff;
    });
    visited += static_cast<long>(found.size());
    for (size_t o = 0; o < obstacles.size(); ++o) {
      const double gap =
          (centre - obstacles[o].pose.translation()).norm() - radius - obstacles[o].bounding_radius;
      if (gap <= cutoff) {
        EXPECT_TRUE(found.count(static_cast<int>(o))) << trial << " " << o;
      }
    }
  }
  EXPECT_LT(visited, 200L * 500 / 10);  // far fewer than a scan of every obstacle
}

TEST(ObstacleTreeTest, EmptyAndShrinkingCutoffQueries) {
  const ObstacleTree empty{std::vector<Obstacle>{}};
  int calls = 0;
  empty.Query(Eigen::Vector3d::Zero(), 1.0, INFINITY, [&](int) {
    ++calls;
    return double(INFINITY);
  });
  EXPECT_EQ(calls, 0);
  // A cutoff that drops to −inf after the first visit ends the query with that first leaf.
  std::mt19937 rng(6);
  const std::vector<Obstacle> obstacles = Clutter(100, &rng);
  const ObstacleTree tree(obstacles);
  tree.Query(Eigen::Vector3d::Zero(), 0.1, INFINITY, [&](int) {
    ++calls;
    return -double(INFINITY);
  });
  EXPECT_GE(calls, 1);
  EXPECT_LE(calls, 4);  // the leaf size
  // A pose that is not finite leaves nothing indexed (the clearance functions then scan).
  std::vector<Obstacle> broken = obstacles;
  broken.emplace_back("nan", Shape::Sphere(0.1), At(Eigen::Vector3d(NAN, 0.0, 0.0)));
  EXPECT_EQ(ObstacleTree(broken).size(), -1);
}

TEST(ObstacleTreeTest, ClearancesThroughTheTreeEqualAScan) {
  const RobotModel robot = test::LoadRobot("ur10");
  const std::vector<RobotBody> bodies = BodiesFromUrdf(robot, test::LoadGeometry(robot, "ur10"));
  ASSERT_FALSE(bodies.empty());
  std::mt19937 rng(7);
  std::vector<Obstacle> obstacles = Clutter(300, &rng);
  const ObstacleTree tree(obstacles);
  KinematicsData data(robot);
  std::vector<BodyClearance> scanned, indexed;
  for (int trial = 0; trial < 40; ++trial) {
    ComputeForwardKinematics(robot, test::RandomConfiguration(robot, &rng), &data);
    for (double range : {0.05, 0.5, double(INFINITY)}) {
      ComputeClearances(robot, data, bodies, obstacles, range, &scanned);
      ComputeClearances(robot, data, bodies, obstacles, range, &indexed, &tree);
      for (size_t b = 0; b < bodies.size(); ++b) {
        EXPECT_EQ(indexed[b].distance, scanned[b].distance) << trial << " " << range;
        EXPECT_EQ(indexed[b].obstacle, scanned[b].obstacle);
      }
    }
    int body_a, obstacle_a, body_b, obstacle_b;
    const double least = LeastClearance(robot, data, bodies, obstacles, &body_a, &obstacle_a);
    EXPECT_EQ(LeastClearance(robot, data, bodies, obstacles, &body_b, &obstacle_b, &tree), least);
    EXPECT_EQ(body_b, body_a);
    EXPECT_EQ(obstacle_b, obstacle_a);
  }
  // Each body's three nearest: through the tree, as a scan, and as a sort of every distance.
  for (int trial = 0; trial < 10; ++trial) {
    ComputeForwardKinematics(robot, test::RandomConfiguration(robot, &rng), &data);
    for (double range : {0.05, 0.5, double(INFINITY)}) {
      ComputeNearestClearances(robot, data, bodies, obstacles, range, 3, &scanned);
      ComputeNearestClearances(robot, data, bodies, obstacles, range, 3, &indexed, &tree);
      ASSERT_EQ(scanned.size(), 3 * bodies.size());
      for (size_t b = 0; b < bodies.size(); ++b) {
        std::vector<double> all;
        for (const Obstacle& o : obstacles) {
          const double d =
              ComputeSignedDistance(bodies[b].geometry, BodyPose(robot, data, bodies[b]),
                                    o.geometry, o.pose)
                  .distance;
          if (d <= range) all.push_back(d);
        }
        std::sort(all.begin(), all.end());
        for (size_t k = 0; k < 3; ++k) {
          const double expected = k < all.size() ? all[k] : double(INFINITY);
          EXPECT_EQ(indexed[3 * b + k].distance, scanned[3 * b + k].distance);
          if (std::isinf(expected)) {
            EXPECT_EQ(scanned[3 * b + k].distance, expected) << trial << " body " << b;
          } else {
            EXPECT_NEAR(scanned[3 * b + k].distance, expected, 1e-12)
                << trial << " " << range << " body " << b << " k " << k;
          }
        }
      }
    }
  }
  // A tree over another list (stale after an edit) is not used: the scan's answer still comes.
  obstacles.emplace_back("near", Shape::Sphere(0.2), At(Eigen::Vector3d(0.0, 0.0, 0.5)));
  ComputeForwardKinematics(robot, Eigen::VectorXd::Zero(6), &data);
  ComputeClearances(robot, data, bodies, obstacles, INFINITY, &scanned);
  ComputeClearances(robot, data, bodies, obstacles, INFINITY, &indexed, &tree);
  for (size_t b = 0; b < bodies.size(); ++b) EXPECT_EQ(indexed[b].distance, scanned[b].distance);
}

TEST(ObstacleTreeTest, TheEarlyExitChecksAgreeWithTheClearances) {
  // What a sampling planner asks: every body farther than `needed`, and no pair touching. The
  // early-exit tests say what the full clearances say, with or without the tree and whichever
  // body they are told to try first.
  const RobotModel robot = test::LoadRobot("panda");
  const std::vector<RobotBody> bodies = BodiesFromUrdf(robot, test::LoadGeometry(robot, "panda"));
  const std::vector<std::pair<int, int>> pairs = SampleSelfCollisionPairs(robot, bodies).bodies;
  ASSERT_FALSE(pairs.empty());
  std::mt19937 rng(8);
  UniformReal coordinate(-0.8, 0.8), size(0.005, 0.03);
  std::vector<Obstacle> obstacles;
  while (obstacles.size() < 150) {  // 100 or more: the tree is used
    // One draw per statement: the order of a call's arguments differs between compilers.
    const double x = coordinate(rng), y = coordinate(rng), z = coordinate(rng) + 0.5;
    const double radius = size(rng);
    // Away from the column of the first links, which no configuration moves out of a sphere.
    if (std::hypot(x, y) < 0.3) continue;
    obstacles.emplace_back("o" + std::to_string(obstacles.size()), Shape::Sphere(radius),
                           At({x, y, z}));
  }
  const ObstacleTree tree(obstacles);
  KinematicsData data(robot);
  std::vector<PairClearance> pair_clearances;
  int clear = 0, blocked = 0, apart = 0, touching = 0, hint = 0;
  for (int trial = 0; trial < 300; ++trial) {
    ComputeForwardKinematics(robot, test::RandomConfiguration(robot, &rng), &data);
    int body, obstacle;
    const double least = LeastClearance(robot, data, bodies, obstacles, &body, &obstacle);
    for (double needed : {0.0, 0.02, 0.1}) {
      const bool expected = least > needed;
      EXPECT_EQ(ClearOfObstacles(robot, data, bodies, obstacles, needed), expected) << trial;
      EXPECT_EQ(ClearOfObstacles(robot, data, bodies, obstacles, needed, &tree), expected);
      EXPECT_EQ(ClearOfObstacles(robot, data, bodies, obstacles, needed, &tree, &hint), expected);
      ASSERT_GE(hint, 0);
      ASSERT_LT(hint, static_cast<int>(bodies.size()));
      (expected ? clear : blocked) += 1;
    }
    ComputePairClearances(robot, data, bodies, pairs, 0.0, &pair_clearances);
    bool all_apart = true;
    for (const PairClearance& c : pair_clearances) all_apart = all_apart && c.distance > 0.0;
    EXPECT_EQ(PairsApart(robot, data, bodies, pairs), all_apart) << trial;
    (all_apart ? apart : touching) += 1;
  }
  // Both answers were seen, so each comparison could have failed.
  EXPECT_GT(clear, 50);
  EXPECT_GT(blocked, 50);
  EXPECT_GT(apart, 20);
  EXPECT_GT(touching, 5);
}

}  // namespace
}  // namespace manipopt
