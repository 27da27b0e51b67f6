// ProblemBuilder: which residual blocks each key adds, how held boundary states enter the
// problem, and that the per-factor costs add up to the total.
#include <manipopt/solver/gp/problem_builder.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include <ceres/cost_function.h>
#include <ceres/problem.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/max_manipulability.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt {
namespace {

std::string Scenario(const std::string& name) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

// The collision scene ProblemBuilder needs when `spec` checks collision, else null.
std::shared_ptr<const CollisionScene> SceneFor(const ProblemSpec& spec,
                                               const LoadedProblem& loaded) {
  if (!spec.CollisionActive()) return nullptr;
  return std::make_shared<const CollisionScene>(
      MakeCollisionScene(spec, *loaded.robot, *loaded.geometry));
}

// A built problem of a scenario with overrides, from its straight-line initialisation.
struct Built {
  LoadedProblem loaded;
  std::unique_ptr<ProblemBuilder> builder;
};
Built Build(const std::string& scenario, const std::vector<std::string>& overrides) {
  Built b{LoadProblem(Scenario(scenario), overrides), nullptr};
  const double m_max = EstimateMaxManipulability(*b.loaded.robot, ManipulabilityRows::kAll);
  b.builder = std::make_unique<ProblemBuilder>(b.loaded.spec, b.loaded.robot, m_max,
                                               SceneFor(b.loaded.spec, b.loaded));
  b.builder->Build(InitialTrajectory(b.loaded.spec));
  return b;
}

double TotalCost(ProblemBuilder* builder) {
  double cost = 0.0;
  builder->problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr, nullptr);
  return cost;
}

TEST(ProblemBuilderTest, EachKeyAddsItsResidualBlocks) {
  // Fig. 3 without interpolated points: 11 support states, start and goal held, its duration
  // left to the planner (retiming may act).
  const std::vector<std::string> base = {"trajectory.interpolated_per_interval=0",
                                         "trajectory.duration=auto"};
  Built b = Build("fig3_goal_config", base);
  const int count = b.loaded.spec.trajectory.support_states;
  ProblemBuilder& builder = *b.builder;
  EXPECT_EQ(builder.num_residual_blocks("gp_prior"), count - 1);
  EXPECT_EQ(builder.num_residual_blocks("start_prior"), 0);  // held: no factor
  EXPECT_EQ(builder.num_residual_blocks("goal_prior"), 0);
  // Position-only factors skip the two held positions; velocity limits apply everywhere; the
  // position limits' peak factors sit on every interval (speed peaks only where retiming may not
  // act: a given duration, timed waypoints, a tip path).
  EXPECT_EQ(builder.num_residual_blocks("manipulability"), count - 2);
  EXPECT_EQ(builder.num_residual_blocks("joint_limits"), count - 2 + count - 1);
  EXPECT_EQ(builder.num_residual_blocks("velocity_limits"), count);
  EXPECT_EQ(builder.num_residual_blocks("obstacles"), 0);
  EXPECT_EQ(builder.num_residual_blocks("state_prior"), 0);
  EXPECT_EQ(builder.num_residual_blocks("end_effector"), 0);
  EXPECT_EQ(builder.num_residual_blocks(),
            3 * count - 4 + 2 * (count - 1));  // the sum of the groups above
  EXPECT_EQ(builder.num_parameters(), count * 12);

  // Interpolated points: one more block per interval and kind.
  Built interpolated = Build("fig3_goal_config", {"trajectory.duration=auto"});
  EXPECT_EQ(interpolated.builder->num_residual_blocks("manipulability"), 2 * count - 3);
  EXPECT_EQ(interpolated.builder->num_residual_blocks("velocity_limits"), 2 * count - 1);
  // With the duration given (Fig. 3 as shipped), or timed waypoints, one speed peak factor per
  // interval besides.
  EXPECT_EQ(Build("fig3_goal_config", {}).builder->num_residual_blocks("velocity_limits"),
            2 * count - 1 + count - 1);
  Built timed = Build("ur10_tip_waypoints", {});
  const int timed_count = timed.loaded.spec.trajectory.support_states;
  EXPECT_EQ(timed.builder->num_residual_blocks("velocity_limits"),
            2 * timed_count - 1 + timed_count - 1);
  // Keys that switch factors off or on.
  EXPECT_EQ(Build("fig3_goal_config",
                  {"trajectory.interpolated_per_interval=0", "manipulability.enabled=false"})
                .builder->num_residual_blocks("manipulability"),
            0);
  EXPECT_EQ(
      Build("fig3_goal_config", {"trajectory.interpolated_per_interval=0", "limits.velocity=false"})
          .builder->num_residual_blocks("velocity_limits"),
      0);
  Built priors = Build("fig3_goal_config", {"trajectory.interpolated_per_interval=0",
                                            "state_priors=[{index: 3}, {index: 7}]"});
  EXPECT_EQ(priors.builder->num_residual_blocks("state_prior"), 2);
  Built soft = Build("fig3_goal_config", {"trajectory.interpolated_per_interval=0",
                                          "start.fixed=false", "goal.velocity_fixed=false"});
  EXPECT_EQ(soft.builder->num_residual_blocks("start_prior"), 1);
  EXPECT_EQ(soft.builder->num_residual_blocks("goal_prior"), 1);
  EXPECT_EQ(soft.builder->num_residual_blocks("manipulability"), count - 1);  // start free
  Built table = Build("fig4_table_obstacle_waypoints", {"trajectory.interpolated_per_interval=0"});
  EXPECT_EQ(table.builder->num_residual_blocks("obstacles"), count - 2);
}

// Free directions of each support state's block, start to goal.
std::vector<int> TangentSizes(ProblemBuilder* builder, int count) {
  std::vector<int> sizes;
  for (int i = 0; i < count; ++i) {
    sizes.push_back(builder->problem().ParameterBlockTangentSize(builder->state_block(i)));
  }
  return sizes;
}

TEST(ProblemBuilderTest, HeldStatesAreConstantComponents) {
  Built b = Build("fig3_goal_config", {});
  const ProblemSpec& spec = b.loaded.spec;
  const int count = spec.trajectory.support_states;
  // Start and goal at rest, held: no free direction is left in their blocks, and they carry
  // the spec's values exactly.
  std::vector<int> sizes = TangentSizes(b.builder.get(), count);
  EXPECT_EQ(sizes.front(), 0);
  EXPECT_EQ(sizes.back(), 0);
  for (int i = 1; i + 1 < count; ++i) EXPECT_EQ(sizes[i], 12) << i;
  const Trajectory current = b.builder->CurrentTrajectory();
  EXPECT_EQ(current.positions().front(), spec.start.position);
  EXPECT_EQ(current.positions().back(), spec.goal.position);
  EXPECT_TRUE(current.velocities().front().isZero(0.0));
  // A free start velocity leaves its 6 directions; a soft start position all 12.
  Built velocity_free = Build("fig3_goal_config", {"start.velocity=free"});
  EXPECT_EQ(TangentSizes(velocity_free.builder.get(), count).front(), 6);
  Built soft = Build("fig3_goal_config", {"start.fixed=false", "start.velocity=free"});
  EXPECT_EQ(TangentSizes(soft.builder.get(), count).front(), 12);
  EXPECT_EQ(TangentSizes(soft.builder.get(), count).back(), 0);
}

// What Ceres reports for a parameter without an upper bound.
constexpr double kNoBound = std::numeric_limits<double>::max();

TEST(ProblemBuilderTest, SupportStatesAreBoundedExceptHeldComponents) {
  // A warm start at 1.5× the speed limit on every support state after the first, one state
  // past a joint's upper limit, and a held start (position fixed, velocity given): the free
  // components are clamped and bounded at the joint limits and ±v_max; the held ones keep
  // their values and get no bound (they are constants of the problem).
  LoadedProblem loaded =
      LoadProblem(Scenario("fig3_goal_config"), {"start.velocity=[1,0,0,0,0,0]"});
  const ProblemSpec& spec = loaded.spec;
  const RobotModel& robot = *loaded.robot;
  const int n = robot.num_joints();
  Trajectory initial = InitialTrajectory(spec);
  std::vector<Eigen::VectorXd> positions = initial.positions(), velocities = initial.velocities();
  for (size_t i = 1; i < velocities.size(); ++i) {
    for (int j = 0; j < n; ++j) velocities[i][j] = 1.5 * spec.MaxVelocity(robot, j);
  }
  positions[3][1] = robot.joints()[1].upper + 0.5;
  initial = Trajectory(initial.times(), positions, velocities);
  const double m_max = EstimateMaxManipulability(robot, ManipulabilityRows::kAll);
  ProblemBuilder builder(spec, loaded.robot, m_max, SceneFor(spec, loaded));
  builder.Build(initial);
  ceres::Problem& problem = builder.problem();
  const Trajectory current = builder.CurrentTrajectory();
  EXPECT_EQ(current.velocities().front()[0], 1.0);
  EXPECT_EQ(current.positions().front(), spec.start.position);
  EXPECT_EQ(problem.GetParameterUpperBound(builder.state_block(0), 0), kNoBound);
  EXPECT_EQ(problem.GetParameterUpperBound(builder.state_block(0), n), kNoBound);
  EXPECT_EQ(current.positions()[3][1], robot.joints()[1].upper);
  for (int i = 1; i + 1 < spec.trajectory.support_states; ++i) {
    for (int j = 0; j < n; ++j) {
      const double v = spec.MaxVelocity(robot, j);
      EXPECT_EQ(current.velocities()[i][j], v) << i << ", " << j;
      EXPECT_EQ(problem.GetParameterUpperBound(builder.state_block(i), n + j), v);
      EXPECT_EQ(problem.GetParameterLowerBound(builder.state_block(i), n + j), -v);
      EXPECT_EQ(problem.GetParameterUpperBound(builder.state_block(i), j), robot.joints()[j].upper);
      EXPECT_EQ(problem.GetParameterLowerBound(builder.state_block(i), j), robot.joints()[j].lower);
    }
  }
  // Without limits, no bounds.
  Built unlimited = Build("fig3_goal_config", {"limits.velocity=false", "limits.position=false"});
  for (int k : {0, n}) {
    EXPECT_EQ(
        unlimited.builder->problem().GetParameterUpperBound(unlimited.builder->state_block(1), k),
        kNoBound);
  }
}

TEST(ProblemBuilderTest, FactorCostsSumToTheTotalCost) {
  for (const std::string scenario : {"fig3_goal_config", "fig4_table_obstacle_waypoints"}) {
    Built b = Build(scenario, {"state_priors=[{index: 3, covariance: 1e-3}]"});
    const std::map<std::string, double> costs = b.builder->FactorCosts();
    double sum = 0.0;
    for (const auto& [group, cost] : costs) {
      EXPECT_GE(cost, 0.0) << group;
      sum += cost;
    }
    const double total = TotalCost(b.builder.get());
    EXPECT_GT(total, 0.0) << scenario;
    EXPECT_NEAR(sum, total, 1e-12 * total) << scenario;
  }
}

TEST(ProblemBuilderTest, EveryResidualBlockIsWhatCeresSafetyChecksWouldAccept) {
  // The builder turns Ceres' per-block checks off: each block's parameter blocks must be
  // distinct, known to the problem, and of the sizes its cost function declares, and its
  // residuals finite at the initial trajectory.
  for (const auto& [scenario, overrides] :
       std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"fig3_goal_config", {}},
           {"fig4_table_obstacle", {}},
           {"ur10_acceleration_limits", {}},
           {"ur10_tip_waypoints", {}},
           {"fig3_goal_config", {"trajectory.interpolated_per_interval=0", "goal.fixed=false"}}}) {
    Built b = Build(scenario, overrides);
    ceres::Problem& problem = b.builder->problem();
    std::vector<ceres::ResidualBlockId> blocks;
    problem.GetResidualBlocks(&blocks);
    ASSERT_EQ(static_cast<int>(blocks.size()), b.builder->num_residual_blocks());
    for (ceres::ResidualBlockId block : blocks) {
      std::vector<double*> parameters;
      problem.GetParameterBlocksForResidualBlock(block, &parameters);
      const ceres::CostFunction* cost = problem.GetCostFunctionForResidualBlock(block);
      ASSERT_EQ(parameters.size(), cost->parameter_block_sizes().size()) << scenario;
      for (size_t i = 0; i < parameters.size(); ++i) {
        EXPECT_TRUE(problem.HasParameterBlock(parameters[i])) << scenario;
        EXPECT_EQ(problem.ParameterBlockSize(parameters[i]), cost->parameter_block_sizes()[i]);
        for (size_t j = 0; j < i; ++j) EXPECT_NE(parameters[i], parameters[j]) << scenario;
      }
      std::vector<double> residuals(cost->num_residuals());
      EXPECT_TRUE(cost->Evaluate(parameters.data(), residuals.data(), nullptr)) << scenario;
      for (double r : residuals) EXPECT_TRUE(std::isfinite(r)) << scenario;
    }
  }
}

TEST(ProblemBuilderTest, RefusesMisuse) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"));
  EXPECT_THROW(ProblemBuilder(loaded.spec, nullptr, 0.3), Error);
  EXPECT_THROW(ProblemBuilder(loaded.spec, loaded.robot, 0.0), Error);
  EXPECT_THROW(ProblemBuilder(loaded.spec, loaded.robot, std::nan("")), Error);
  ProblemBuilder builder(loaded.spec, loaded.robot, 0.3);
  EXPECT_EQ(builder.num_residual_blocks(), 0);
  EXPECT_THROW(builder.problem(), std::logic_error);
  ProblemSpec short_spec = loaded.spec;
  short_spec.trajectory.support_states = 5;
  EXPECT_THROW(builder.Build(InitialTrajectory(short_spec)), Error);
  // A reaching spec whose goal configuration was never resolved (Plan does that).
  const LoadedProblem reach = LoadProblem(Scenario("ur10_reach_position"));
  EXPECT_THROW(ProblemBuilder(reach.spec, reach.robot, 0.3), Error);
}

}  // namespace
}  // namespace manipopt
