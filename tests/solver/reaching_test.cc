// Reaching a tip position (goal.end_effector): the IK-initialised plan reaches the target and
// ends at rest; more IK solutions never give a worse starting line; bad input is an Error.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/result_evaluation.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/timing.h>
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

std::string Reaching(const std::string& extra = "") {
  return "robot: {urdf: ur10.urdf}\n"
         "start: {position: [0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4]}\n"
         "goal: {end_effector: [0.5, 0.6, 0.4]}\n" +
         extra;
}

LoadedProblem Load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return LoadProblemFromString(yaml, "reach.yaml",
                               std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots", overrides);
}

TEST(ReachingTest, PlansToTheTipTargetFromTheBestIkLine) {
  const LoadedProblem loaded = Load(Reaching());
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  for (const Requirement& q : r.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  EXPECT_EQ(r.ik_solutions, 20);
  EXPECT_LT(r.tip_error, loaded.spec.requirements.tip_tolerance);
  // The tip is at the target at the end, at rest (the goal velocity prior), and the start held.
  KinematicsData data(*loaded.robot);
  ComputeForwardKinematics(*loaded.robot, result.optimized_samples.positions.back(), &data);
  EXPECT_LT((data.tip_pose.translation() - Eigen::Vector3d(0.5, 0.6, 0.4)).norm(), 1e-3);
  EXPECT_LT(result.optimized.velocities().back().lpNorm<Eigen::Infinity>(), 0.05);
  EXPECT_LT(r.start_error, 1e-9);
  EXPECT_GT(r.manipulability_optimized.min, r.manipulability_initial.min);
  // Deterministic.
  const PlanResult again = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(again.optimized.positions().back(), result.optimized.positions().back());
}

TEST(ReachingTest, MoreIkSolutionsNeverGiveAWorseStartingLine) {
  // With one seed the first K solutions are a prefix of the first K' > K: the best line's
  // minimum manipulability can only rise with K (the paper's Fig. 5 trend starts here).
  double previous = -1.0;
  for (int k : {1, 5, 20}) {
    const LoadedProblem loaded =
        Load(Reaching(), {"initialization.method=straight_line",
                          "initialization.ik_solutions=" + std::to_string(k)});
    const Report r = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
    EXPECT_EQ(r.ik_solutions, k);
    EXPECT_GE(r.ik_best_min_manipulability, previous) << "K = " << k;
    previous = r.ik_best_min_manipulability;
  }
}

TEST(ReachingTest, AutoDurationAndRetimingKeepTheSpeedLimits) {
  // The rule: T = max(1 s, max_j |Δθ_j| / (kAutoDurationSpeedFraction · v_max,j)), on the
  // output grid.
  const LoadedProblem loaded =
      Load(Reaching("trajectory: {duration: auto}\n"
                    "limits: {max_velocity: 1.0471976}\noutput: {dt: 0.02}\n"));
  ASSERT_TRUE(loaded.spec.trajectory.auto_duration);
  ProblemSpec joint_goal = loaded.spec;
  joint_goal.goal.position = joint_goal.start.position;
  joint_goal.goal.position[2] += 2.0;  // the largest move: 2 rad
  const double expected = 2.0 / (kAutoDurationSpeedFraction * 1.0471976);
  const double duration = AutoDuration(joint_goal, *loaded.robot);
  EXPECT_GE(duration, expected);
  EXPECT_LT(duration, expected + 0.02);
  EXPECT_NEAR(std::remainder(duration, 0.02), 0.0, 1e-9);

  // Planned with it, the result is within the limits: the soft speed hinges may leave an
  // overshoot, which retiming removes by stretching time (never shrinking it).
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  EXPECT_GE(r.retime_factor, 1.0);
  EXPECT_DOUBLE_EQ(result.optimized.times().back(), r.duration);
  EXPECT_LE(r.max_joint_speed, 1.0471976);
  // Stretching keeps the path and divides every speed by the factor.
  const Trajectory& t = result.optimized;
  const Trajectory slower = Stretched(t, 2.0);
  EXPECT_DOUBLE_EQ(slower.end_time(), 2.0 * t.end_time());
  Eigen::VectorXd q, v, q2, v2;
  for (double time : {0.3, 1.7, 0.5 * t.end_time(), t.end_time()}) {
    t.Evaluate(time, &q, &v);
    slower.Evaluate(2.0 * time, &q2, &v2);
    EXPECT_LT((q2 - q).norm(), 1e-12);
    EXPECT_LT((2.0 * v2 - v).norm(), 1e-12);
  }
  EXPECT_EQ(Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report.duration,
            r.duration);  // deterministic

  // The overshoot is the exact peak speed ratio: never below a fine sampling, and equal to it
  // in the limit.
  double sampled = 0.0;
  for (double time : slower.SampleTimes(slower.end_time() / 200000)) {
    slower.Evaluate(time, &q, &v);
    sampled = std::max(sampled, v.cwiseAbs().maxCoeff() / 1.0471976);
  }
  const double exact = SpeedLimitOvershoot(slower, loaded.spec, *loaded.robot);
  EXPECT_GE(exact, sampled);
  EXPECT_NEAR(exact, sampled, 1e-7);
  EXPECT_NEAR(exact, 0.5 * SpeedLimitOvershoot(t, loaded.spec, *loaded.robot), 1e-12);

  // A start already at the goal still gets a positive duration; absurdly slow limits are an
  // error naming the key, not a huge allocation.
  ProblemSpec still = loaded.spec;
  still.goal.position = still.start.position;
  EXPECT_DOUBLE_EQ(AutoDuration(still, *loaded.robot), kAutoDurationMin);
  ProblemSpec slow = joint_goal;
  slow.limits.max_velocity = Eigen::VectorXd::Constant(1, 1e-4);
  try {
    AutoDuration(slow, *loaded.robot);
    FAIL() << "accepted a duration of more than 200000 samples";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "trajectory.duration");
  }
}

TEST(ReachingTest, BadReachingInputIsAnErrorNamingTheKey) {
  auto expect_error = [](const std::string& yaml, const std::string& fragment) {
    try {
      Load(yaml);
      FAIL() << "accepted:\n" << yaml;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment)) << yaml;
    }
  };
  expect_error(
      "robot: {urdf: ur10.urdf}\nstart: {position: [0, 0, 0, 0, 0, 0]}\n"
      "goal: {position: [0, 0, 0, 0, 0, 0], end_effector: [0.5, 0.6, 0.4]}\n",
      "not both");
  expect_error(
      "robot: {urdf: ur10.urdf}\nstart: {position: [0, 0, 0, 0, 0, 0]}\ngoal: {end_effector: [1, "
      "2]}\n",
      "goal.end_effector: needs 3 values");
  expect_error(
      "robot: {urdf: ur10.urdf}\nstart: {position: [0, 0, 0, 0, 0, 0], end_effector: [1, 2, 3]}\n"
      "goal: {position: [0, 0, 0, 0, 0, 0]}\n",
      "start.end_effector: unknown key");
  expect_error(
      "robot: {urdf: ur10.urdf}\nstart: {position: [0, 0, 0, 0, 0, 0]}\ngoal: {fixed: true}\n",
      "goal.position: is required (or goal.end_effector)");
  expect_error(Reaching("end_effector: {position: [0.5, 0.6, 0.4]}\ngoal_unused: 1\n"),
               "unknown key");
  expect_error(Reaching("end_effector: {position: [0.5, 0.6, 0.4], index: 5}\n"),
               "already sets the tip goal");
  expect_error(Reaching("initialization: {method: waypoints, waypoints: [[0, 0, 0, 0, 0, 0]]}\n"),
               "joint-space waypoints need a goal configuration");
  expect_error(Reaching("initialization: {method: straight_line, ik_solutions: 0}\n"),
               "initialization.ik_solutions");
  expect_error(Reaching("trajectory: {duration: soon}\n"),
               "trajectory.duration: must be a number [s] or auto");
  // Out of reach: the plan says so (the CLI's exit code 2), naming the key.
  const LoadedProblem far = Load(Reaching(), {"goal.end_effector=[4, 0, 0.5]"});
  try {
    Planner(far.spec, far.robot, far.geometry).Plan();
    FAIL() << "planned to an unreachable target";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.end_effector");
    EXPECT_THAT(e.what(), HasSubstr("out of reach"));
  }
}

}  // namespace
}  // namespace manipopt
