// limits.max_acceleration: the exact extremes of θ̈ on the continuous trajectory, the hinge
// factors, the requirement, retiming by √ratio, and the output's acceleration columns.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/result_evaluation.h>
#include <manipopt/solver/spec/config_loader.h>
#include "solver/solver_test_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using test::FindRequirement;
using test::ScenarioPath;
using ::testing::HasSubstr;

// The largest |θ̈| of the output samples.
double MaxSampledAcceleration(const DenseSamples& samples) {
  double peak = 0.0;
  for (const JointVector& a : samples.accelerations) peak = std::max(peak, a.cwiseAbs().maxCoeff());
  return peak;
}

TEST(AccelerationLimitsTest, ExtremaAreTheOneSidedEndValuesOfEachInterval) {
  // Two intervals of the planar arm; compare against brute-force sampling of Evaluate just
  // inside each interval's ends and across it.
  const RobotModel planar = test::LoadRobot("planar3");
  ProblemSpec spec;
  spec.limits.max_acceleration = Eigen::VectorXd::Constant(1, 2.0);
  const Trajectory t({0.0, 0.7, 1.5},
                     {Eigen::Vector3d(0.0, 0.2, 0.0), Eigen::Vector3d(0.6, -0.3, 0.1),
                      Eigen::Vector3d(0.4, 0.1, 0.3)},
                     {Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(-0.4, 0.8, 0.0),
                      Eigen::Vector3d(0.0, 0.0, 0.2)});
  const LimitExtrema e = ComputeLimitExtrema(t, spec, planar);
  double brute = 0.0;
  Eigen::VectorXd a;
  for (int k = 0; k <= 150000; ++k) {
    const double time = 1.5 * k / 150000.0;
    for (double side : {-1e-9, 1e-9}) {
      t.Evaluate(std::clamp(time + side, 0.0, 1.5), nullptr, nullptr, &a);
      brute = std::max(brute, a.cwiseAbs().maxCoeff());
    }
  }
  EXPECT_NEAR(e.max_acceleration, brute, 1e-6);
  EXPECT_GT(e.max_acceleration, 2.0);
  EXPECT_NEAR(e.acceleration_excess, brute - 2.0, 1e-6);
  EXPECT_NEAR(e.max_acceleration_ratio, brute / 2.0, 1e-6);
  EXPECT_GE(e.acceleration_joint, 0);
  // Without limits the peak is still reported, the ratio and excess are zero.
  const LimitExtrema free = ComputeLimitExtrema(t, ProblemSpec(), planar);
  EXPECT_NEAR(free.max_acceleration, brute, 1e-6);
  EXPECT_EQ(free.max_acceleration_ratio, 0.0);
  EXPECT_EQ(free.acceleration_excess, 0.0);
}

TEST(AccelerationLimitsTest, TheUr10KeepsTwoRadPerSecondSquaredOnTheContinuousTrajectory) {
  for (const char* scenario : {"fig3_goal_config", "ur10_reach_position"}) {
    // Their durations left to the planner, so that retiming may finish what the hinges leave.
    LoadedProblem loaded = LoadProblem(ScenarioPath(scenario), {"limits.max_acceleration=2.0"});
    loaded.spec.trajectory.duration_given = false;
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    const Report& r = result.report;
    EXPECT_EQ(r.status, PlanStatus::kSolved) << scenario << ": " << r.termination;
    EXPECT_TRUE(FindRequirement(r, "acceleration_limits").met)
        << FindRequirement(r, "acceleration_limits").detail;
    // The continuous trajectory's exact peak, and the printed `*_acc` columns, within 1 %.
    EXPECT_LE(r.max_joint_acceleration, 2.0 * 1.01) << scenario;
    EXPECT_LE(MaxSampledAcceleration(result.optimized_samples), 2.0 * 1.01) << scenario;
    // Unlimited, the same problems accelerate harder: the limit did something.
    const LoadedProblem free = LoadProblem(ScenarioPath(scenario));
    EXPECT_GT(Planner(free.spec, free.robot, free.geometry).Plan().report.max_joint_acceleration,
              2.5)
        << scenario;
  }
}

TEST(AccelerationLimitsTest, PerJointLimitsAndWhatTheReportSaysWithoutThem) {
  const LoadedProblem loaded = LoadProblem(ScenarioPath("fig3_goal_config"),
                                           {"limits.max_acceleration=[3, 1.5, 3, 4, 4, 4]"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved);
  for (const JointVector& a : result.optimized_samples.accelerations) {
    EXPECT_LE(std::abs(a[1]), 1.5 * 1.01);
    EXPECT_LE(std::abs(a[0]), 3.0 * 1.01);
  }
  const LoadedProblem plain = LoadProblem(ScenarioPath("fig3_goal_config"));
  const Report none = Planner(plain.spec, plain.robot, plain.geometry).Plan().report;
  EXPECT_TRUE(FindRequirement(none, "acceleration_limits").met);
  EXPECT_THAT(FindRequirement(none, "acceleration_limits").detail,
              HasSubstr("no acceleration limits"));
  EXPECT_GT(none.max_joint_acceleration, 0.0);
}

TEST(AccelerationLimitsTest, RetimingDividesAccelerationsByTheSquareOfTheStretch) {
  // An optimum planned without acceleration limits, evaluated against a quarter of its peak:
  // retiming alone must bring it within, by a stretch of exactly √4 = 2.
  const LoadedProblem loaded = LoadProblem(ScenarioPath("fig3_goal_config"));
  PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const double peak = result.report.max_joint_acceleration;
  ProblemSpec spec = loaded.spec;
  spec.trajectory.duration_given = false;  // a given duration is never retimed
  spec.limits.max_acceleration = Eigen::VectorXd::Constant(1, peak / 4.0);
  RunOutcome outcome;
  outcome.termination = "test";
  PlanResult stretched = result;
  EvaluateResult(spec, *loaded.robot, outcome, &stretched);
  EXPECT_NEAR(stretched.report.retime_factor, 2.0, 1e-6);
  EXPECT_NEAR(stretched.report.max_joint_acceleration, peak / 4.0, 1e-6 * peak);
  EXPECT_TRUE(FindRequirement(stretched.report, "acceleration_limits").met);
  EXPECT_THAT(stretched.report.warnings.back(), HasSubstr("acceleration"));
  // limits.retime: false leaves it over the limit, and the requirement says where.
  spec.limits.retime = false;
  PlanResult kept = result;
  EvaluateResult(spec, *loaded.robot, outcome, &kept);
  EXPECT_FALSE(FindRequirement(kept.report, "acceleration_limits").met);
  EXPECT_THAT(FindRequirement(kept.report, "acceleration_limits").detail, HasSubstr("exceeded by"));
}

TEST(AccelerationLimitsTest, OneFactorPerIntervalAndBadValuesAreRefused) {
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("fig3_goal_config"), {"limits.max_acceleration=2"});
  ProblemBuilder builder(loaded.spec, loaded.robot, 1.0);
  builder.Build(Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().initial);
  EXPECT_EQ(builder.num_residual_blocks("acceleration_limits"),
            loaded.spec.trajectory.support_states - 1);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"limits.max_acceleration=-1", "limits.max_acceleration"},
      {"limits.max_acceleration=0", "limits.max_acceleration"},
      {"limits.max_acceleration=[1, 2]", "limits.max_acceleration"},
      {"limits.max_acceleration=.nan", "limits.max_acceleration"},
      {"limits.max_acceleration=fast", "limits.max_acceleration"},
      {"limits.acceleration_margin=-0.1", "limits.acceleration_margin"},
  };
  test::ExpectEachOverrideRefused(ScenarioPath("fig3_goal_config"), bad);
}

}  // namespace
}  // namespace manipopt
