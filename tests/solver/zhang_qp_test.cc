// The Zhang et al. QP baseline: reaches targets within the speed and joint limits, and its
// manipulability term raises m along the way compared with κ = 0.
#include <manipopt/solver/baselines/zhang_qp.h>

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>

#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>
#include "test_support.h"

namespace manipopt {
namespace {

// The UR10 start of the reaching scenarios.
Eigen::VectorXd Ur10Start() {
  Eigen::VectorXd start(6);
  start << 0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4;
  return start;
}

double AverageManipulability(const RobotModel& robot, const ControllerRun& run) {
  KinematicsData data(robot);
  double sum = 0.0;
  for (const Eigen::VectorXd& q : run.positions) {
    ComputeForwardKinematics(robot, q, &data);
    sum += Manipulability(data.jacobian, ManipulabilityRows::kAll);
  }
  return sum / run.positions.size();
}

TEST(ZhangQpTest, ReachesTheTargetWithinLimitsAndItsGradientTermRaisesManipulability) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(6, M_PI / 3);
  const Eigen::VectorXd start = Ur10Start();
  const Eigen::Vector3d target(0.5, 0.6, 0.4);
  ZhangQpOptions options;
  const ControllerRun run = RunZhangQp(ur10, start, target, v_max, options);
  EXPECT_TRUE(run.reached) << "tip error " << run.tip_error;
  for (const Eigen::VectorXd& v : run.velocities) {
    ASSERT_TRUE(v.allFinite());
    ASSERT_LE(v.lpNorm<Eigen::Infinity>(), M_PI / 3 + 1e-9);
  }
  for (const Eigen::VectorXd& q : run.positions) ASSERT_TRUE(ur10.WithinLimits(q));
  ZhangQpOptions plain = options;
  plain.kappa = 0.0;  // the minimum-norm controller
  const ControllerRun minimum_norm = RunZhangQp(ur10, start, target, v_max, plain);
  EXPECT_TRUE(minimum_norm.reached);
  EXPECT_GT(AverageManipulability(ur10, run), AverageManipulability(ur10, minimum_norm));
  // Deterministic.
  EXPECT_EQ(RunZhangQp(ur10, start, target, v_max, options).positions.back(), run.positions.back());
}

TEST(ZhangQpTest, FarTargetsSaturateInsteadOfFailing) {
  // A far target commands more tip speed than π/3 rad/s allows: the elastic equality keeps each
  // step solvable, at the speed limit.
  const RobotModel ur10 = test::LoadRobot("ur10");
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(6, M_PI / 3);
  const Eigen::VectorXd start = Ur10Start();
  ZhangQpOptions options;
  options.beta = 20.0;
  options.loop.max_steps = 400;
  const ControllerRun run =
      RunZhangQp(ur10, start, Eigen::Vector3d(-0.6, -0.7, 0.5), v_max, options);
  EXPECT_TRUE(run.reached) << run.tip_error;
  double fastest = 0.0;
  for (const Eigen::VectorXd& v : run.velocities)
    fastest = std::max(fastest, v.lpNorm<Eigen::Infinity>());
  EXPECT_NEAR(fastest, M_PI / 3, 1e-6);
}

TEST(ZhangQpTest, PandaJointLimitsHoldThroughTheMuBounds) {
  // The Panda's tight limits (joint 4 in [−3.07, −0.07]): the ξ bounds keep every step inside.
  const RobotModel panda = test::LoadRobot("panda");
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(7, M_PI / 3);
  Eigen::VectorXd ready(7);
  ready << 0, -0.3, 0, -2.2, 0, 2.0, 0.785398;
  for (const Eigen::Vector3d& target :
       {Eigen::Vector3d(0.6, 0.2, 0.3), Eigen::Vector3d(0.2, -0.5, 0.7)}) {
    const ControllerRun run = RunZhangQp(panda, ready, target, v_max, ZhangQpOptions());
    EXPECT_TRUE(run.reached) << "tip error " << run.tip_error;
    for (const Eigen::VectorXd& q : run.positions)
      ASSERT_TRUE(panda.WithinLimits(q)) << q.transpose();
  }
}

TEST(ZhangQpTest, APoseGoalIsReachedThroughTheOrientationRows) {
  // The tool straight down at a point in front: the six-row equality turns the tip as it
  // moves, and both tolerances are met; the position-only run leaves the rotation wherever.
  const RobotModel ur10 = test::LoadRobot("ur10");
  const Eigen::VectorXd v_max = Eigen::VectorXd::Constant(6, M_PI / 3);
  const Eigen::VectorXd start = Ur10Start();
  TipTarget pose;
  pose.position = Eigen::Vector3d(0.6, 0.3, 0.5);
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  const ControllerRun run = RunZhangQp(ur10, start, pose, v_max, ZhangQpOptions(), 0.01);
  ASSERT_TRUE(run.reached) << "tip error " << run.tip_error;
  KinematicsData data(ur10);
  ComputeForwardKinematics(ur10, run.positions.back(), &data);
  EXPECT_LT((data.tip_pose.translation() - pose.position).norm(), 1e-3);
  EXPECT_LT(
      Eigen::AngleAxisd(Eigen::Quaterniond(data.tip_pose.linear()) * pose.orientation->conjugate())
          .angle(),
      0.01);
  for (const Eigen::VectorXd& v : run.velocities) {
    ASSERT_LE(v.lpNorm<Eigen::Infinity>(), M_PI / 3 + 1e-9);
  }
  TipTarget position;
  position.position = pose.position;
  const ControllerRun loose = RunZhangQp(ur10, start, position, v_max, ZhangQpOptions());
  ComputeForwardKinematics(ur10, loose.positions.back(), &data);
  EXPECT_GT(
      Eigen::AngleAxisd(Eigen::Quaterniond(data.tip_pose.linear()) * pose.orientation->conjugate())
          .angle(),
      0.1);
  // Through the planner: the pose config with planner: zhang_qp meets end_effector_reached,
  // and chiaverini_dls (position rows only) refuses the pose.
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/ur10_reach_pose.yaml";
  const LoadedProblem loaded = LoadProblem(scenario, {"planner=zhang_qp", "start.velocity=free"});
  const Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  const PlanResult plan = planner.Plan();
  const Report& r = plan.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  EXPECT_LT(r.tip_orientation_error, 0.01);
  // A controller runs from the start: a warm start is not used, and the report says so.
  const Report warm = planner.Plan(plan.optimized).report;
  EXPECT_EQ(warm.status, PlanStatus::kSolved);
  EXPECT_THAT(warm.warnings, ::testing::Contains(::testing::HasSubstr("warm start was not used")));
  const LoadedProblem dls =
      LoadProblem(scenario, {"planner=chiaverini_dls", "start.velocity=free"});
  EXPECT_THROW(Planner(dls.spec, dls.robot, dls.geometry).Plan(), Error);
  const LoadedProblem free_axis = LoadProblem(
      scenario, {"planner=zhang_qp", "start.velocity=free", "goal.end_effector.free_axis=z"});
  EXPECT_THROW(Planner(free_axis.spec, free_axis.robot, free_axis.geometry).Plan(), Error);
}

TEST(BaselinePlannerTest, ConfigsRunEitherBaselineWithTheSameReport) {
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/ur10_reach_position.yaml";
  for (const char* method : {"zhang_qp", "chiaverini_dls"}) {
    // Velocity controllers leave at their first command: only a free start velocity allows it.
    const LoadedProblem held = LoadProblem(scenario, {std::string("planner=") + method});
    const Report at_rest = Planner(held.spec, held.robot, held.geometry).Plan().report;
    EXPECT_EQ(at_rest.status, PlanStatus::kRequirementsNotMet) << method;
    for (const Requirement& q : at_rest.requirements) {
      EXPECT_EQ(q.met, q.name != "start_kept") << method << ": " << q.name << ": " << q.detail;
    }
    const LoadedProblem loaded =
        LoadProblem(scenario, {std::string("planner=") + method, "start.velocity=free"});
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    const Report& r = result.report;
    EXPECT_EQ(r.status, PlanStatus::kSolved) << method << ": " << r.termination;
    EXPECT_EQ(r.method, method);
    EXPECT_EQ(r.linear_solver, "none");
    EXPECT_LT(r.tip_error, loaded.spec.requirements.tip_tolerance);
    for (const JointVector& v : result.optimized_samples.velocities) {
      for (int j = 0; j < v.size(); ++j) {
        ASSERT_LE(std::abs(v[j]), loaded.robot->joints()[j].max_velocity + 1e-9) << method;
      }
    }
    EXPECT_GT(r.manipulability_optimized.min, 0.0);
    ASSERT_GT(result.optimized_samples.times.size(), 10u);
    for (const JointVector& q : result.optimized_samples.positions) ASSERT_TRUE(q.allFinite());
  }
  // A joint goal works too: the target is that configuration's tip.
  const LoadedProblem joint_goal =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml",
                  {"planner=chiaverini_dls", "start.velocity=free"});
  EXPECT_EQ(Planner(joint_goal.spec, joint_goal.robot, joint_goal.geometry).Plan().report.status,
            PlanStatus::kSolved);
  EXPECT_THROW(LoadProblem(scenario, {"planner=teleport"}), Error);
}

}  // namespace
}  // namespace manipopt
