// The Fig. 4 scenario and the collision machinery around the planner: what the paper's figure must
// show, asserted; the dense check; the RRT-Connect initialisation's determinism.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/gp/sampling_planner.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/result_evaluation.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/timing.h>

namespace manipopt {
namespace {

void ParseJointList(const std::string& text, Eigen::VectorXd* q) {
  std::vector<double> values;
  std::stringstream in(text.substr(1, text.size() - 2));
  for (std::string item; std::getline(in, item, ',');) values.push_back(std::stod(item));
  *q = Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::string Scenario(const std::string& name) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

PlanResult Solve(const std::string& scenario, const std::vector<std::string>& overrides = {}) {
  const LoadedProblem loaded = LoadProblem(Scenario(scenario), overrides);
  return Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
}

const Requirement* Find(const Report& r, const std::string& name) {
  for (const Requirement& q : r.requirements) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

// What Fig. 4 must show: collision-free by the dense check, min m and min σ_min above the
// initial's, and the joint speed for 1 cm/s tip motion cut at least `tip_speed_cut`-fold at its
// worst.
void ExpectFig4Behaviour(const Report& r, double tip_speed_cut = 10.0) {
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  for (const Requirement& q : r.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
  ASSERT_TRUE(r.collision_checked);
  EXPECT_GT(r.min_clearance_initial, 0.0);  // the initial path is collision-free too
  EXPECT_GT(r.min_clearance_optimized, 0.0);
  EXPECT_GT(r.manipulability_optimized.min, r.manipulability_initial.min);
  EXPECT_GT(r.sigma_min_optimized.min, r.sigma_min_initial.min);
  EXPECT_GT(r.tip_speed_joint_initial, tip_speed_cut * r.tip_speed_joint_optimized);
  ASSERT_NE(Find(r, "collision_free"), nullptr);
}

TEST(CollisionPlannerTest, Fig4FromRrtConnectIsCollisionFreeAndLeavesTheSingularity) {
  // The shipped seed alone (candidates: 1); the many-start default is tested below. A single
  // seed's path may flip the elbow branch and keep the crossing (docs/results.md, seeds 3–7),
  // so here the tip speed is only asked not to rise, not to fall tenfold.
  const PlanResult result = Solve("fig4_table_obstacle", {"initialization.candidates=1"});
  ExpectFig4Behaviour(result.report, 1.0);
  ASSERT_NE(Find(result.report, "initial_path_found"), nullptr);
  EXPECT_TRUE(Find(result.report, "initial_path_found")->met);
}

TEST(CollisionPlannerTest, Fig4FromHandMadePathIsCollisionFreeAndLeavesTheSingularity) {
  const PlanResult result = Solve("fig4_table_obstacle_waypoints");
  ExpectFig4Behaviour(result.report);
  EXPECT_GT(result.report.tip_speed_joint_initial, 150.0);  // the paper's "> 150 rad/s"
  // The clearance column is in the outputs, finite everywhere.
  ASSERT_EQ(result.optimized_samples.clearance.size(), result.optimized_samples.times.size());
  for (double c : result.optimized_samples.clearance) ASSERT_TRUE(std::isfinite(c));
}

TEST(CollisionPlannerTest, ACollidingResultFailsTheCollisionRequirement) {
  // Without obstacle factors and from the straight line, the forearm sweeps through the table.
  const PlanResult result =
      Solve("fig4_table_obstacle", {"initialization=straight_line", "collision.covariance=1e15"});
  const Requirement* q = Find(result.report, "collision_free");
  ASSERT_NE(q, nullptr);
  EXPECT_FALSE(q->met);
  EXPECT_LT(result.report.min_clearance_optimized, 0.0);
  EXPECT_NE(q->detail.find("table_top"), std::string::npos) << q->detail;
  EXPECT_EQ(result.report.status, PlanStatus::kRequirementsNotMet);
}

TEST(CollisionPlannerTest, DenseCheckFindsAThinObstacleBetweenOutputSamples) {
  // A straight line whose forearm crosses the 5 cm table top: with output samples 1 s apart the
  // crossing falls between them, and only the step-bounded refinement sees it.
  // The obstacles alone: the self-collision pairs bring the arm's own 8 mm gaps in.
  const LoadedProblem loaded =
      LoadProblem(Scenario("fig4_table_obstacle"),
                  {"initialization=straight_line", "collision.self_collision=false"});
  const Trajectory line = InitialTrajectory(loaded.spec);
  const CollisionScene scene = MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry);
  std::vector<double> coarse;
  for (int k = 0; k <= 10; ++k) coarse.push_back(k);
  const ClearanceCheck check = CheckClearance(line, *loaded.robot, scene, coarse, 0.005);
  EXPECT_LT(check.min_clearance, 0.0);
  EXPECT_GT(check.samples, 100);
  EXPECT_EQ(check.obstacle, "table_top");
  EXPECT_EQ(check.at_times.size(), coarse.size());
  // Far from the table at the ends.
  EXPECT_GT(check.at_times.front(), 0.2);
  EXPECT_GT(check.at_times.back(), 0.2);
}

TEST(CollisionPlannerTest, RrtConnectIsDeterministicWithinAProcessAndBySeed) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig4_table_obstacle"));
  const CollisionScene scene = MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry);
  SamplingPlannerOptions options = loaded.spec.initialization.planner;
  const SampledPath a = PlanCollisionFreePath(*loaded.robot, scene, loaded.spec.start.position,
                                              loaded.spec.goal.position, options);
  const SampledPath b = PlanCollisionFreePath(*loaded.robot, scene, loaded.spec.start.position,
                                              loaded.spec.goal.position, options);
  ASSERT_TRUE(a.found) << a.message;
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
  EXPECT_EQ(a.points.front(), loaded.spec.start.position);
  EXPECT_EQ(a.points.back(), loaded.spec.goal.position);
  // Another seed, another (still valid) path.
  options.seed = 7;
  const SampledPath c = PlanCollisionFreePath(*loaded.robot, scene, loaded.spec.start.position,
                                              loaded.spec.goal.position, options);
  ASSERT_TRUE(c.found) << c.message;
  bool same = c.points.size() == a.points.size();
  for (size_t i = 0; same && i < a.points.size(); ++i) same = c.points[i] == a.points[i];
  EXPECT_FALSE(same);
}

TEST(CollisionPlannerTest, AStartOrGoalInCollisionIsRefusedBeforeSolving) {
  // The forearm in the table top: nothing to plan, said before solving, with the key and line.
  for (const char* key : {"start.position", "goal.position"}) {
    try {
      LoadProblem(Scenario("fig4_table_obstacle"),
                  {std::string(key) + "=[0, -0.3, 1.2, -2.4, -1.5707963, 0]"});
      ADD_FAILURE() << key << " in collision was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), key);
      EXPECT_NE(e.message().find("table_top"), std::string::npos) << e.what();
    }
  }
  // A clearance requirement the start cannot meet is refused too.
  EXPECT_THROW(LoadProblem(Scenario("fig4_table_obstacle"), {"requirements.min_clearance=1.5"}),
               Error);
}

TEST(CollisionPlannerTest, DenseCheckReportsSelfCollision) {
  // Folding the elbow all the way brings the forearm onto the shoulder: with that pair checked,
  // the dense check finds the self-collision on the way there and names it; a goal in
  // self-collision is refused before solving.
  const std::string folded = "[0.3, -1.0, 3.1, -1.0, 1.2, 0.4]";
  const std::vector<std::string> pair = {"collision.self_pairs=[[shoulder_link, forearm_link]]"};
  std::vector<std::string> overrides = pair;
  overrides.push_back("goal.position=" + folded);
  try {
    LoadProblem(Scenario("fig3_goal_config"), overrides);
    ADD_FAILURE() << "a goal in self-collision was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.position");
    EXPECT_NE(e.message().find("self-collision"), std::string::npos) << e.what();
  }
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"), pair);
  ProblemSpec spec = loaded.spec;
  ParseJointList(folded, &spec.goal.position);
  const CollisionScene scene = MakeCollisionScene(spec, *loaded.robot, *loaded.geometry);
  const Trajectory line = InitialTrajectory(spec);
  const ClearanceCheck check = CheckClearance(line, *loaded.robot, scene, {0.0, 5.0, 10.0}, 0.005);
  EXPECT_LT(check.min_clearance, 0.0);
  EXPECT_EQ(check.body, "shoulder_link");
  EXPECT_EQ(check.obstacle.rfind("forearm_link/", 0), 0u) << check.obstacle;
  EXPECT_EQ(check.obstacle.substr(check.obstacle.size() - 7), " (self)") << check.obstacle;
  EXPECT_GT(check.time, 5.0);
  EXPECT_TRUE(check.complete);
}

TEST(CollisionPlannerTest, TheHandAndFingersBeyondTheDefaultTipAreChecked) {
  // The Panda's default tip is its flange; a small ball sits where the straight line carries the
  // left finger, far from every arm link. It is found on the initial path and avoided.
  const std::string robot = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/panda.urdf";
  const std::string yaml = "robot: {urdf: " + robot +
                           "}\n"
                           "start: {position: [-0.3, -0.3, 0, -2.2, 0, 1.9, 0.785]}\n"
                           "goal: {position: [0.3, -0.3, 0, -2.2, 0, 1.9, 0.785]}\n"
                           "trajectory: {duration: 4}\n";
  const LoadedProblem probe = LoadProblemFromString(yaml, "probe.yaml", ".");
  KinematicsData data(*probe.robot);
  const Eigen::VectorXd middle = 0.5 * (probe.spec.start.position + probe.spec.goal.position);
  ComputeForwardKinematics(*probe.robot, middle, &data);
  const Eigen::Vector3d finger =
      LinkPose(*probe.robot, data, probe.robot->LinkIndex("panda_leftfinger")) *
      Eigen::Vector3d(0, 0.008, 0.042);
  std::ostringstream ball;
  ball << "obstacles: [{name: ball, shape: sphere, radius: 0.015, position: [" << finger.x() << ", "
       << finger.y() << ", " << finger.z() << "]}]\n";
  const LoadedProblem loaded = LoadProblemFromString(yaml + ball.str(), "ball.yaml", ".");
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  ASSERT_TRUE(r.collision_checked);
  EXPECT_LT(r.min_clearance_initial, 0.0);
  EXPECT_GT(r.min_clearance_optimized, 0.0);
  EXPECT_TRUE(Find(r, "collision_free")->met) << Find(r, "collision_free")->detail;
  EXPECT_THAT(r.min_clearance_where,
              ::testing::AnyOf(::testing::HasSubstr("finger"), ::testing::HasSubstr("panda_hand")));
}

TEST(CollisionPlannerTest, DegenerateJointRangeIsAFailedSearchNotACrash) {
  // One joint whose limits coincide: nothing to sample; said so instead of an OMPL exception.
  const std::string urdf =
      "<robot name='stuck'><link name='base'/><link name='arm'><collision><geometry>"
      "<sphere radius='0.1'/></geometry></collision></link>"
      "<joint name='j' type='revolute'><parent link='base'/><child link='arm'/>"
      "<axis xyz='0 0 1'/><limit lower='0.5' upper='0.5' velocity='1' effort='1'/></joint>"
      "</robot>";
  const RobotModel robot = RobotModel::FromUrdfString(urdf);
  CollisionScene scene;
  scene.bodies = BodiesFromUrdf(robot, RobotGeometry::FromUrdfString(robot, urdf));
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 5, 0, 0;
  scene.obstacles.emplace_back("ball", Shape::Sphere(0.2), far);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.5);
  const SampledPath path = PlanCollisionFreePath(robot, scene, q, q, SamplingPlannerOptions());
  EXPECT_FALSE(path.found);
  EXPECT_FALSE(path.message.empty());
}

// Fig. 4 as shipped: its planner seeds and the straight line each solved, the best returned.
// It passes no singular pose (a single seed may: the shipped one's min m is 2e-3), lists every
// candidate, and gives the same plan on one worker as on two.
TEST(CollisionPlannerTest, Fig4ByDefaultTriesManyStartsAndPassesNoSingularPose) {
  const PlanResult two = Solve("fig4_table_obstacle", {"solver.threads=2"});
  const Report& r = two.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_GE(r.manipulability_optimized.min, 0.1);
  // The first wave, the shipped seed and the straight line, gives a plan away from singular
  // poses, so the other three seeds are not started.
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].start, "planner seed 2");
  EXPECT_EQ(r.candidates[1].start, "straight line");
  // The rule: of the solved candidates whose min m is at least half the largest min m among
  // them, the chosen one has the highest m avg.
  double best_min = 0.0;
  for (const CandidateOutcome& c : r.candidates) {
    if (c.status == PlanStatus::kSolved) best_min = std::max(best_min, c.manipulability.min);
  }
  int chosen = 0;
  for (const CandidateOutcome& c : r.candidates) {
    chosen += c.chosen;
    if (c.status == PlanStatus::kSolved && c.manipulability.min >= 0.5 * best_min) {
      EXPECT_LE(c.manipulability.avg, r.manipulability_optimized.avg) << c.start;
    }
    if (c.chosen) {
      EXPECT_EQ(c.manipulability.avg, r.manipulability_optimized.avg);
    }
  }
  EXPECT_EQ(chosen, 1);
  // One LM iteration: no candidate converges, so every wave runs, all 3 seeds and the line.
  const Report none = Solve("fig4_table_obstacle", {"solver.max_iterations=1"}).report;
  ASSERT_EQ(none.candidates.size(), 4u);
  EXPECT_EQ(none.candidates[2].start, "planner seed 3");
  EXPECT_EQ(none.candidates[3].start, "planner seed 4");
  const PlanResult one = Solve("fig4_table_obstacle", {"solver.threads=1"});
  ASSERT_EQ(one.optimized.num_support_states(), two.optimized.num_support_states());
  for (int i = 0; i < one.optimized.num_support_states(); ++i) {
    EXPECT_EQ(one.optimized.positions()[i], two.optimized.positions()[i]);
  }
}

// `initialization: auto` (the default) is the planner among obstacles and the straight line
// without them, and the report names the one it chose.
TEST(CollisionPlannerTest, AutoInitialisationPlansAroundObstaclesOnly) {
  const PlanResult chosen = Solve("fig4_table_obstacle", {"initialization.method=auto"});
  const PlanResult planner = Solve("fig4_table_obstacle");
  EXPECT_EQ(chosen.report.initialization, "planner");
  ASSERT_EQ(chosen.report.candidates.size(), planner.report.candidates.size());
  ASSERT_EQ(chosen.optimized.num_support_states(), planner.optimized.num_support_states());
  for (int i = 0; i < chosen.optimized.num_support_states(); ++i) {
    EXPECT_EQ(chosen.optimized.positions()[i], planner.optimized.positions()[i]);
  }
  const PlanResult open = Solve("fig3_goal_config", {"initialization.method=auto"});
  EXPECT_EQ(open.report.initialization, "straight_line");
  EXPECT_TRUE(open.report.candidates.empty());
  // With collision checking off there is nothing to plan around either.
  const PlanResult unchecked =
      Solve("fig4_table_obstacle", {"initialization.method=auto", "collision.enabled=false"});
  EXPECT_EQ(unchecked.report.initialization, "straight_line");
}

// Self-collision is checked by default among obstacles: a straight line that turns the UR10's
// elbow past π passes the forearm through the upper arm's end, which the sampled pairs see.
TEST(CollisionPlannerTest, TheDefaultSelfCollisionPairsCatchAFoldedElbow) {
  const std::string yaml =
      "robot: {urdf: ur10.urdf}\n"
      "trajectory: {duration: 6}\n"
      "start: {position: [0, -1.5, 2.0, -1.571, -1.571, 0]}\n"
      "goal: {position: [0, -1.5, 4.3, -1.571, -1.571, 0]}\n"
      "obstacles: [{shape: sphere, radius: 0.05, position: [2.5, 0, 0]}]\n"
      "initialization: straight_line\nsolver: {max_iterations: 0}\n";
  const std::string robots = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots";
  const LoadedProblem loaded = LoadProblemFromString(yaml, "fold.yaml", robots);
  const Report folded = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
  ASSERT_NE(Find(folded, "collision_free"), nullptr);
  EXPECT_FALSE(Find(folded, "collision_free")->met);
  EXPECT_THAT(folded.min_clearance_where, ::testing::HasSubstr("(self)"));
  const LoadedProblem unchecked =
      LoadProblemFromString(yaml, "fold.yaml", robots, {"collision.self_collision=false"});
  const Report blind = Planner(unchecked.spec, unchecked.robot, unchecked.geometry).Plan().report;
  EXPECT_TRUE(Find(blind, "collision_free")->met) << Find(blind, "collision_free")->detail;
  // A start already folded onto itself: its touching pairs are left out, and a warning says so.
  const LoadedProblem touching = LoadProblemFromString(
      yaml, "fold.yaml", robots, {"start.position=[0, -1.5, 3.1, -1.571, -1.571, 0]"});
  const Report warned = Planner(touching.spec, touching.robot, touching.geometry).Plan().report;
  bool said = false;
  for (const std::string& w : warned.warnings)
    said = said || w.find("touch at the given") != std::string::npos;
  EXPECT_TRUE(said);
}

// The pattern of a thin pillar between start and goal, over a shelf board: the forearm swings
// past a 6 cm pillar. Every planner seed alone gives a collision-free plan within the limits
// (a step that would carry the forearm through the pillar is undone), and so do the defaults.
TEST(CollisionPlannerTest, AThinPillarBetweenStartAndGoalIsPassedFromEverySeed) {
  const std::string yaml =
      "robot: {urdf: ur10.urdf}\n"
      "trajectory: {duration: 10}\n"
      "start: {position: [0.3, -1.2, 1.0, -1.9, -1.5707963, 0.4]}\n"
      "goal: {position: [1.8, -1.2, 1.0, -1.9, -1.5707963, 0.4]}\n"
      "obstacles:\n"
      "  - {name: pillar, shape: cylinder, radius: 0.03, length: 1.6, position: [0.28, 0.75, "
      "0.8]}\n"
      "  - {name: board, shape: box, size: [0.4, 0.6, 0.02], position: [0.75, 0.25, 0.45]}\n";
  const std::string robots = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots";
  // The straight line runs the arm through the pillar: the scene needs the planner.
  const LoadedProblem line = LoadProblemFromString(
      yaml, "pillar.yaml", robots, {"initialization=straight_line", "solver.max_iterations=0"});
  EXPECT_LT(Planner(line.spec, line.robot, line.geometry).Plan().report.min_clearance_initial, 0.0);
  for (int seed = 1; seed <= 8; ++seed) {
    const LoadedProblem loaded = LoadProblemFromString(
        yaml, "pillar.yaml", robots,
        {"initialization.candidates=1", "initialization.planner.seed=" + std::to_string(seed)});
    const Report r = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
    EXPECT_EQ(r.status, PlanStatus::kSolved) << "seed " << seed << ": " << r.min_clearance_where;
    EXPECT_GT(r.min_clearance_optimized, 0.0) << "seed " << seed;
  }
  const LoadedProblem defaults = LoadProblemFromString(yaml, "pillar.yaml", robots);
  EXPECT_EQ(Planner(defaults.spec, defaults.robot, defaults.geometry).Plan().report.status,
            PlanStatus::kSolved);
}

// Never worse than the start: from planner seed 3, LM's optimum of Fig. 4 goes through the
// table top (its long first steps jump it), while the initial path is clear. The plan returns
// a collision-free trajectory instead and says so.
TEST(CollisionPlannerTest, AnOptimumInCollisionFallsBackToACollisionFreeIterate) {
  const PlanResult result = Solve("fig4_table_obstacle",
                                  {"initialization.candidates=1", "initialization.planner.seed=3"});
  const Report& r = result.report;
  EXPECT_GT(r.min_clearance_initial, 0.0);
  EXPECT_GT(r.min_clearance_optimized, 0.0);
  EXPECT_FALSE(r.fallback.empty());
  EXPECT_THAT(r.fallback, ::testing::HasSubstr("the optimum had a least clearance of"));
  ASSERT_NE(Find(r, "collision_free"), nullptr);
  EXPECT_TRUE(Find(r, "collision_free")->met);
  EXPECT_EQ(r.status, PlanStatus::kSolved);
}

TEST(CollisionPlannerTest, AnOptimumNearerASingularPoseThanItsStartFallsBack) {
  // The chosen start's RRT-Connect path is collision-free and within the limits; the optimum
  // passes a flipped wrist closer to singular than that path did, so an earlier LM iterate is
  // returned. Whatever the plan returns, its least manipulability (before retiming, sampled as
  // the report samples) keeps 0.9 of the initial path's.
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/tests/solver/scenes/cubby_ur10.yaml");
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  EXPECT_GE(r.min_clearance_initial, loaded.spec.requirements.min_clearance);
  EXPECT_THAT(r.fallback, ::testing::HasSubstr("nearer a singular pose than the initial"));
  auto least_m = [&](const Trajectory& t) {
    const std::vector<double> m =
        SampleDensely(t, *loaded.robot, loaded.spec.manipulability.rows, loaded.spec.output.dt)
            .manipulability;
    return *std::min_element(m.begin(), m.end());
  };
  const double stretch = std::max(1.0, r.retime_factor);
  EXPECT_GE(least_m(Stretched(result.optimized, 1.0 / stretch)), 0.9 * least_m(result.initial));
  EXPECT_GT(r.manipulability_optimized.avg, r.manipulability_initial.avg);
}

TEST(CollisionPlannerTest, TheChosenCandidatePassesNoNearerASingularPoseThanItsStart) {
  // Every candidate must pass a flipped wrist. Three optimised planner seeds raise m avg but
  // pass it at half their paths' min m; the straight line's candidate keeps its start's, and
  // the ranking prefers it.
  const LoadedProblem loaded =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/tests/solver/scenes/shelf_ur10.yaml");
  const Report r = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
  EXPECT_EQ(r.status, PlanStatus::kSolved) << r.termination;
  EXPECT_GE(r.manipulability_optimized.min, 0.9 * r.manipulability_initial.min);
  bool passed_over = false;  // a solved candidate with a higher m avg was not chosen
  for (const CandidateOutcome& c : r.candidates) {
    passed_over = passed_over || (!c.chosen && c.status == PlanStatus::kSolved &&
                                  c.manipulability.avg > r.manipulability_optimized.avg);
  }
  EXPECT_TRUE(passed_over);
}

}  // namespace
}  // namespace manipopt
