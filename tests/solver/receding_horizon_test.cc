// ReplanFrom: the problem of going on from a time of a plan, and its warm start.
#include <manipopt/solver/receding_horizon.h>

#include <cmath>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt {
namespace {

std::string Scenario(const std::string& name) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

TEST(RecedingHorizonTest, StartsAtTheStateThenAndPlansTheRestWarm) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"));
  const PlanResult first = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  ASSERT_EQ(first.report.status, PlanStatus::kSolved);

  const double now = 3.3;  // inside an interval, while moving
  Replan replan = ReplanFrom(loaded.spec, first.optimized, now);
  Eigen::VectorXd q, qd;
  first.optimized.Evaluate(now, &q, &qd);
  ASSERT_GT(qd.norm(), 1e-3);
  EXPECT_EQ(replan.spec.start.position, q);
  EXPECT_EQ(replan.spec.start.velocity, qd);
  EXPECT_TRUE(replan.spec.start.fixed);
  EXPECT_EQ(replan.spec.start.velocity_hold, BoundarySpec::VelocityHold::kExact);
  EXPECT_NEAR(replan.spec.trajectory.duration, first.optimized.end_time() - now, 1e-12);
  EXPECT_EQ(replan.spec.trajectory.support_states, loaded.spec.trajectory.support_states);
  EXPECT_NEAR(replan.warm_start.end_time(), first.optimized.end_time() - now, 1e-12);

  replan.spec.goal.position[0] += 0.05;  // the goal moved
  const PlanResult next =
      Planner(replan.spec, loaded.robot, loaded.geometry).Plan(replan.warm_start);
  EXPECT_EQ(next.report.status, PlanStatus::kSolved) << next.report.termination;
  // The new plan leaves from where and how fast the robot is moving, and reaches the new goal.
  Eigen::VectorXd q0, qd0, qT;
  next.optimized.Evaluate(0.0, &q0, &qd0);
  next.optimized.Evaluate(next.optimized.end_time(), &qT);
  EXPECT_LT((q0 - q).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((qd0 - qd).lpNorm<Eigen::Infinity>(), 1e-9);
  EXPECT_LT((qT - replan.spec.goal.position).lpNorm<Eigen::Infinity>(), 1e-2);
  // The warm start saves work: fewer iterations than planning the first time.
  EXPECT_LT(next.report.iterations, first.report.iterations);
}

TEST(RecedingHorizonTest, PriorsBehindTheRobotAreDroppedLaterOnesMove) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig4_table_obstacle_waypoints"));
  ProblemSpec spec = loaded.spec;
  spec.state_priors.clear();
  StatePriorSpec prior;
  prior.index = 2;  // t = 2 s of 10 s on 11 states
  spec.state_priors.push_back(prior);
  prior.index = 8;  // t = 8 s
  spec.state_priors.push_back(prior);
  const Trajectory previous({0.0, 10.0}, {spec.start.position, spec.goal.position},
                            {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)});
  const Replan replan = ReplanFrom(spec, previous, 5.0);
  ASSERT_EQ(replan.spec.state_priors.size(), 1u);
  EXPECT_EQ(replan.spec.state_priors[0].index, 6);  // 3 s into the 5 s left, on 11 states
}

TEST(RecedingHorizonTest, TimedTipTargetsKeepTheirClock) {
  // Waypoints at 3 s and 7.5 s, replanned at 4 s: the first is behind, the second 3.5 s ahead.
  const LoadedProblem waypoints = LoadProblem(Scenario("ur10_tip_waypoints"));
  const PlanResult first = Planner(waypoints.spec, waypoints.robot, waypoints.geometry).Plan();
  const Replan moved = ReplanFrom(waypoints.spec, first.optimized, 4.0);
  ASSERT_EQ(moved.spec.end_effector_waypoints.size(), 1u);
  EXPECT_NEAR(moved.spec.end_effector_waypoints[0].time, 3.5, 1e-12);

  // The tip line, replanned at 3 s: the path now runs from its point at 3 s, and the tip goes
  // on along the same line.
  const LoadedProblem line = LoadProblem(Scenario("ur10_tip_line"));
  const PlanResult planned = Planner(line.spec, line.robot, line.geometry).Plan();
  ASSERT_EQ(planned.report.status, PlanStatus::kSolved);
  const Replan replan = ReplanFrom(line.spec, planned.optimized, 3.0);
  const TipPath& path = replan.spec.end_effector_path;
  ASSERT_EQ(path.times.size(), 2u);
  EXPECT_EQ(path.times.front(), 0.0);
  EXPECT_NEAR(path.times.back(), 6.0, 1e-12);
  EXPECT_TRUE(path.positions.front().isApprox(line.spec.end_effector_path.At(3.0).position));
  const PlanResult next = Planner(replan.spec, line.robot, line.geometry).Plan(replan.warm_start);
  EXPECT_EQ(next.report.status, PlanStatus::kSolved) << next.report.termination;
  EXPECT_LE(next.report.path_tracking_optimized.max_distance, 1e-3);
}

TEST(RecedingHorizonTest, RefusesATimeOutsideThePlan) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"));
  const Trajectory previous({0.0, 10.0}, {loaded.spec.start.position, loaded.spec.goal.position},
                            {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)});
  for (double now : {-1.0, 10.0, 10.0 - 1e-3, std::nan("")}) {
    try {
      ReplanFrom(loaded.spec, previous, now);
      ADD_FAILURE() << now;
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "now") << e.what();
    }
  }
  EXPECT_THROW(ReplanFrom(loaded.spec, Trajectory(), 0.0), Error);
}

}  // namespace
}  // namespace manipopt
