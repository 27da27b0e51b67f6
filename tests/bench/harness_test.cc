// The Table I harness: seeded starts are feasible and reproducible; every method runs on the
// same starts; the summaries follow the documented definitions; the CSVs have the documented
// columns and never a "nan".
#include "harness/harness.h"
#include "harness/clutter.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/spec/config_loader.h>
#include "cli/cli_support.h"

namespace manipopt::bench {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(HarnessTest, StartsAreFeasibleAndReproducible) {
  const BenchmarkOptions options;
  const BaseProblem base = MakeBaseProblem(options, Method::kGpInterp);
  const StartSampling a = RandomFeasibleStarts(*base.robot, options.goal, 20, 7);
  const StartSampling b = RandomFeasibleStarts(*base.robot, options.goal, 20, 7);
  const StartSampling c = RandomFeasibleStarts(*base.robot, options.goal, 20, 8);
  ASSERT_EQ(a.starts.size(), 20u);
  EXPECT_GE(a.draws, 20);
  EXPECT_EQ(a.starts, b.starts);
  EXPECT_NE(a.starts.front(), c.starts.front());
  KinematicsData data(*base.robot);
  for (const Eigen::VectorXd& q : a.starts) {
    EXPECT_TRUE(base.robot->WithinLimits(q));
    EXPECT_LE(q.cwiseAbs().maxCoeff(), M_PI);
    ComputeForwardKinematics(*base.robot, q, &data);
    EXPECT_GE(data.tip_pose.translation().z(), 0.05);
    EXPECT_GE((data.tip_pose.translation() - options.goal).norm(), 0.2);
  }
}

TEST(HarnessTest, BaseProblemsCarryTheTableISettings) {
  BenchmarkOptions options;
  options.inits = 7;
  const ProblemSpec no_interp = MakeBaseProblem(options, Method::kGpNoInterp).spec;
  const ProblemSpec interp = MakeBaseProblem(options, Method::kGpInterp).spec;
  EXPECT_EQ(interp.trajectory.support_states, 50);
  EXPECT_DOUBLE_EQ(interp.trajectory.qc_scale, 1e6);
  EXPECT_DOUBLE_EQ(interp.manipulability.covariance, 0.0013);
  EXPECT_DOUBLE_EQ(interp.goal.covariance, 1e-3);
  EXPECT_DOUBLE_EQ(interp.output.dt, 0.02);
  EXPECT_DOUBLE_EQ(interp.limits.max_velocity[0], M_PI / 3);
  EXPECT_TRUE(interp.trajectory.auto_duration);
  EXPECT_TRUE(interp.goal.reach);
  EXPECT_EQ(interp.initialization.ik_solutions, 7);
  EXPECT_TRUE(interp.manipulability.interpolated);
  EXPECT_FALSE(no_interp.manipulability.interpolated);
  EXPECT_EQ(MakeBaseProblem(options, Method::kZhangQp).spec.planner.kind,
            MethodSpec::Kind::kZhangQp);
  EXPECT_EQ(MakeBaseProblem(options, Method::kChiaveriniDls).spec.planner.kind,
            MethodSpec::Kind::kChiaveriniDls);
  // Overrides reach every method, and bad ones are errors naming the key.
  options.overrides = {"baselines.zhang_qp.kappa=3"};
  EXPECT_DOUBLE_EQ(MakeBaseProblem(options, Method::kZhangQp).spec.planner.zhang_qp.kappa, 3);
  options.overrides = {"manipulability.covariance=-1"};
  EXPECT_THROW(MakeBaseProblem(options, Method::kGpInterp), Error);
  options.overrides = {};
  options.urdf = "/no/such/robot.urdf";
  EXPECT_THROW(MakeBaseProblem(options, Method::kGpInterp), Error);
}

TEST(HarnessTest, EveryMethodRunsOnTheSameStartsAndIsSummarised) {
  BenchmarkOptions options;
  options.problems = 3;
  options.inits = 5;
  const BaseProblem base = MakeBaseProblem(options, Method::kGpInterp);
  const std::vector<Eigen::VectorXd> starts =
      RandomFeasibleStarts(*base.robot, options.goal, options.problems, options.seed).starts;
  int calls = 0;
  const std::vector<Outcome> outcomes =
      RunBenchmark(options, AllMethods(), starts, [&](int done, int total, const std::string&) {
        EXPECT_EQ(done, ++calls);
        EXPECT_EQ(total, 12);
      });
  ASSERT_EQ(outcomes.size(), 12u);
  EXPECT_EQ(calls, 12);
  std::vector<Summary> rows;
  for (Method m : AllMethods()) {
    rows.push_back(Summarise(m, outcomes));
    EXPECT_EQ(rows.back().problems, 3);
  }
  for (const Outcome& o : outcomes) {
    EXPECT_TRUE(o.solved) << ToString(o.method) << " #" << o.problem << ": " << o.failure;
    EXPECT_LE(o.vel_max, M_PI / 3 + 1e-3);
    EXPECT_GT(o.vel_avg, 0.0);
    EXPECT_LE(o.vel_avg, o.vel_max);
    EXPECT_LE(o.m_min, o.m_avg);
    EXPECT_LE(o.m_avg, o.m_max);
    EXPECT_NEAR(o.time_total_s, o.time_init_s + o.time_opt_s, 1e-12);
    const bool baseline = o.method == Method::kZhangQp || o.method == Method::kChiaveriniDls;
    if (baseline) {
      EXPECT_EQ(o.time_init_s, 0.0);
      EXPECT_EQ(o.time_build_s + o.time_evaluation_s + o.time_linear_solver_s, 0.0);
      EXPECT_EQ(o.rejected_steps, 0);
    } else {
      EXPECT_GT(o.time_init_s, 0.0);
      // The optimiser's parts fit inside its time.
      EXPECT_GT(o.time_build_s, 0.0);
      EXPECT_GT(o.time_evaluation_s, 0.0);
      EXPECT_GT(o.time_linear_solver_s, 0.0);
      EXPECT_LE(o.time_build_s + o.time_evaluation_s + o.time_linear_solver_s, o.time_opt_s);
      EXPECT_LE(o.rejected_steps, o.iterations);
    }
  }
  // The summary is the mean over solved problems of each figure.
  const Summary& interp = rows[1];
  double mean = 0;
  for (const Outcome& o : outcomes) {
    if (o.method == Method::kGpInterp) mean += o.m_avg / 3;
  }
  EXPECT_NEAR(interp.m_avg, mean, 1e-12);
  EXPECT_EQ(interp.solved, 3);

  std::ostringstream table, problems, markdown;
  WriteSummaryCsv(rows, table);
  WriteOutcomesCsv(outcomes, starts, problems);
  WriteMarkdownTable(rows, markdown);
  EXPECT_EQ(table.str().substr(0, table.str().find('\n')),
            "method,m_avg,m_min,m_max,vel_max,vel_avg,time_total_s,time_opt_s,time_init_s,solved,"
            "problems");
  for (const char* name : {"gp_no_interp,", "gp_interp,", "zhang_qp,", "chiaverini_dls,"}) {
    EXPECT_THAT(table.str(), HasSubstr(std::string("\n") + name));
  }
  const std::string problem_rows = problems.str();
  EXPECT_EQ(std::count(problem_rows.begin(), problem_rows.end(), '\n'), 13);
  EXPECT_THAT(markdown.str(), HasSubstr("| gp_interp |"));
  EXPECT_THAT(table.str() + problems.str(), Not(HasSubstr("nan")));
  // Same inputs, same quality figures (times aside).
  const std::vector<Outcome> again = RunBenchmark(options, {Method::kGpInterp}, starts, nullptr);
  EXPECT_EQ(again[0].m_avg, outcomes[3].m_avg);

  // On three threads: every outcome identical to the one-by-one run, in the same order.
  options.jobs = 3;
  int parallel_calls = 0;
  const std::vector<Outcome> parallel =
      RunBenchmark(options, AllMethods(), starts, [&](int done, int, const std::string&) {
        EXPECT_EQ(done, ++parallel_calls);  // one thread at a time, counted in order
      });
  ASSERT_EQ(parallel.size(), outcomes.size());
  EXPECT_EQ(parallel_calls, 12);
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const Outcome &a = outcomes[i], &b = parallel[i];
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.problem, b.problem);
    EXPECT_EQ(a.solved, b.solved);
    EXPECT_EQ(a.failure, b.failure);
    EXPECT_EQ(a.iterations, b.iterations) << i;
    for (auto figure : {&Outcome::m_avg, &Outcome::m_min, &Outcome::m_max, &Outcome::vel_max,
                        &Outcome::vel_avg, &Outcome::duration_s, &Outcome::tip_error}) {
      EXPECT_EQ(a.*figure, b.*figure) << i;
    }
  }
}

TEST(HarnessTest, ASolveThatCrossesAPositionLimitIsStiffenedUntilItDoesNot) {
  // iiwa14, seed 1, with hinges 100× softer (in σ) than the default, so that the crossings are
  // large whatever the compiler's rounding. Problem 45: the full grid takes joint 3 past its
  // limit by 0.03 rad; stiffened and re-solved, the plan keeps within it.
  BenchmarkOptions options;
  options.urdf = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/iiwa14.urdf";
  BaseProblem base = MakeBaseProblem(options, Method::kGpInterp);
  const std::vector<Eigen::VectorXd> starts =
      RandomFeasibleStarts(*base.robot, options.goal, 48, options.seed).starts;
  base.spec.limits.covariance = 1e-2;  // σ = 0.1 rad
  auto expect_within_limits = [](const PlanResult& result) {
    EXPECT_EQ(result.report.status, PlanStatus::kSolved);
    for (const Requirement& r : result.report.requirements) {
      if (r.name == "position_limits") {
        EXPECT_TRUE(r.met) << r.detail;
      }
    }
  };
  base.spec.start.position = starts[45];
  const PlanResult stiffened = Planner(base.spec, base.robot).Plan();
  EXPECT_THAT(stiffened.report.warnings,
              ::testing::Contains(HasSubstr("crossed the position limit of joint 'iiwa_joint_")));
  expect_within_limits(stiffened);
  // Problem 47: only the 13-state level of coarse to fine crosses a limit (joint 3, where
  // re-solving that level six times left the excess at 6.5 mrad). That level just warms up the
  // full grid, which checks for itself: nothing is re-solved, and the plan keeps within it.
  base.spec.start.position = starts[47];
  const PlanResult warmed = Planner(base.spec, base.robot).Plan();
  EXPECT_THAT(warmed.report.warnings,
              ::testing::Not(::testing::Contains(HasSubstr("crossed the position limit"))));
  expect_within_limits(warmed);
}

TEST(HarnessTest, ATipGoalNextToAJointLimitKeepsTheGoalStateWithinIt) {
  // iiwa14 problem 38 of seed 7: the chosen IK goal sits by joint 2's limit, and the stiff tip
  // factor held the last support state 1.7 mrad past it however stiff the limit hinges were
  // made. Support positions are parameter bounds, so the redundant arm reaches the tip
  // another way.
  BenchmarkOptions options;
  options.urdf = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/iiwa14.urdf";
  options.seed = 7;
  BaseProblem base = MakeBaseProblem(options, Method::kGpInterp);
  base.spec.start.position =
      RandomFeasibleStarts(*base.robot, options.goal, 39, options.seed).starts[38];
  const PlanResult result = Planner(base.spec, base.robot).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved);
  for (const Requirement& r : result.report.requirements) {
    if (r.name == "position_limits") {
      EXPECT_TRUE(r.met) << r.detail;
    }
  }
}

TEST(HarnessTest, TheBundledTable1ScenarioIsTheHarnessProblemZero) {
  // configs/scenarios/table1_reach_ur10.yaml lets a user rerun one Table I problem with
  // `manipopt solve`: it must be the harness's problem 0 of seed 1, with the same result.
  const BenchmarkOptions options;
  const BaseProblem base = MakeBaseProblem(options, Method::kGpInterp);
  const Eigen::VectorXd start = RandomFeasibleStarts(*base.robot, options.goal, 1, 1).starts[0];
  const LoadedProblem scenario =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/table1_reach_ur10.yaml");
  EXPECT_LT((scenario.spec.start.position - start).norm(), 1e-12);
  ProblemSpec spec = base.spec;
  spec.start.position = start;
  const Outcome harness = RunProblem(spec, base.robot, Method::kGpInterp, 0);
  const Outcome solve = RunProblem(scenario.spec, scenario.robot, Method::kGpInterp, 0);
  EXPECT_TRUE(solve.solved) << solve.failure;
  EXPECT_EQ(solve.m_avg, harness.m_avg);
  EXPECT_EQ(solve.duration_s, harness.duration_s);
}

TEST(HarnessTest, UnsolvedRowsHaveEmptyFieldsNotNan) {
  Outcome failed;
  failed.method = Method::kZhangQp;
  failed.solved = false;
  failed.failure = "target_reached: tip 0.5 m from the goal";
  failed.m_avg = failed.m_min = failed.m_max = std::numeric_limits<double>::quiet_NaN();
  const Summary s = Summarise(Method::kZhangQp, {failed});
  EXPECT_EQ(s.solved, 0);
  EXPECT_EQ(s.problems, 1);
  std::ostringstream csv, markdown;
  WriteSummaryCsv({s}, csv);
  WriteMarkdownTable({s}, markdown);
  EXPECT_THAT(csv.str(), HasSubstr("\nzhang_qp,,,,,,"));
  EXPECT_THAT(csv.str() + markdown.str(), Not(HasSubstr("nan")));
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(Median({4, 1, 2, 3}), 2.5);
}

TEST(HarnessCliTest, Table1WritesTheTableAndBadInputExitsTwo) {
  const std::string out = TempPath("out");
  const CliRun run = RunBinary(
      MANIPOPT_BENCH, "table1 --problems 2 --inits 3 --methods gp_interp,zhang_qp --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("| method | m avg | m min | m max | vel max | vel avg | total s | "
                                 "opt s | init s | solved |"));
  EXPECT_THAT(run.out, HasSubstr("median total time zhang_qp / gp_interp = "));
  EXPECT_THAT(run.err, HasSubstr("4/4"));  // the progress bar
  const std::string table = ReadAll(out + "/table1.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 3);
  EXPECT_THAT(table, HasSubstr("\ngp_interp,"));
  EXPECT_THAT(table, HasSubstr("\nzhang_qp,"));
  EXPECT_THAT(ReadAll(out + "/problems.csv"), HasSubstr("\ngp_interp,1,"));

  for (const auto& [arguments, fragment] : std::vector<std::pair<std::string, std::string>>{
           {"table9", "unknown command"},
           {"table1 --problems 0", "--problems: must be an integer"},
           {"table1 --goal 1,2", "--goal: needs 3 numbers"},
           {"table1 --goal 5,5,5", "--goal: no inverse-kinematics solution"},
           {"table1 --methods teleport", "--methods: unknown method teleport"},
           {"table1 --set manipulability.covariance=-1", "manipulability.covariance"},
           {"fig5 --inits 1,0", "--inits: values must be integers"},
           {"sweep gp_interp", "zhang_qp or chiaverini_dls"},
           {"table1 --robot /no/such.urdf", "/no/such.urdf"}}) {
    const CliRun bad = RunBinary(MANIPOPT_BENCH, arguments);
    EXPECT_EQ(bad.exit_code, 2) << arguments;
    EXPECT_THAT(bad.err, HasSubstr(fragment)) << arguments;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << arguments << ": " << bad.err;
  }
}

TEST(HarnessCliTest, Fig5SaysWhichRobotSeedAndProblemsItRan) {
  const std::string out = TempPath("out");
  const CliRun run =
      RunBinary(MANIPOPT_BENCH, "fig5 --problems 2 --inits 1,2 --seed 3 --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string svg = ReadAll(out + "/fig5.svg");
  EXPECT_THAT(svg, HasSubstr(">ur10, seed 3, 2 problems</text>"));
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

// The clutter generator: seeded (the same YAML for the same seed, other YAML for another), every
// problem loads as written, its start and joint goal are collision-free, and the joint goal puts
// the tip on the pose goal.
TEST(ClutterTest, ProblemsAreSeededLoadAndHaveACollisionFreeGoalOnThePose) {
  ClutterOptions options;
  options.per_family = 1;
  options.robots = {"panda", "ur10"};
  std::vector<std::string> skipped;
  const std::vector<ClutterProblem> problems = MakeClutterProblems(options, &skipped);
  EXPECT_EQ(problems.size() + skipped.size(), 2 * ClutterFamilies().size());
  EXPECT_GE(problems.size(), 8u);
  std::vector<std::string> again_skipped;
  const std::vector<ClutterProblem> again = MakeClutterProblems(options, &again_skipped);
  ASSERT_EQ(again.size(), problems.size());
  for (size_t k = 0; k < problems.size(); ++k) EXPECT_EQ(again[k].pose_yaml, problems[k].pose_yaml);
  options.seed = 2;
  EXPECT_NE(MakeClutterProblems(options, &again_skipped).front().pose_yaml,
            problems.front().pose_yaml);
  for (const ClutterProblem& p : problems) {
    const LoadedProblem pose = LoadProblemFromString(p.pose_yaml, p.name + ".yaml", ".");
    ASSERT_TRUE(pose.spec.goal.reach) << p.name;
    EXPECT_GE(pose.spec.obstacles.size(), 3u) << p.name;
    // The joint goal loads too (the loader refuses a goal in collision) and reaches the pose.
    const LoadedProblem joint = LoadProblemFromString(p.joint_yaml, p.name + ".yaml", ".");
    KinematicsData data(*joint.robot);
    ComputeForwardKinematics(*joint.robot, joint.spec.goal.position, &data);
    EXPECT_LT((data.tip_pose.translation() - pose.spec.goal.end_effector).norm(), 1e-4) << p.name;
    const CollisionScene scene = MakeCollisionScene(joint.spec, *joint.robot, *joint.geometry);
    int body = -1, obstacle = -1;
    EXPECT_GE(LeastClearance(*joint.robot, data, scene.bodies, scene.obstacles, &body, &obstacle,
                             CurrentTree(scene)),
              0.01)
        << p.name;
    for (ClutterMethod method : AllClutterMethods()) {
      EXPECT_NO_THROW(LoadProblemFromString(ClutterYaml(p, method), p.name + ".yaml", "."))
          << p.name << " " << ToString(method);
    }
  }
}

}  // namespace
}  // namespace manipopt::bench
