// The planner on the Fig. 3 scenario: what the paper's figure shows, asserted.
#include <manipopt/solver/planner.h>
#include <manipopt/solver/timing.h>

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/spec/config_loader.h>
#include "test_support.h"

namespace manipopt {
namespace {

const std::string kFig3 =
    std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml";

PlanResult Solve(const std::vector<std::string>& overrides = {}) {
  const LoadedProblem loaded = LoadProblem(kFig3, overrides);
  return Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
}

TEST(PlannerTest, Fig3RaisesManipulabilityAndMeetsEveryRequirement) {
  const PlanResult result = Solve();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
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

TEST(PlannerTest, WithoutFiguresThePlanAndItsRequirementsAreTheSame) {
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig4_table_obstacle.yaml");
  Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  const PlanResult full = planner.Plan();
  planner.set_figures(false);
  const PlanResult lean = planner.Plan();
  ASSERT_EQ(lean.optimized.num_support_states(), full.optimized.num_support_states());
  for (int i = 0; i < full.optimized.num_support_states(); ++i) {
    EXPECT_EQ(lean.optimized.positions()[i], full.optimized.positions()[i]);
  }
  ASSERT_EQ(lean.report.requirements.size(), full.report.requirements.size());
  for (size_t k = 0; k < full.report.requirements.size(); ++k) {
    EXPECT_EQ(lean.report.requirements[k].met, full.report.requirements[k].met);
    EXPECT_EQ(lean.report.requirements[k].detail, full.report.requirements[k].detail);
  }
  EXPECT_EQ(lean.report.status, full.report.status);
  // The figures are left out, the sample times (where the checks looked) kept.
  EXPECT_GT(full.report.manipulability_optimized.avg, 0.0);
  EXPECT_EQ(lean.report.manipulability_optimized.avg, 0.0);
  EXPECT_TRUE(lean.optimized_samples.manipulability.empty());
  EXPECT_EQ(lean.optimized_samples.times, full.optimized_samples.times);
}

TEST(PlannerTest, FineGridsSolveCoarseToFineAndKeepTheCoarseQuality) {
  // 641 support states: from the straight line, LM's relative stopping test ended at m avg
  // 0.291 (0.86× the 41-state optimum); coarse to fine (161, then 41 states first) keeps it.
  const PlanResult coarse = Solve({"trajectory.support_states=41"});
  const PlanResult fine = Solve({"trajectory.support_states=641"});
  EXPECT_EQ(fine.report.status, PlanStatus::kSolved) << fine.report.termination;
  EXPECT_GE(fine.report.manipulability_optimized.avg,
            0.97 * coarse.report.manipulability_optimized.avg);
  EXPECT_EQ(fine.optimized.num_support_states(), 641);
  // The report's initial trajectory is still the straight line, not a coarse optimum.
  EXPECT_NEAR(fine.report.manipulability_initial.avg, coarse.report.manipulability_initial.avg,
              1e-12);
  // The iterations of every level are counted.
  EXPECT_GT(fine.report.iterations, coarse.report.iterations);
  // State priors name support states of the full grid: no coarse levels then.
  const std::vector<std::string> prior = {"trajectory.support_states=161",
                                          "state_priors.0.index=80"};
  std::vector<std::string> plain = prior;
  plain.push_back("solver.coarse_to_fine=false");
  EXPECT_EQ(Solve(prior).report.iterations, Solve(plain).report.iterations);
}

TEST(PlannerTest, AFinerLevelStartsAtTheTrustRadiusWhereTheCoarserOneStopped) {
  // From a timid first radius the 41-state level grows its trust region as it goes. The
  // 161-state level then continues from that radius, not from the configured one: 5 more
  // iterations, where restarting at 1e-2 took 18.
  const std::string timid = "solver.initial_trust_region_radius=1e-2";
  const PlanResult coarse = Solve({"trajectory.support_states=41", timid});
  const PlanResult fine = Solve({"trajectory.support_states=161", timid});
  ASSERT_EQ(fine.report.status, PlanStatus::kSolved) << fine.report.termination;
  EXPECT_LE(fine.report.iterations - coarse.report.iterations, 10);
  EXPECT_GE(fine.report.manipulability_optimized.avg,
            0.97 * coarse.report.manipulability_optimized.avg);
}

TEST(PlannerTest, SmallerCovarianceGivesHigherAverageAndHigherSmoothnessCost) {
  // The paper's Fig. 3d trade-off, with every requirement (speed limits included) met.
  double previous_m = INFINITY, previous_smoothness = INFINITY;
  for (const char* covariance : {"1e-4", "2e-4", "3e-4"}) {
    const PlanResult result = Solve({std::string("manipulability.covariance=") + covariance});
    EXPECT_EQ(result.report.status, PlanStatus::kSolved) << covariance;
    EXPECT_LT(result.report.manipulability_optimized.avg, previous_m) << covariance;
    EXPECT_LT(result.report.smoothness_optimized, previous_smoothness) << covariance;
    previous_m = result.report.manipulability_optimized.avg;
    previous_smoothness = result.report.smoothness_optimized;
  }
}

TEST(PlannerTest, AtThePapersQcEverySigmaSRisesAtTheSpeedLimit) {
  // Why the scenario's Qc is 1e-3, not the paper's 1e5 (docs/results.md): at 1e5 the prior is
  // inert, and every Σ_S leaves the singular start at the UR10's speed limit (π rad/s, less the
  // 0.03 rad/s margin the hinges pull to, within 0.06 rad/s), so the limit, not Σ_S, sets the
  // smoothness cost. At 1e-3 none comes within 0.3 rad/s of it.
  for (const char* covariance : {"1e-4", "2e-4", "3e-4"}) {
    const std::string sigma = std::string("manipulability.covariance=") + covariance;
    EXPECT_GT(Solve({sigma, "trajectory.qc=1e5"}).report.max_joint_speed, M_PI - 0.09)
        << covariance;
    EXPECT_LT(Solve({sigma}).report.max_joint_speed, M_PI - 0.3) << covariance;
  }
}

TEST(PlannerTest, SupportStatesNeverExceedTheSpeedLimitWhereItBinds) {
  // At the paper's Qc the speed limit binds (the test above). The support speeds are Ceres
  // parameter bounds, so no support state exceeds it at all, even with hinges so soft
  // (σ = 0.1 rad/s) that alone they would let the manipulability pull through.
  for (const char* hinge : {"limits.covariance=1e-6", "limits.covariance=1e-2"}) {
    const LoadedProblem loaded =
        LoadProblem(kFig3, {"trajectory.qc=1e5", "limits.retime=false", hinge});
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    double fastest = 0.0;
    for (const Eigen::VectorXd& v : result.optimized.velocities()) {
      for (int j = 0; j < v.size(); ++j) {
        const double limit = loaded.spec.MaxVelocity(*loaded.robot, j);
        EXPECT_LE(std::abs(v[j]), limit) << hinge << ", joint " << j;
        fastest = std::max(fastest, std::abs(v[j]) / limit);
      }
    }
    EXPECT_GT(fastest, 0.97) << hinge;  // it does bind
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
  EXPECT_EQ(result.report.status, PlanStatus::kSolved);
  EXPECT_NEAR(result.report.manipulability_optimized.avg, result.report.manipulability_initial.avg,
              1e-3);
}

TEST(PlannerTest, UnusualButValidConfigsSolveToFiniteResults) {
  // Every optional branch of the builder at once, on a 3-joint arm (n < 6 rows) and on the
  // 7-joint Panda: soft start, free velocities, an intermediate prior, waypoints, translational
  // rows, per-joint speed limits, a dense solver. Each must end with finite numbers, no crash.
  const std::string robots = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots";
  const std::vector<std::string> configs = {
      "robot: {urdf: planar3.urdf}\n"
      "trajectory: {duration: 4, support_states: 5, interpolated_per_interval: 2, qc: [[1, 0, 0], "
      "[0, 1, 0], [0, 0, 1]]}\n"
      "start: {position: [0, 0.5, 0.5], fixed: false, velocity: free}\n"
      "goal: {position: [1, 0.5, -0.5], velocity_covariance: 1e-2}\n"
      "manipulability: {covariance: 1e-3, c: 0.1, rows: translational, interpolated: false}\n"
      "state_priors: [{index: 2, mean: initial, covariance: 1e-2, velocity_covariance: 1}]\n"
      "limits: {margin: 0.01, max_velocity: [1, 1, 1]}\n"
      "initialization: {method: waypoints, waypoints: [[0.5, 0.5, 0]]}\n"
      "solver: {linear_solver: dense_qr, max_iterations: 20}\n",
      "robot: {urdf: panda.urdf, tip: panda_hand_tcp}\n"
      "trajectory: {support_states: 6, interpolated_per_interval: 3}\n"
      "start: {position: [0, -0.3, 0, -2.2, 0, 2.0, 0.78]}\n"
      "goal: {position: [0.5, 0.2, 0.1, -1.8, 0.3, 1.8, 0.5]}\n"
      "manipulability: {rows: rotational, m_max: 2.0}\n"
      "limits: {interpolated: false}\n",
      "robot: {urdf: ur10.urdf}\n"
      "trajectory: {support_states: 2, interpolated_per_interval: 0}\n"
      "start: {position: [0, 0, 0, 0, 0, 0]}\n"  // exactly doubly singular
      "goal: {position: [0, 0, 0, 0, 0, 0]}\n"
      "manipulability: {enabled: false}\n"};
  for (const std::string& yaml : configs) {
    SCOPED_TRACE(yaml);
    const LoadedProblem loaded = LoadProblemFromString(yaml, "test.yaml", robots);
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    EXPECT_NE(result.report.status, PlanStatus::kFailed) << result.report.termination;
    EXPECT_TRUE(std::isfinite(result.report.manipulability_optimized.avg));
    EXPECT_TRUE(std::isfinite(result.report.smoothness_optimized));
    for (const JointVector& q : result.optimized_samples.positions) ASSERT_TRUE(q.allFinite());
  }
}

TEST(PlannerTest, WarnsAboutAStartWhereTheGradientVanishes) {
  // Elbow straight and wrist 2 at 0: m is second order there (the kinematics tests show why).
  const PlanResult on = Solve({"start.position=[0.3, -1.2, 0, -1.9, 0, 0.4]"});
  ASSERT_FALSE(on.report.warnings.empty());
  EXPECT_NE(on.report.warnings[0].find("support state 0"), std::string::npos);
  EXPECT_TRUE(Solve().report.warnings.empty());  // a simple singularity is not flagged
}

TEST(PlannerTest, EndEffectorGoalIsReachedWithAFreeGoalState) {
  // The goal configuration becomes a soft prior; the tip must end within 1 mm of the target.
  const PlanResult result =
      Solve({"goal.fixed=false", "end_effector={position: [0.30, 0.70, 0.75]}"});
  EXPECT_EQ(result.report.status, PlanStatus::kSolved) << result.report.termination;
  EXPECT_LT(result.report.tip_error, 1e-3);
  EXPECT_GT(result.report.goal_error, 0.01);  // the goal configuration gave way, as it may
  EXPECT_GT(result.report.factor_costs.count("end_effector"), 0u);
}

TEST(PlannerTest, PandaScenarioSolvesWithTheSameDefaults) {
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/panda_goal_config.yaml");
  const Report report = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
  EXPECT_EQ(report.status, PlanStatus::kSolved) << report.termination;
  for (const Requirement& q : report.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  EXPECT_GT(report.manipulability_optimized.avg, 1.3 * report.manipulability_initial.avg);
  EXPECT_GT(report.sigma_min_optimized.min, 0.99 * report.sigma_min_initial.min);
}

TEST(PlannerTest, RetimingNeverStretchesBeyondTheSampleLimit) {
  // 1e-4 rad/s would need a stretch to ~1e5 s, 1e7 output samples: not retimed, reported.
  LoadedProblem loaded =
      LoadProblem(kFig3, {"limits.max_velocity=1e-4", "limits.velocity_margin=0"});
  loaded.spec.trajectory.duration_given = false;  // as if the config left the 10 s default
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.retime_factor, 1.0);
  EXPECT_DOUBLE_EQ(result.optimized.end_time(), 10.0);
  EXPECT_EQ(result.report.status, PlanStatus::kRequirementsNotMet);
  bool warned = false;
  for (const std::string& w : result.report.warnings)
    warned = warned || w.find("beyond what retiming") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(PlannerTest, RetimingNeverMovesAGivenDuration) {
  // Fig. 3 in 2 s at 0.3 rad/s: the same problem retimes when its duration is left to the
  // planner, and holds T = 2 s when the config gives it (then the limit is met by the
  // optimiser, or velocity_limits fails and says so).
  const std::vector<std::string> fast = {"trajectory.duration=2", "limits.max_velocity=0.3"};
  LoadedProblem loose = LoadProblem(kFig3, fast);
  ASSERT_TRUE(loose.spec.trajectory.duration_given);
  loose.spec.trajectory.duration_given = false;
  const PlanResult retimed = Planner(loose.spec, loose.robot, loose.geometry).Plan();
  EXPECT_GT(retimed.report.retime_factor, 1.0);
  EXPECT_GT(retimed.optimized.end_time(), 2.0);

  const LoadedProblem given = LoadProblem(kFig3, fast);
  const PlanResult held = Planner(given.spec, given.robot, given.geometry).Plan();
  EXPECT_LE(held.report.retime_factor, 1.0);  // 0: retiming did not apply
  EXPECT_DOUBLE_EQ(held.optimized.end_time(), 2.0);
  EXPECT_DOUBLE_EQ(held.optimized_samples.times.back(), 2.0);
  const Requirement* speed = nullptr;
  for (const Requirement& q : held.report.requirements) {
    if (q.name == "velocity_limits") speed = &q;
  }
  ASSERT_NE(speed, nullptr);
  const double tolerance = given.spec.requirements.limit_tolerance;
  EXPECT_EQ(speed->met, held.report.max_joint_speed <= 0.3 + tolerance) << speed->detail;
  if (!speed->met) {
    EXPECT_EQ(held.report.status, PlanStatus::kRequirementsNotMet);
  }
}

TEST(PlannerTest, UnmetRequirementIsReported) {
  // A 0.05 rad/s limit cannot be met over this motion in 10 s with the stiff default hinge
  // fighting the manipulability factor: without retiming, the report must say which
  // requirement failed.
  const PlanResult result = Solve({"limits.max_velocity=0.05", "limits.retime=false"});
  EXPECT_EQ(result.report.status, PlanStatus::kRequirementsNotMet);
  bool velocity_flagged = false;
  for (const Requirement& q : result.report.requirements) {
    if (q.name == "velocity_limits") velocity_flagged = !q.met;
  }
  EXPECT_TRUE(velocity_flagged);
}

}  // namespace
}  // namespace manipopt

namespace manipopt {
namespace {

TEST(WarmStartTest, ReplanningFromThePreviousPlanIsFasterAndAsGood) {
  const LoadedProblem loaded = LoadProblem(kFig3);
  const PlanResult first = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  // The goal moves by 0.05 rad on two joints: replan cold and from the previous plan.
  const LoadedProblem moved =
      LoadProblem(kFig3, {"goal.position=[1.05, -1.4, 0.95, -1.2, -1.5707963, 0.5]"});
  const Planner replanner(moved.spec, moved.robot, moved.geometry);
  const PlanResult cold = replanner.Plan();
  const PlanResult warm = replanner.Plan(first.optimized);
  EXPECT_EQ(warm.report.status, PlanStatus::kSolved) << warm.report.termination;
  for (const Requirement& q : warm.report.requirements)
    EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  EXPECT_LT(warm.report.iterations, cold.report.iterations);
  EXPECT_NEAR(warm.report.manipulability_optimized.avg, cold.report.manipulability_optimized.avg,
              0.02 * cold.report.manipulability_optimized.avg);
  // The held goal is the new one, not the warm start's.
  EXPECT_LT((warm.optimized.positions().back() - moved.spec.goal.position).norm(), 1e-12);
  // From its own optimum a plan stays there.
  const PlanResult again =
      Planner(loaded.spec, loaded.robot, loaded.geometry).Plan(first.optimized);
  EXPECT_LT(again.report.iterations, first.report.iterations);
  EXPECT_GE(again.report.manipulability_optimized.avg,
            first.report.manipulability_optimized.avg - 1e-4);

  // A warm start of another length is stretched onto the grid.
  const PlanResult stretched =
      Planner(loaded.spec, loaded.robot, loaded.geometry).Plan(Stretched(first.optimized, 2.0));
  EXPECT_EQ(stretched.report.status, PlanStatus::kSolved);
  EXPECT_DOUBLE_EQ(stretched.optimized.end_time(), loaded.spec.trajectory.duration);

  // Unusable warm starts are errors naming "initial".
  const Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  for (const Trajectory& bad :
       {Trajectory(),
        Trajectory({0.0, 1.0}, {Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)},
                   {Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)}),
        Trajectory({0.0, 1.0}, {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Constant(6, NAN)},
                   {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)})}) {
    try {
      planner.Plan(bad);
      FAIL() << "accepted an unusable warm start";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "initial");
    }
  }
}

TEST(WarmStartTest, ReachingKeepsTheWarmStartsGoalConfiguration) {
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/ur10_reach_position.yaml";
  const LoadedProblem loaded = LoadProblem(scenario);
  const PlanResult first = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const LoadedProblem moved = LoadProblem(scenario, {"goal.end_effector=[0.52, 0.6, 0.4]"});
  const PlanResult warm = Planner(moved.spec, moved.robot, moved.geometry).Plan(first.optimized);
  EXPECT_EQ(warm.report.status, PlanStatus::kSolved) << warm.report.termination;
  EXPECT_EQ(warm.report.ik_solutions, 0);  // no inverse kinematics
  EXPECT_LT(warm.report.tip_error, moved.spec.requirements.tip_tolerance);
}

}  // namespace
}  // namespace manipopt
