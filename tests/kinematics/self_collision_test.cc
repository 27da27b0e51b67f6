// The sampled self-collision pairs of the bundled robots, and what the default check catches.
#include <manipopt/kinematics/self_collision.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>

#include "test_support.h"

namespace manipopt {
namespace {

bool HasPair(const RobotModel& robot, const SelfCollisionPairs& pairs, const std::string& a,
             const std::string& b) {
  const std::pair<int, int> wanted(robot.LinkIndex(a), robot.LinkIndex(b));
  return std::find(pairs.links.begin(), pairs.links.end(), wanted) != pairs.links.end();
}

TEST(SelfCollisionTest, PairsAreTwoJointsApartMeetSomewhereAndAreTheSameEveryTime) {
  for (const auto& [stem, tip] : std::vector<std::pair<std::string, std::string>>{
           {"panda", "panda_hand_tcp"}, {"ur10", "tool0"}, {"iiwa14", "iiwa_link_ee"}}) {
    SCOPED_TRACE(stem);
    const RobotModel robot = test::LoadRobot(stem, tip);
    const RobotGeometry geometry = test::LoadGeometry(robot, stem);
    const std::vector<RobotBody> bodies = BodiesFromUrdf(robot, geometry);
    const SelfCollisionPairs pairs = SampleSelfCollisionPairs(robot, bodies);
    ASSERT_FALSE(pairs.links.empty());
    for (const auto& [a, b] : pairs.links) {
      EXPECT_GE(std::abs(robot.links()[a].joint - robot.links()[b].joint), 2)
          << robot.links()[a].name << " - " << robot.links()[b].name;
    }
    // The body pairs are every body of one link against every body of the other.
    size_t expected = 0;
    for (const auto& [a, b] : pairs.links) {
      std::vector<std::pair<int, int>> of_link;
      AppendBodyPairs(bodies, a, b, &of_link);
      expected += of_link.size();
    }
    EXPECT_EQ(pairs.bodies.size(), expected);
    const SelfCollisionPairs again = SampleSelfCollisionPairs(robot, bodies);
    EXPECT_EQ(again.links, pairs.links);
    EXPECT_EQ(SampledSelfPairs(robot, geometry), pairs.links);
    // A draw that never comes near: every pair is left out.
    SelfCollisionSampling none;
    none.never_near = -1.0;
    EXPECT_TRUE(SampleSelfCollisionPairs(robot, bodies, none).links.empty());
  }
  // The UR10's folded elbow brings the wrist onto the shoulder; the Panda's hand can reach its
  // upper arm.
  const RobotModel ur10 = test::LoadRobot("ur10", "tool0");
  EXPECT_TRUE(HasPair(
      ur10, SampleSelfCollisionPairs(ur10, BodiesFromUrdf(ur10, test::LoadGeometry(ur10, "ur10"))),
      "shoulder_link", "wrist_2_link"));
  const RobotModel panda = test::LoadRobot("panda", "panda_hand_tcp");
  EXPECT_TRUE(HasPair(
      panda,
      SampleSelfCollisionPairs(panda, BodiesFromUrdf(panda, test::LoadGeometry(panda, "panda"))),
      "panda_link2", "panda_hand"));
}

TEST(SelfCollisionTest, AGoalBeyondTheFoldedElbowIsReachedTheOtherWayRound) {
  // The UR10's elbow at 4.78 rad from 2.0 passes π (the forearm folded onto the upper arm);
  // the same pose at 4.78 − 2π is reached through 0 (stretched) instead.
  const RobotModel ur10 = test::LoadRobot("ur10", "tool0");
  CollisionScene scene;
  scene.bodies = BodiesFromUrdf(ur10, test::LoadGeometry(ur10, "ur10"));
  scene.self_pairs = SampleSelfCollisionPairs(ur10, scene.bodies).bodies;
  Eigen::VectorXd start(6), goal(6);
  start << 0, -2.0, 2.0, -1.571, -1.571, 0;
  goal << 3.916, -1.529, 4.782, -3.257, -0.924, 4.715;
  const Eigen::VectorXd wound = WoundNearest(ur10, goal, start);
  EXPECT_NEAR(wound[2], 4.782, 1e-12);  // nearest the start's 2.0, through π
  EXPECT_NEAR(wound[0], 3.916 - 2 * M_PI, 1e-12);
  EXPECT_TRUE(LineTouchesItself(ur10, scene, start, wound));
  const Eigen::VectorXd unfolded = UnfoldedNearest(ur10, scene, goal, start);
  EXPECT_FALSE(LineTouchesItself(ur10, scene, start, unfolded));
  KinematicsData a(ur10), b(ur10);
  ComputeForwardKinematics(ur10, goal, &a);
  ComputeForwardKinematics(ur10, unfolded, &b);
  EXPECT_LT((a.tip_pose.matrix() - b.tip_pose.matrix()).norm(), 1e-9);  // the same pose
  // Without pairs nothing folds: the nearest stands.
  EXPECT_EQ(UnfoldedNearest(ur10, CollisionScene(), goal, start), wound);
}

}  // namespace
}  // namespace manipopt
