// The planner on the Fig. 3 scenario: what the issue asks it to show, asserted.
#include "solver/planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "solver/config_loader.h"
#include "test_support.h"

namespace manipopt {
namespace {

const std::string kFig3 =
    std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml";

PlanResult Solve(const std::vector<std::string>& overrides = {}) {
  const LoadedProblem loaded = LoadProblem(kFig3, overrides);
  return Planner(loaded.spec, loaded.robot).Plan();
}

TEST(PlannerTest, Fig3RaisesManipulabilityAndMeetsEveryRequirement) {
  const PlanResult result = Solve();
  const Report& r = result.report;
  EXPECT_EQ(r.status, "solved") << r.termination;
  EXPECT_LT(r.manipulability_initial.min, 1e-3);  // a near-singular start
  EXPECT_GE(r.manipulability_optimized.avg, 1.5 * r.manipulability_initial.avg);
  EXPECT_GT(r.sigma_min_optimized.avg, r.sigma_min_initial.avg);
  EXPECT_LT(r.start_error, 1e-9);  // start and goal held
  EXPECT_LT(r.goal_error, 1e-9);
  for (const Requirement& q : r.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  // Every output value is finite.
  for (size_t k = 0; k < result.optimized_samples.times.size(); ++k) {
    ASSERT_TRUE(result.optimized_samples.positions[k].allFinite());
    ASSERT_TRUE(std::isfinite(result.optimized_samples.manipulability[k]));
  }
}

TEST(PlannerTest, SmallerManipulabilityCovarianceGivesHigherAverage) {
  double previous = INFINITY;
  for (const char* covariance : {"1e-4", "2e-4", "3e-4"}) {
    const PlanResult result = Solve({std::string("manipulability.covariance=") + covariance});
    EXPECT_EQ(result.report.status, "solved");
    EXPECT_LT(result.report.manipulability_optimized.avg, previous) << covariance;
    previous = result.report.manipulability_optimized.avg;
  }
}

TEST(PlannerTest, SmallerCovarianceGivesHigherSmoothnessCostWhereSpeedLimitsDoNotBind) {
  // The paper's Fig. 3d trend. With the UR10's speed limits on, every Σ_S rises at the limit and
  // the smoothness cost is set by the limit, not by Σ_S (docs/results.md); without them the
  // trade-off shows.
  double previous = INFINITY;
  for (const char* covariance : {"1e-4", "2e-4", "3e-4"}) {
    const PlanResult result = Solve({std::string("manipulability.covariance=") + covariance,
                                     "limits.velocity=false"});
    EXPECT_LT(result.report.smoothness_optimized, previous) << covariance;
    previous = result.report.smoothness_optimized;
  }
}

TEST(PlannerTest, DeterministicForTheSameInput) {
  const PlanResult a = Solve(), b = Solve();
  ASSERT_EQ(a.optimized.num_support_states(), b.optimized.num_support_states());
  for (int i = 0; i < a.optimized.num_support_states(); ++i) {
    EXPECT_EQ(a.optimized.positions()[i], b.optimized.positions()[i]);
    EXPECT_EQ(a.optimized.velocities()[i], b.optimized.velocities()[i]);
  }
}

TEST(PlannerTest, WithoutManipulabilityTheStraightLineStays) {
  const PlanResult result = Solve({"manipulability.enabled=false"});
  EXPECT_EQ(result.report.status, "solved");
  EXPECT_NEAR(result.report.manipulability_optimized.avg, result.report.manipulability_initial.avg,
              1e-3);
}

TEST(PlannerTest, UnmetRequirementIsReported) {
  // A 0.1 rad/s limit cannot be met over this motion in 10 s with the stiff default hinge
  // fighting the manipulability factor: the report must say which requirement failed.
  const PlanResult result = Solve({"limits.max_velocity=0.05"});
  EXPECT_EQ(result.report.status, "requirements_not_met");
  bool velocity_flagged = false;
  for (const Requirement& q : result.report.requirements) {
    if (q.name == "velocity_limits") velocity_flagged = !q.met;
  }
  EXPECT_TRUE(velocity_flagged);
}

}  // namespace
}  // namespace manipopt
