// goal.end_effector as a pose: the config forms, pose IK, and plans that reach position and
// orientation within their tolerances whatever the weights, with a free tool axis too.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>
#include "solver/solver_test_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

const std::string kPose =
    std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/ur10_reach_pose.yaml";

// The tip pose at the end of the optimised trajectory, by the kinematics (not the report).
Eigen::Isometry3d FinalTip(const PlanResult& result, const RobotModel& robot) {
  KinematicsData data(robot);
  ComputeForwardKinematics(robot, result.optimized.positions().back(), &data);
  return data.tip_pose;
}

TEST(PoseGoalTest, TheUr10ReachesAFullPoseWithinAMillimetreAndTenMilliradians) {
  for (const std::vector<std::string>& overrides :
       {std::vector<std::string>{},
        {"goal.end_effector.rpy=[2.0, 0.5, -1.0]"},
        // A strong manipulability pull, against which a soft goal would give way.
        {"manipulability.covariance=1e-5", "solver.max_iterations=1000"}}) {
    const LoadedProblem loaded = LoadProblem(kPose, overrides);
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    EXPECT_EQ(result.report.status, PlanStatus::kSolved) << ::testing::PrintToString(overrides);
    const Eigen::Isometry3d tip = FinalTip(result, *loaded.robot);
    const Eigen::Matrix3d goal = loaded.spec.goal.end_effector_orientation->toRotationMatrix();
    EXPECT_LE((tip.translation() - loaded.spec.goal.end_effector).norm(), 1e-3);
    EXPECT_LE(Eigen::AngleAxisd(goal.transpose() * tip.linear()).angle(), 0.01);
    EXPECT_NEAR(result.report.tip_orientation_error,
                Eigen::AngleAxisd(goal.transpose() * tip.linear()).angle(), 1e-9);
    EXPECT_GT(result.report.manipulability_optimized.avg, result.report.manipulability_initial.avg);
    // A full pose leaves the 6-joint arm no freedom: the chosen IK solution is held exactly,
    // the tip as accurate as the IK (1e-6), with no stiffening rounds.
    EXPECT_EQ(result.report.goal_error, 0.0);
    EXPECT_LT(result.report.tip_error, 1e-6);
    EXPECT_LT(result.report.tip_orientation_error, 1e-6);
    for (const std::string& w : result.report.warnings) {
      EXPECT_EQ(w.find("re-solved with the goal stiffened"), std::string::npos) << w;
    }
  }
}

TEST(PoseGoalTest, AFreeAxisHoldsOnlyThatToolAxis) {
  const LoadedProblem loaded = LoadProblem(kPose, {"goal.end_effector.free_axis=z"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved);
  const Eigen::Isometry3d tip = FinalTip(result, *loaded.robot);
  // Pointing down (tool z along base −z) within 0.01 rad.
  EXPECT_GE(-tip.linear().col(2).z(), std::cos(0.01));
  // Five rows leave the arm a turn about z: the goal configuration is soft, and moves.
  EXPECT_GT(result.report.goal_error, 0.0);
}

TEST(PoseGoalTest, PoseIkSolutionsMeetTheTarget) {
  const RobotModel robot = test::LoadRobot("ur10");
  TipTarget target;
  target.position = Eigen::Vector3d(0.6, 0.3, 0.5);
  target.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  PositionIkOptions options;
  options.solutions = 5;
  for (FreeAxis free : {FreeAxis::kNone, FreeAxis::kZ}) {
    target.free_axis = free;
    const PositionIkResult ik = SolveTipIk(robot, target, options);
    ASSERT_FALSE(ik.solutions.empty());
    KinematicsData data(robot);
    for (const Eigen::VectorXd& q : ik.solutions) {
      ComputeForwardKinematics(robot, q, &data);
      const TipError e = MeasureTipError(data.tip_pose, target);
      EXPECT_LT(e.distance, 1e-6);
      EXPECT_LT(e.angle, 1e-6);
      EXPECT_TRUE(robot.WithinLimits(q));
    }
  }
}

// A ball where the straight line's plan carries the wrist, halfway: the pose goal planned
// through the planner to ranked collision-free IK solutions.
TEST(PoseGoalTest, APoseGoalPlansThroughThePlannerAroundAnObstacle) {
  const LoadedProblem free_space = LoadProblem(kPose);
  const PlanResult line = Planner(free_space.spec, free_space.robot, free_space.geometry).Plan();
  KinematicsData data(*free_space.robot);
  ComputeForwardKinematics(*free_space.robot, line.optimized.positions()[5], &data);
  const Eigen::Vector3d wrist =
      LinkPose(*free_space.robot, data, free_space.robot->LinkIndex("wrist_2_link")).translation();
  const std::string ball = "obstacles=[{name: ball, shape: sphere, radius: 0.08, position: [" +
                           std::to_string(wrist.x()) + ", " + std::to_string(wrist.y()) + ", " +
                           std::to_string(wrist.z()) + "]}]";
  const LoadedProblem loaded = LoadProblem(kPose, {ball, "initialization.method=planner"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  for (const Requirement& q : r.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  EXPECT_GT(r.min_clearance_optimized, 0.0);
  EXPECT_GT(r.ik_solutions, 0);
  EXPECT_LE(r.ik_collision_free, r.ik_solutions);
  ASSERT_GE(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].start, "planner seed 1 to IK solution 1");
  EXPECT_EQ(r.candidates[1].start, "straight line to IK solution 1");
  const Eigen::Isometry3d tip = FinalTip(result, *loaded.robot);
  EXPECT_LT((tip.translation() - loaded.spec.goal.end_effector).norm(), 1e-3);
  // When no wave meets every requirement, every seed runs, each to the next ranked solution.
  const LoadedProblem unmeetable =
      LoadProblem(kPose, {ball, "initialization.method=planner", "solver.max_iterations=1"});
  const Report all = Planner(unmeetable.spec, unmeetable.robot, unmeetable.geometry).Plan().report;
  ASSERT_EQ(all.candidates.size(), 4u);
  EXPECT_EQ(all.candidates[2].start, "planner seed 2 to IK solution 2");
}

TEST(PoseGoalTest, AWarmStartReachesAPoseGoalThatMoved) {
  // Replanning after the target moved 5 cm: the previous plan ends at the old pose, and the
  // held goal is taken onto the new one by inverse kinematics from there.
  const LoadedProblem first = LoadProblem(kPose);
  const PlanResult before = Planner(first.spec, first.robot, first.geometry).Plan();
  ASSERT_EQ(before.report.status, PlanStatus::kSolved);
  const LoadedProblem moved = LoadProblem(kPose, {"goal.end_effector.position=[0.65, 0.3, 0.5]"});
  const PlanResult after = Planner(moved.spec, moved.robot, moved.geometry).Plan(before.optimized);
  EXPECT_EQ(after.report.status, PlanStatus::kSolved) << after.report.termination;
  const Eigen::Isometry3d tip = FinalTip(after, *moved.robot);
  EXPECT_LT((tip.translation() - Eigen::Vector3d(0.65, 0.3, 0.5)).norm(), 1e-3);
  EXPECT_LT(after.report.tip_error, 1e-3);
}

TEST(PoseGoalTest, ACandidateThatFailsIsAnErrorNotACrash) {
  // At 1e-4 rad/s, `duration: auto` over each candidate's path needs far more output samples
  // than allowed: every candidate throws on its worker, and the plan throws that error.
  const LoadedProblem loaded = LoadProblem(
      kPose, {"obstacles=[{name: ball, shape: sphere, radius: 0.05, position: [0.9, -0.6, 0.2]}]",
              "trajectory.duration=auto", "initialization.method=planner",
              "limits.max_velocity=1e-4", "limits.velocity_margin=0"});
  try {
    Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    FAIL() << "planned a trajectory of more than 200000 output samples";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "trajectory.duration");
    EXPECT_NE(e.message().find("output samples"), std::string::npos) << e.what();
  }
}

TEST(PoseGoalTest, ATargetWhoseEveryIkSolutionCollidesIsAnErrorNamingTheGoal) {
  const LoadedProblem loaded = LoadProblem(
      kPose, {"obstacles=[{name: block, shape: sphere, radius: 0.12, position: [0.6, 0.3, 0.5]}]"});
  try {
    Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    FAIL() << "planned to a target inside an obstacle";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.end_effector");
    EXPECT_NE(e.message().find("inverse-kinematics solutions is in collision"), std::string::npos)
        << e.what();
    EXPECT_NE(e.message().find("to block"), std::string::npos) << e.what();
  }
}

TEST(PoseGoalTest, BadPoseKeysAreRefusedNamingTheKey) {
  // Overrides name their key (their source is the override, so no line).
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"goal.end_effector={position: [0.6, 0.3, 0.5], orientation: [0, 0, 1]}",
       "goal.end_effector.orientation"},
      {"goal.end_effector={position: [0.6, 0.3, 0.5], orientation: [0, 0, 0, 2]}",
       "goal.end_effector.orientation"},
      {"goal.end_effector.rpy=[0, .nan, 0]", "goal.end_effector.rpy.1"},
      {"goal.end_effector.free_axis=w", "goal.end_effector.free_axis"},
      {"goal.end_effector.tolerance.orientation=-1", "goal.end_effector.tolerance.orientation"},
      {"goal.end_effector.tolerance.position=0", "goal.end_effector.tolerance.position"},
      {"goal.end_effector.spin=1", "goal.end_effector.spin"},
      {"goal.end_effector_orientation_covariance=0", "goal.end_effector_orientation_covariance"},
  };
  test::ExpectEachOverrideRefused(kPose, bad);

  // Both forms of the orientation at once, and a free axis without an orientation.
  const std::string position_only =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/ur10_reach_position.yaml";
  try {
    LoadProblem(position_only, {"goal.end_effector={position: [0.5, 0.6, 0.4], free_axis: z}"});
    ADD_FAILURE() << "accepted a free axis without an orientation";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.end_effector.free_axis");
  }
  try {
    LoadProblem(kPose, {"goal.end_effector.orientation=[1, 0, 0, 0]"});
    ADD_FAILURE() << "accepted orientation and rpy";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.end_effector.rpy");
  }
}

TEST(PoseGoalTest, AmongObstaclesTheStartsOwnIkBranchIsACandidate) {
  // A grasp from above, reachable with the start's elbow and wrist. The random IK starts
  // find only solutions with the shoulder, elbow or wrist flipped, each reached through a
  // singular pose (min m 3e-4); the descent from the start adds the start's own branch.
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/tests/solver/scenes/table_ur10.yaml");
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  EXPECT_GT(r.ik_best_min_manipulability, 0.1);
  EXPECT_GT(r.manipulability_optimized.min, 0.1);
  // The goal keeps the start's elbow and wrist signs.
  const Eigen::VectorXd& start = loaded.spec.start.position;
  const Eigen::VectorXd& goal = result.optimized.positions().back();
  EXPECT_GT(std::sin(goal[2]) * std::sin(start[2]), 0.0);
  EXPECT_GT(std::sin(goal[4]) * std::sin(start[4]), 0.0);
}

}  // namespace
}  // namespace manipopt
