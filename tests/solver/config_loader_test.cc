// The YAML loader: a valid scenario loads; every kind of bad input is an Error naming the file,
// the key path and the line; --set overrides any key.
#include <manipopt/solver/spec/config_loader.h>

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/planner.h>
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

const std::string kRobotsDir = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots";

// A minimal valid config for the UR10 (relative URDF path, resolved against kRobotsDir).
std::string Minimal(const std::string& extra = "") {
  return "robot:\n"
         "  urdf: ur10.urdf\n"
         "start:\n"
         "  position: [0.3, -1.2, 0.1, -1.9, -1.57, 0.4]\n"
         "goal:\n"
         "  position: [1.0, -1.4, 1.0, -1.2, -1.57, 0.5]\n" +
         extra;
}

LoadedProblem Load(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  return LoadProblemFromString(yaml, "test.yaml", kRobotsDir, overrides);
}

void ExpectError(const std::string& yaml, const std::vector<std::string>& fragments,
                 const std::vector<std::string>& overrides = {}) {
  try {
    Load(yaml, overrides);
    FAIL() << "accepted:\n" << yaml;
  } catch (const Error& e) {
    for (const std::string& f : fragments) EXPECT_THAT(e.what(), HasSubstr(f)) << yaml;
  }
}

TEST(ConfigLoaderTest, BundledScenarioLoads) {
  const LoadedProblem p =
      LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml");
  EXPECT_EQ(p.robot->num_joints(), 6);
  EXPECT_EQ(p.spec.trajectory.support_states, 11);
  EXPECT_DOUBLE_EQ(p.spec.trajectory.qc_scale, 1e-3);
  EXPECT_DOUBLE_EQ(p.spec.manipulability.covariance, 1e-4);
  EXPECT_FALSE(p.spec.manipulability.m_max.has_value());
}

TEST(ConfigLoaderTest, DefaultsApplyAndKeysParse) {
  const LoadedProblem p = Load(Minimal(
      "trajectory: {duration: 5, support_states: 6, interpolated_per_interval: 2, qc: [1, 2, 3, 4, "
      "5, 6]}\n"
      "manipulability: {rows: translational, m_max: 0.5, c: 0.1, interpolated: false}\n"
      "state_priors:\n  - {index: 3, mean: initial, covariance: 1e-2}\n"
      "limits: {max_velocity: 1.0, margin: 0.01}\n"
      "initialization: {method: waypoints, waypoints: [[0.5, -1.2, 0.5, -1.5, -1.57, 0.4]]}\n"
      "solver: {linear_solver: sparse_normal_cholesky, max_iterations: 20, "
      "initial_trust_region_radius: 0.5}\n"
      "output: {dt: 0.05}\n"));
  EXPECT_EQ(p.spec.trajectory.support_states, 6);
  EXPECT_DOUBLE_EQ(p.spec.trajectory.qc(2, 2), 3.0);
  EXPECT_EQ(p.spec.manipulability.rows, ManipulabilityRows::kTranslational);
  EXPECT_DOUBLE_EQ(p.spec.manipulability.m_max.value(), 0.5);
  ASSERT_EQ(p.spec.state_priors.size(), 1u);
  EXPECT_EQ(p.spec.state_priors[0].index, 3);
  EXPECT_EQ(p.spec.initialization.kind, InitializationSpec::Kind::kWaypoints);
  EXPECT_EQ(p.spec.solver.linear_solver, SolverSpec::LinearSolver::kSparseNormalCholesky);
  EXPECT_DOUBLE_EQ(p.spec.solver.initial_trust_region_radius, 0.5);
  EXPECT_DOUBLE_EQ(MakeSolverOptions(p.spec.solver, 36).initial_trust_region_radius, 0.5);
  EXPECT_DOUBLE_EQ(p.spec.output.dt, 0.05);
  EXPECT_TRUE(p.spec.start.fixed);
}

TEST(ConfigLoaderTest, InitialisationIsAutoUnlessGiven) {
  const LoadedProblem open = Load(Minimal());
  EXPECT_EQ(open.spec.initialization.kind, InitializationSpec::Kind::kAuto);
  EXPECT_EQ(open.spec.InitializationKind(), InitializationSpec::Kind::kStraightLine);
  const std::string ball = "obstacles:\n  - {shape: sphere, radius: 0.1, position: [1, 1, 1]}\n";
  EXPECT_EQ(Load(Minimal(ball)).spec.InitializationKind(), InitializationSpec::Kind::kPlanner);
  EXPECT_EQ(Load(Minimal(ball + "initialization: straight_line\n")).spec.InitializationKind(),
            InitializationSpec::Kind::kStraightLine);
  EXPECT_EQ(Load(Minimal(ball + "initialization: {method: auto}\n")).spec.InitializationKind(),
            InitializationSpec::Kind::kPlanner);
}

TEST(ConfigLoaderTest, ErrorsNameFileKeyAndLine) {
  ExpectError(Minimal("trajectory:\n  duraton: 3\n"),
              {"test.yaml:8", "trajectory.duraton", "unknown key"});
  ExpectError(Minimal("colour: red\n"), {"test.yaml:7", "colour", "unknown key"});
  ExpectError(Minimal("trajectory:\n  duration: fast\n"),
              {"test.yaml:8", "trajectory.duration", "must be a number"});
  ExpectError(Minimal("trajectory:\n  duration: -1\n"),
              {"test.yaml:8", "trajectory.duration", "from 0.001 to 1e+06"});
  ExpectError(Minimal("trajectory:\n  duration: .inf\n"), {"trajectory.duration", "finite"});
  ExpectError(Minimal("trajectory:\n  support_states: 2.5\n"),
              {"trajectory.support_states", "integer"});
  ExpectError(Minimal("trajectory:\n  support_states: 1\n"),
              {"trajectory.support_states", "from 2"});
  ExpectError(Minimal("manipulability:\n  rows: diagonal\n"),
              {"test.yaml:8", "manipulability.rows"});
  ExpectError(Minimal("manipulability:\n  c: 0\n"), {"manipulability.c", "from 1e-12"});
  ExpectError(Minimal("manipulability:\n  covariance: 1e-300\n"),
              {"manipulability.covariance", "from 1e-15"});
  ExpectError(Minimal("trajectory:\n  qc: 1e300\n"), {"trajectory.qc", "to 1e+12"});
  ExpectError(Minimal("trajectory:\n  support_states: 10000\n  interpolated_per_interval: 1000\n"),
              {"trajectory.interpolated_per_interval", "100000 evaluation points"});
  ExpectError(Minimal("output:\n  dt: 1e-9\n"), {"output.dt", "200000 samples"});
  ExpectError(Minimal("manipulability:\n  interpolated: maybe\n"),
              {"manipulability.interpolated", "true or false"});
  ExpectError(Minimal("state_priors:\n  - {index: 11, covariance: 1e-3}\n"),
              {"test.yaml:8", "state_priors.0.index"});
  ExpectError(Minimal("state_priors:\n  - {covariance: 1e-3}\n"),
              {"state_priors.0.index", "required"});
  ExpectError(Minimal("end_effector:\n  position: [1, 2]\n"),
              {"test.yaml:8", "end_effector.position", "3 values"});
  ExpectError(Minimal("end_effector:\n  position: [0.3, 0.7, 0.75]\n"),
              {"end_effector.index", "fixed"});
  ExpectError(Minimal("limits:\n  velocity_margin: 5\n"),
              {"limits.velocity_margin", "speed limit"});
  ExpectError(Minimal("initialization: teleport\n"),
              {"test.yaml:7", "initialization", "auto, straight_line, waypoints or planner"});
  ExpectError(Minimal("initialization: waypoints\n"), {"initialization.waypoints", "at least one"});
  ExpectError(Minimal("solver:\n  linear_solver: magic\n"), {"solver.linear_solver"});
  ExpectError(Minimal("solver:\n  initial_trust_region_radius: 0\n"),
              {"test.yaml:8", "solver.initial_trust_region_radius", "from 1e-06"});
  ExpectError(Minimal("limits:\n  max_velocity: [1, 2]\n"),
              {"test.yaml:8", "limits.max_velocity", "needs 6 values"});
  ExpectError(Minimal("trajectory:\n  qc: [[1, 0], [0, 1]]\n"), {"trajectory.qc", "6×6"});
  ExpectError(Minimal("trajectory:\n  qc: [[1, 2, 0, 0, 0, 0], [2, 1, 0, 0, 0, 0], [0, 0, 1, 0, 0, "
                      "0], [0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0], [0, 0, 0, 0, 0, 1]]\n"),
              {"trajectory.qc", "positive definite"});
}

TEST(ConfigLoaderTest, ObstaclesCollisionAndPlannerKeysParse) {
  const LoadedProblem p =
      Load(Minimal("obstacles:\n"
                   "  - {name: top, shape: box, size: [1, 2, 0.1], position: [1, 0, 0.5], rpy: [0, "
                   "0, 1.5707963]}\n"
                   "  - {shape: capsule, radius: 0.1, length: 0.4, quaternion: [0, 0, 0, 2]}\n"
                   "collision:\n"
                   "  epsilon: 0.1\n"
                   "  covariance: 1e-4\n"
                   "  interpolated: false\n"
                   "  bodies:\n"
                   "    - {link: forearm_link, shape: capsule, radius: 0.06, length: 0.5, "
                   "position: [-0.3, 0, 0], rpy: [0, 1.5707963, 0]}\n"
                   "initialization: {method: planner, planner: {seed: 4, max_iterations: 500, "
                   "clearance: 0.01}}\n"
                   "requirements: {min_clearance: 0.01}\n"));
  ASSERT_EQ(p.spec.obstacles.size(), 2u);
  EXPECT_EQ(p.spec.obstacles[0].name, "top");
  EXPECT_EQ(p.spec.obstacles[1].name, "obstacle_1");  // the default name
  EXPECT_EQ(p.spec.obstacles[0].shape.kind, Shape::Kind::kBox);
  // rpy is URDF's: yaw π/2 turns x onto y.
  EXPECT_NEAR(
      (p.spec.obstacles[0].pose.linear() * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY())
          .norm(),
      0.0, 1e-7);
  EXPECT_TRUE(p.spec.obstacles[1].pose.linear().isIdentity(1e-12));  // normalised quaternion
  EXPECT_DOUBLE_EQ(p.spec.collision.epsilon, 0.1);
  EXPECT_FALSE(p.spec.collision.interpolated);
  ASSERT_EQ(p.spec.collision.bodies.size(), 1u);
  EXPECT_EQ(p.spec.collision.bodies[0].link, "forearm_link");
  EXPECT_EQ(p.spec.initialization.kind, InitializationSpec::Kind::kPlanner);
  EXPECT_EQ(p.spec.initialization.planner.seed, 4u);
  EXPECT_EQ(p.spec.initialization.planner.max_iterations, 500);
  EXPECT_DOUBLE_EQ(p.spec.requirements.min_clearance, 0.01);
  EXPECT_TRUE(p.spec.CollisionActive());
  // The config's bodies replace the URDF's.
  EXPECT_EQ(MakeCollisionScene(p.spec, *p.robot, *p.geometry).bodies.size(), 1u);
  // The bundled UR10's: 9 on the moving links (its base's are not checked).
  const LoadedProblem minimal = Load(Minimal());
  EXPECT_EQ(MakeCollisionScene(minimal.spec, *minimal.robot, *minimal.geometry).bodies.size(), 9u);
}

TEST(ConfigLoaderTest, ObstacleAndCollisionErrorsNameTheKey) {
  ExpectError(Minimal("obstacles:\n  - {shape: cone, radius: 1}\n"),
              {"test.yaml:8", "obstacles.0.shape", "sphere, box"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere}\n"),
              {"obstacles.0.radius", "required for a sphere"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere, radius: 1, size: [1, 1, 1]}\n"),
              {"obstacles.0.size", "does not apply"});
  ExpectError(Minimal("obstacles:\n  - {shape: box, size: [1, 1]}\n"),
              {"obstacles.0.size", "3 side lengths"});
  ExpectError(Minimal("obstacles:\n  - {shape: box, size: [1, 0, 1]}\n"),
              {"obstacles.0.size", "from 1e-06"});
  ExpectError(
      Minimal(
          "obstacles:\n  - {shape: sphere, radius: 1, rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}\n"),
      {"obstacles.0.quaternion", "not both"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere, radius: 1, quaternion: [0, 0, 0, 0]}\n"),
              {"obstacles.0.quaternion", "zero"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere, radius: 1, position: [0, 1]}\n"),
              {"obstacles.0.position", "3 values"});
  ExpectError(Minimal("obstacles:\n  - {name: a, shape: sphere, radius: 1}\n  - {name: a, shape: "
                      "sphere, radius: 2}\n"),
              {"obstacles.1.name", "earlier"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere, radius: 1, colour: red}\n"),
              {"obstacles.0.colour", "unknown key"});
  ExpectError(Minimal("obstacles: {shape: sphere}\n"), {"obstacles", "must be a list"});
  ExpectError(Minimal("collision:\n  epsilon: -1\n"), {"collision.epsilon", "from 0"});
  ExpectError(Minimal("collision:\n  bodies:\n    - {link: nowhere, shape: sphere, radius: 0.1}\n"),
              {"test.yaml:9", "collision.bodies.0.link", "not a link of the chain"});
  ExpectError(Minimal("collision:\n  bodies:\n    - {link: forearm_link, shape: cylinder, radius: "
                      "0.1, length: 0.2}\n"),
              {"collision.bodies.0.shape", "spheres or capsules"});
  ExpectError(Minimal("initialization: planner\n"), {"initialization.method", "has none"});
  ExpectError(Minimal("obstacles:\n  - {shape: sphere, radius: 0.1, position: [2, 2, 2]}\n"
                      "initialization: {method: planner, planner: {max_iterations: 0}}\n"),
              {"initialization.planner.max_iterations", "from 1"});
  ExpectError(Minimal("initialization: {method: planner, planner: {speed: 3}}\n"),
              {"initialization.planner.speed", "unknown key"});
}

TEST(ConfigLoaderTest, SelfCollisionPairsParseAndAreChecked) {
  const LoadedProblem p =
      Load(Minimal("collision:\n  self_pairs: [[shoulder_link, forearm_link], [upper_arm_link, "
                   "wrist_3_link]]\n"));
  ASSERT_EQ(p.spec.collision.self_pairs.size(), 2u);
  EXPECT_EQ(p.spec.collision.self_pairs[1].second, "wrist_3_link");
  EXPECT_TRUE(p.spec.CollisionActive());  // self pairs alone turn collision on
  const CollisionScene scene = MakeCollisionScene(p.spec, *p.robot, *p.geometry);
  // Every body of one link against every body of the other: 1 × 2 + 3 × 1.
  ASSERT_EQ(scene.self_pairs.size(), 5u);
  EXPECT_EQ(scene.bodies[scene.self_pairs[0].first].name, "shoulder_link");
  ExpectError(Minimal("collision:\n  self_pairs: [[forearm_link, wrist_1_link]]\n"),
              {"test.yaml:8", "collision.self_pairs.0", "adjacent"});
  ExpectError(Minimal("collision:\n  self_pairs: [[wrist_3_link, tool0]]\n"),
              {"collision.self_pairs.0", "one rigid body"});
  ExpectError(Minimal("collision:\n  self_pairs: [[forearm_link, nowhere]]\n"),
              {"collision.self_pairs.0", "'nowhere' is not a link"});
  ExpectError(Minimal("collision:\n  self_pairs: [[forearm_link]]\n"),
              {"collision.self_pairs.0", "pair of link names"});
  ExpectError(Minimal("collision:\n  self_pairs: [[base_link, forearm_link]]\n"),
              {"collision.self_pairs.0", "no collision body"});
}

TEST(ConfigLoaderTest, FixedJointsHoldAGrippersFingersAndAreReported) {
  // One revolute joint and a gripper with a prismatic finger, written to a scratch folder.
  const std::string urdf = test::ScratchPath("gripper.urdf");
  std::ofstream(urdf) << R"(<robot name="g">
  <link name="base"/><link name="arm"/>
  <link name="finger"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="finger_joint" type="prismatic"><parent link="arm"/><child link="finger"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/></joint>
</robot>
)";
  const std::string yaml = "robot:\n  urdf: " + urdf +
                           "\n  tip: arm\n  fixed_joints: {finger_joint: 0.03}\n"
                           "start: {position: [0]}\ngoal: {position: [1]}\n";
  const LoadedProblem loaded = Load(yaml);
  ASSERT_EQ(loaded.robot->held_joints().size(), 1u);
  EXPECT_DOUBLE_EQ(loaded.robot->held_joints()[0].position, 0.03);
  EXPECT_TRUE(loaded.robot->held_joints()[0].given);
  EXPECT_NEAR(loaded.robot->links()[loaded.robot->LinkIndex("finger")].offset.translation().y(),
              0.03, 1e-12);
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  ASSERT_EQ(result.report.held_joints.size(), 1u);
  EXPECT_EQ(result.report.held_joints[0].name, "finger_joint");

  ExpectError("robot:\n  urdf: " + urdf + "\n  tip: arm\n  fixed_joints: {finger_joint: 0.05}\n" +
                  "start: {position: [0]}\ngoal: {position: [1]}\n",
              {"test.yaml:4", "robot.fixed_joints", "outside its limits"});
  ExpectError("robot:\n  urdf: " + urdf + "\n  tip: arm\n  fixed_joints: {shoulder: 0}\n" +
                  "start: {position: [0]}\ngoal: {position: [1]}\n",
              {"robot.fixed_joints", "not a movable joint off the chain"});
  ExpectError("robot:\n  urdf: " + urdf + "\n  tip: arm\n  fixed_joints: [finger_joint]\n" +
                  "start: {position: [0]}\ngoal: {position: [1]}\n",
              {"test.yaml:4", "robot.fixed_joints", "mapping"});
}

TEST(ConfigLoaderTest, ObstaclesNeedCollisionGeometry) {
  // The planar arm's URDF has no collision elements: obstacles without bodies are an error.
  ExpectError(
      "robot: {urdf: planar3.urdf}\nstart: {position: [0, 0, 0]}\ngoal: {position: [1, 0, 0]}\n"
      "obstacles:\n  - {shape: sphere, radius: 0.1, position: [2, 2, 2]}\n",
      {"collision.bodies", "no collision geometry"});
}

TEST(ConfigLoaderTest, WrongLengthsAndMissingPieces) {
  ExpectError(
      "robot:\n  urdf: ur10.urdf\nstart:\n  position: [1, 2, 3]\ngoal:\n  position: [0, 0, 0, 0, "
      "0, 0]\n",
      {"test.yaml:4", "start.position", "needs 6 values", "got 3"});
  ExpectError("robot:\n  urdf: ur10.urdf\nstart:\n  position: [0, 0, 0, 0, 0, 0]\n",
              {"goal", "required"});
  ExpectError(
      "robot:\n  urdf: ur10.urdf\nstart:\n  velocity: [0, 0, 0, 0, 0, 0]\ngoal:\n  position: [0, "
      "0, 0, 0, 0, 0]\n",
      {"test.yaml:4", "start.position", "required"});
  ExpectError("start:\n  position: [0]\n", {"robot", "required"});
  ExpectError("robot:\n  urdf: nowhere.urdf\nstart: {position: [0]}\ngoal: {position: [0]}\n",
              {"test.yaml:2", "robot.urdf", "cannot read URDF"});
  ExpectError(
      "robot:\n  urdf: ur10.urdf\n  tip: nowhere\nstart: {position: [0]}\ngoal: {position: [0]}\n",
      {"test.yaml:3", "robot.tip", "no link named"});
}

TEST(ConfigLoaderTest, BrokenYamlAndEmptyFiles) {
  ExpectError("robot: [unclosed\n", {"test.yaml", "invalid YAML"});
  ExpectError("", {"test.yaml", "empty"});
  ExpectError("- just\n- a list\n", {"test.yaml", "mapping"});
  ExpectError(Minimal("robot: {urdf: ur10.urdf}\n"), {"test.yaml:7", "robot", "twice"});
  try {
    LoadProblem("/nonexistent/config.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/config.yaml"));
  }
}

TEST(ConfigLoaderTest, BaselineGainsParseAndAreChecked) {
  const LoadedProblem p =
      Load(Minimal("planner: zhang_qp\n"
                   "baselines:\n"
                   "  zhang_qp: {kappa: 4, beta: 2, mu: 3}\n"
                   "  chiaverini_dls: {gain: 2, beta: 0.01, epsilon: 0.1, lambda_max: 0.2}\n"));
  EXPECT_EQ(p.spec.planner.kind, MethodSpec::Kind::kZhangQp);
  EXPECT_DOUBLE_EQ(p.spec.planner.zhang_qp.kappa, 4);
  EXPECT_DOUBLE_EQ(p.spec.planner.zhang_qp.beta, 2);
  EXPECT_DOUBLE_EQ(p.spec.planner.zhang_qp.mu, 3);
  EXPECT_DOUBLE_EQ(p.spec.planner.chiaverini_dls.gain, 2);
  EXPECT_DOUBLE_EQ(p.spec.planner.chiaverini_dls.beta, 0.01);
  EXPECT_DOUBLE_EQ(p.spec.planner.chiaverini_dls.epsilon, 0.1);
  EXPECT_DOUBLE_EQ(p.spec.planner.chiaverini_dls.lambda_max, 0.2);
  ExpectError(Minimal("baselines: {zhang_qp: {kappa: -1}}\n"),
              {"test.yaml:", "baselines.zhang_qp.kappa", "from 0 to"});
  ExpectError(Minimal("baselines:\n  chiaverini_dls: {epsilon: 0}\n"),
              {"test.yaml:8", "baselines.chiaverini_dls.epsilon"});
  ExpectError(Minimal("baselines: {qp: {}}\n"), {"baselines.qp", "unknown key"});
  ExpectError(Minimal("baselines: {zhang_qp: {gain: 1}}\n"),
              {"baselines.zhang_qp.gain", "unknown key"});
}

TEST(ConfigLoaderTest, SetOverridesAnyKey) {
  const LoadedProblem p =
      Load(Minimal("state_priors:\n  - {index: 2}\n"),
           {"manipulability.covariance=2e-4", "trajectory.qc=[1,1,1,1,1,1]",
            "state_priors.0.index=4", "output.dt=0.1", "manipulability.m_max=auto"});
  EXPECT_DOUBLE_EQ(p.spec.manipulability.covariance, 2e-4);
  EXPECT_DOUBLE_EQ(p.spec.trajectory.qc(5, 5), 1.0);
  EXPECT_EQ(p.spec.state_priors[0].index, 4);
  EXPECT_DOUBLE_EQ(p.spec.output.dt, 0.1);
  // Errors in overridden values name the override (the CLI's --set), not a line of the file.
  ExpectError(Minimal(), {kOverrideSource, "manipulability.covariance"},
              {"manipulability.covariance=-1"});
  ExpectError(Minimal(), {kOverrideSource, "unknown key"}, {"manipulability.colour=1"});
  ExpectError(Minimal(), {kOverrideSource, "key.path=value"}, {"no_equals_sign"});
  ExpectError(Minimal(), {kOverrideSource, "state_priors"}, {"state_priors.3.index=1"});
  ExpectError(Minimal("state_priors:\n  - {index: 2}\n"), {kOverrideSource, "out of range"},
              {"state_priors.3.index=1"});
  ExpectError(Minimal(), {kOverrideSource, "empty"}, {"a..b=1"});
}

TEST(ConfigLoaderTest, SetAppendsListItems) {
  // Index K of a K-item list appends an item; a missing list is created.
  const LoadedProblem created =
      Load(Minimal(), {"state_priors.0.index=4", "state_priors.0.covariance=1e-2",
                       "state_priors.1.index=6", "obstacles.0.shape=sphere",
                       "obstacles.0.radius=0.1", "obstacles.0.position=[2, 0, 0]"});
  ASSERT_EQ(created.spec.state_priors.size(), 2u);
  EXPECT_EQ(created.spec.state_priors[0].index, 4);
  EXPECT_DOUBLE_EQ(created.spec.state_priors[0].covariance, 1e-2);
  EXPECT_EQ(created.spec.state_priors[1].index, 6);
  ASSERT_EQ(created.spec.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(created.spec.obstacles[0].pose.translation().x(), 2.0);
  const LoadedProblem appended =
      Load(Minimal("state_priors:\n  - {index: 2}\n"), {"state_priors.1={index: 5}"});
  ASSERT_EQ(appended.spec.state_priors.size(), 2u);
  EXPECT_EQ(appended.spec.state_priors[0].index, 2);
  EXPECT_EQ(appended.spec.state_priors[1].index, 5);
  // Past the end is still an error, naming how many items there are.
  ExpectError(Minimal("state_priors:\n  - {index: 2}\n"), {kOverrideSource, "has 1 items"},
              {"state_priors.2.index=1"});
}

// A MoveIt SRDF: the group's chain is the base and tip, and a position may name a group_state.
TEST(ConfigLoaderTest, AnSrdfGroupGivesTheChainAndItsStatesThePositions) {
  const std::string folder = test::ScratchPath("srdf");
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/ur10.srdf")
      << "<robot name='ur10'>\n"
         "  <group name='arm'><chain base_link='base_link' tip_link='wrist_3_link'/></group>\n"
         "  <group_state name='home' group='arm'>\n"
         "    <joint name='wrist_3_joint' value='0.4'/><joint name='wrist_2_joint' "
         "value='-1.57'/>\n"
         "    <joint name='wrist_1_joint' value='-1.9'/><joint name='elbow_joint' value='0.1'/>\n"
         "    <joint name='shoulder_lift_joint' value='-1.2'/>\n"
         "    <joint name='shoulder_pan_joint' value='0.3'/>\n"
         "  </group_state>\n"
         "  <group_state name='partial' group='arm'><joint name='elbow_joint' value='0'/>"
         "</group_state>\n"
         "</robot>\n";
  const std::string robot = "robot:\n  urdf: " + test::RobotPath("ur10") + "\n  srdf: ur10.srdf\n";
  const std::string goal = "goal: {position: [1.0, -1.4, 1.0, -1.2, -1.57, 0.5]}\n";
  auto load = [&](const std::string& yaml) {
    return LoadProblemFromString(yaml, "moveit.yaml", folder);
  };
  const LoadedProblem p = load(robot + "  group: arm\nstart: {position: home}\n" + goal);
  EXPECT_EQ(p.spec.robot.base, "base_link");
  EXPECT_EQ(p.spec.robot.tip, "wrist_3_link");
  EXPECT_EQ(p.robot->tip_link(), "wrist_3_link");
  Eigen::VectorXd home(6);
  home << 0.3, -1.2, 0.1, -1.9, -1.57, 0.4;  // in the chain's joint order
  EXPECT_EQ(p.spec.start.position, home);
  // The goal may name one too.
  const LoadedProblem back = load(
      robot + "  group: arm\nstart: {position: [0, -1, 1, -1, -1, 0]}\ngoal: {position: home}\n");
  EXPECT_EQ(back.spec.goal.position, home);

  auto refused = [&](const std::string& yaml, const std::string& fragment, int line) {
    try {
      load(yaml);
      ADD_FAILURE() << yaml;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment)) << yaml;
      EXPECT_EQ(e.file(), "moveit.yaml") << yaml;
      EXPECT_EQ(e.line(), line) << e.what();
    }
  };
  refused(robot + "  group: arm\nstart: {position: away}\n" + goal,
          "no group_state 'away' of group 'arm'", 5);
  refused(robot + "  group: arm\nstart: {position: partial}\n" + goal,
          "gives no value for joint 'shoulder_pan_joint'", 5);
  refused(robot + "  group: leg\nstart: {position: home}\n" + goal, "no group 'leg' (groups: arm)",
          4);
  refused(robot + "  group: arm\n  tip: tool0\nstart: {position: home}\n" + goal,
          "leave out robot.base and robot.tip", 4);
  refused("robot:\n  urdf: " + test::RobotPath("ur10") +
              "\n  group: arm\nstart: {position: [0, 0, 0, 0, 0, 0]}\n" + goal,
          "robot.group: needs robot.srdf", 3);
  refused("robot:\n  urdf: " + test::RobotPath("ur10") + "\nstart: {position: home}\n" + goal,
          "a named state needs robot.srdf and robot.group", 3);
  refused(robot + "start: {position: home}\n" + goal, "a named state needs robot.group", 4);
  refused("robot:\n  urdf: " + test::RobotPath("ur10") + "\n  srdf: missing.srdf\n  group: arm\n" +
              "start: {position: home}\n" + goal,
          "robot.srdf", 3);
}

}  // namespace
}  // namespace manipopt
