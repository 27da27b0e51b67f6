// Position IK: every solution reaches the target within the limits, solutions are distinct,
// the same seed gives the same solutions, and an unreachable target gives none.
#include <manipopt/kinematics/inverse_kinematics.h>

#include <gtest/gtest.h>

#include <manipopt/kinematics/kinematics.h>
#include "test_support.h"

namespace manipopt {
namespace {

void ExpectSolutionsReach(const RobotModel& robot, const Eigen::Vector3d& target,
                          const PositionIkResult& result, const PositionIkOptions& options) {
  KinematicsData data(robot);
  for (size_t i = 0; i < result.solutions.size(); ++i) {
    const Eigen::VectorXd& q = result.solutions[i];
    EXPECT_TRUE(robot.WithinLimits(q)) << "solution " << i;
    ComputeForwardKinematics(robot, q, &data);
    EXPECT_LT((data.tip_pose.translation() - target).norm(), options.tolerance) << "solution " << i;
    for (size_t k = 0; k < i; ++k) {
      EXPECT_GE((result.solutions[k] - q).norm(), options.min_separation) << i << " vs " << k;
    }
  }
}

TEST(PositionIkTest, Ur10AndPandaFindDistinctSolutionsWithinLimits) {
  PositionIkOptions options;
  for (const char* name : {"ur10", "panda"}) {
    const RobotModel robot = test::LoadRobot(name);
    const Eigen::Vector3d target(0.5, 0.2, 0.4);
    const PositionIkResult result = SolvePositionIk(robot, target, options);
    EXPECT_EQ(static_cast<int>(result.solutions.size()), options.solutions) << name;
    EXPECT_LE(result.attempts, options.attempts);
    ExpectSolutionsReach(robot, target, result, options);
  }
}

TEST(PositionIkTest, SameSeedSameSolutionsOtherSeedOthers) {
  const RobotModel robot = test::LoadRobot("ur10");
  PositionIkOptions options;
  options.solutions = 5;
  const Eigen::Vector3d target(-0.4, 0.6, 0.3);
  const PositionIkResult a = SolvePositionIk(robot, target, options);
  const PositionIkResult b = SolvePositionIk(robot, target, options);
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (size_t i = 0; i < a.solutions.size(); ++i) EXPECT_EQ(a.solutions[i], b.solutions[i]);
  options.seed = 2;
  const PositionIkResult c = SolvePositionIk(robot, target, options);
  ASSERT_FALSE(c.solutions.empty());
  EXPECT_NE(c.solutions.front(), a.solutions.front());
}

TEST(PositionIkTest, UnreachableTargetGivesNoSolution) {
  const RobotModel robot = test::LoadRobot("ur10");  // reach about 1.3 m
  PositionIkOptions options;
  options.attempts = 30;
  const PositionIkResult result = SolvePositionIk(robot, Eigen::Vector3d(3.0, 0.0, 0.5), options);
  EXPECT_TRUE(result.solutions.empty());
  EXPECT_EQ(result.attempts, 30);
}

}  // namespace
}  // namespace manipopt
