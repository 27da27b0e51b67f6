// The sampled self-collision pairs of the bundled robots, and what the default check catches.
#include <manipopt/kinematics/self_collision.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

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
    const std::vector<RobotBody> bodies = BodiesFromUrdf(robot);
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
    EXPECT_EQ(robot.sampled_self_pairs(), pairs.links);
    // A draw that never comes near: every pair is left out.
    SelfCollisionSampling none;
    none.never_near = -1.0;
    EXPECT_TRUE(SampleSelfCollisionPairs(robot, bodies, none).links.empty());
  }
  // The UR10's folded elbow brings the wrist onto the shoulder; the Panda's hand can reach its
  // upper arm.
  const RobotModel ur10 = test::LoadRobot("ur10", "tool0");
  EXPECT_TRUE(HasPair(ur10, SampleSelfCollisionPairs(ur10, BodiesFromUrdf(ur10)), "shoulder_link",
                      "wrist_2_link"));
  const RobotModel panda = test::LoadRobot("panda", "panda_hand_tcp");
  EXPECT_TRUE(HasPair(panda, SampleSelfCollisionPairs(panda, BodiesFromUrdf(panda)), "panda_link2",
                      "panda_hand"));
}

}  // namespace
}  // namespace manipopt
