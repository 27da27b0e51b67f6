// "Solved" is a promise: collision-free with the robot's whole geometry, within every limit of
// the continuous trajectory, at rest where asked, converged, at the tip goal. Each test holds one
// way that promise was once broken, or one bad problem that must be refused before solving.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/factors/obstacle_factor.h>
#include <manipopt/kinematics/collision_check.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/max_manipulability.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/io/output_writers.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/result_evaluation.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/timing.h>
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

std::string Scenario(const std::string& name) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

const Requirement* Find(const Report& r, const std::string& name) {
  for (const Requirement& q : r.requirements) {
    if (q.name == name) return &q;
  }
  return nullptr;
}

Report Solve(const std::string& scenario, const std::vector<std::string>& overrides = {}) {
  const LoadedProblem loaded = LoadProblem(Scenario(scenario), overrides);
  return Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = test::ScratchPath(name);
  std::ofstream(path) << text;
  return path;
}

// Expects the config (with overrides) to be refused with an error on `key`.
void ExpectRefused(const std::string& scenario, const std::vector<std::string>& overrides,
                   const std::string& key, const std::string& fragment = "") {
  try {
    LoadProblem(Scenario(scenario), overrides);
    ADD_FAILURE() << "accepted: " << ::testing::PrintToString(overrides);
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_THAT(e.message(), HasSubstr(fragment));
  }
}

// A two-joint arm whose forearm has a mesh collision only (and the upper arm a primitive).
std::string MixedMeshUrdf() {
  return R"(<robot name="mixed">
  <link name="base"/>
  <link name="upper"><collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="fore"><collision><geometry><mesh filename="package://mixed/meshes/fore.stl"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="t" type="fixed"><parent link="fore"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
</robot>)";
}

std::string MixedMeshConfig(const std::string& urdf, const std::string& extra = "") {
  return "robot: {urdf: " + urdf +
         "}\n"
         "start: {position: [0, 0.5]}\ngoal: {position: [1.5, -0.5]}\n"
         "obstacles: [{name: post, shape: sphere, radius: 0.1, position: [0, 0.8, 0]}]\n" +
         extra;
}

TEST(SafetyTest, AMeshThatCannotBeFoundIsAnErrorUnderCollisionCheckingWithAWayOut) {
  const std::string urdf = WriteTemp("mixed.urdf", MixedMeshUrdf());
  try {
    LoadProblemFromString(MixedMeshConfig(urdf), "mixed.yaml", ".");
    ADD_FAILURE() << "a link whose mesh cannot be found was silently dropped";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "mixed.yaml");
    EXPECT_EQ(e.key(), "robot.urdf");
    // The URDF element, the URI and the folders searched.
    for (const char* part : {"mixed.urdf", "fore", "package://mixed/meshes/fore.stl", "not found",
                             "searched", "ROS_PACKAGE_PATH"}) {
      EXPECT_THAT(e.message(), HasSubstr(part));
    }
  }
  // The explicit opt-out, replacing the bodies, or no collision checking: all accepted.
  EXPECT_NO_THROW(LoadProblemFromString(
      MixedMeshConfig(urdf, "collision: {ignore_links: [fore]}\n"), "mixed.yaml", "."));
  EXPECT_NO_THROW(LoadProblemFromString(
      MixedMeshConfig(urdf,
                      "collision: {bodies: [{link: fore, shape: capsule, radius: 0.05, "
                      "length: 0.5, position: [0.25, 0, 0], rpy: [0, 1.5707963, 0]}]}\n"),
      "mixed.yaml", "."));
  EXPECT_NO_THROW(LoadProblemFromString(MixedMeshConfig(urdf, "collision: {enabled: false}\n"),
                                        "mixed.yaml", "."));
  EXPECT_THROW(LoadProblemFromString(MixedMeshConfig(urdf, "collision: {ignore_links: [elbow]}\n"),
                                     "mixed.yaml", "."),
               Error);
  // Without obstacles there is nothing to check, so nothing to load.
  EXPECT_NO_THROW(LoadProblemFromString("robot: {urdf: " + urdf +
                                            "}\nstart: {position: [0, 0.5]}\n"
                                            "goal: {position: [1.5, -0.5]}\n",
                                        "mixed.yaml", "."));
  GeometryOptions kinematics_only;
  kinematics_only.load_meshes = false;
  const RobotModel robot = RobotModel::FromUrdfFile(urdf);  // the kinematics never read meshes
  ASSERT_EQ(robot.links()[2].name, "fore");
  const RobotGeometry unloaded = RobotGeometry::FromUrdfFile(robot, urdf, kinematics_only);
  EXPECT_EQ(unloaded.links[2].skipped.size(), 1u);
  EXPECT_TRUE(unloaded.links[1].skipped.empty());
  EXPECT_THROW(RobotGeometry::FromUrdfFile(robot, urdf), Error);
}

TEST(SafetyTest, BaselinesAmongObstaclesGoThroughTheSameDenseCheck) {
  // Every report, whatever the planner or problem, has the same requirement list.
  const std::vector<std::string> gp_names = {"solver_usable",       "converged",
                                             "start_kept",          "goal_kept",
                                             "position_limits",     "velocity_limits",
                                             "acceleration_limits", "initial_path_found",
                                             "collision_free",      "end_effector_reached",
                                             "waypoints_reached",   "path_tracked"};
  for (const char* scenario :
       {"fig3_goal_config", "fig4_table_obstacle", "ur10_reach_position", "ur10_tip_line"}) {
    std::vector<std::string> names;
    for (const Requirement& x : Solve(scenario).requirements) names.push_back(x.name);
    EXPECT_EQ(names, gp_names) << scenario;
  }
  for (const char* method : {"zhang_qp", "chiaverini_dls"}) {
    // A ball on the baseline's own path, at the last wrist joint where that is farthest from
    // where it is at the start and the goal: the controllers do not see obstacles, so the run
    // goes through the ball, and the dense check must say so.
    const std::vector<std::string> base = {std::string("planner=") + method, "start.velocity=free"};
    const LoadedProblem free_space = LoadProblem(Scenario("fig3_goal_config"), base);
    const PlanResult run = Planner(free_space.spec, free_space.robot, free_space.geometry).Plan();
    ASSERT_EQ(run.report.status, PlanStatus::kSolved) << method;
    KinematicsData data(*free_space.robot);
    auto wrist_3_position = [&](const Eigen::VectorXd& q) {
      ComputeForwardKinematics(*free_space.robot, q, &data);
      return Eigen::Vector3d(data.joint_frames[5].translation());
    };
    const Eigen::Vector3d at_start = wrist_3_position(free_space.spec.start.position);
    const Eigen::Vector3d at_goal = wrist_3_position(free_space.spec.goal.position);
    Eigen::Vector3d wrist = at_start;
    double best = -1.0;
    for (const JointVector& q : run.optimized_samples.positions) {
      const Eigen::Vector3d p = wrist_3_position(q);
      const double apart = std::min((p - at_start).norm(), (p - at_goal).norm());
      if (apart > best) {
        best = apart;
        wrist = p;
      }
    }
    ASSERT_GT(best, 0.25) << method;
    std::ostringstream ball;
    ball << "obstacles=[{name: ball, shape: sphere, radius: 0.05, position: [" << wrist.x() << ", "
         << wrist.y() << ", " << wrist.z() << "]}]";
    std::vector<std::string> overrides = base;
    overrides.push_back(ball.str());
    const Report r = Solve("fig3_goal_config", overrides);
    ASSERT_TRUE(r.collision_checked) << method;
    const Requirement* q = Find(r, "collision_free");
    ASSERT_NE(q, nullptr) << method;
    EXPECT_FALSE(q->met) << method << ": " << q->detail;
    EXPECT_THAT(q->detail, HasSubstr("ball"));
    EXPECT_EQ(r.status, PlanStatus::kRequirementsNotMet) << method;
    // The same requirement list as the optimiser's, by name and order.
    std::vector<std::string> names;
    for (const Requirement& x : r.requirements) names.push_back(x.name);
    EXPECT_EQ(names, gp_names) << method;
  }
}

TEST(SafetyTest, LimitExtremaAreExactBetweenSamples) {
  // One joint of the planar arm, one interval: θ̇(0) = θ̇(1) = 3 with θ(1) − θ(0) = 1 overshoots
  // in between (the Hermite cubic peaks mid-interval); compare against brute-force sampling.
  const RobotModel planar = test::LoadRobot("planar3");
  ProblemSpec spec;
  std::vector<Eigen::VectorXd> q = {Eigen::Vector3d(2.5, 0, 0), Eigen::Vector3d(3.0, 0, 0)};
  std::vector<Eigen::VectorXd> v = {Eigen::Vector3d(3.0, 0, 0), Eigen::Vector3d(-3.0, 0, 0)};
  const Trajectory t({0.0, 1.0}, q, v);
  const LimitExtrema e = ComputeLimitExtrema(t, spec, planar);
  double brute_position = 0.0, brute_speed = 0.0;
  Eigen::VectorXd p, w;
  for (int k = 0; k <= 200000; ++k) {
    t.Evaluate(k / 200000.0, &p, &w);
    brute_position = std::max(brute_position, p[0] - planar.joints()[0].upper);
    brute_speed = std::max(brute_speed, std::abs(w[0]));
  }
  EXPECT_NEAR(e.position_excess, brute_position, 1e-9);
  EXPECT_GT(e.position_excess, 0.1);
  EXPECT_EQ(e.position_joint, 0);
  EXPECT_NEAR(e.max_speed, brute_speed, 1e-9);
  EXPECT_NEAR(e.velocity_excess, brute_speed - 2.0, 1e-9);
  // Samples 1 s apart see only the ends, which are within the position limit.
  EXPECT_LT(q[1][0], planar.joints()[0].upper);
}

TEST(SafetyTest, LoweredSpeedsKeepACrossingTrajectoryWithinThePositionLimits) {
  // Three states of the planar arm near joint 0's upper limit (π), the middle one's velocity
  // carrying both intervals past it, joint 1 crossing its lower limit on the second interval;
  // joint 2 within everywhere.
  const RobotModel planar = test::LoadRobot("planar3");
  const double top = planar.joints()[0].upper, bottom = planar.joints()[1].lower;
  const std::vector<Eigen::VectorXd> q = {Eigen::Vector3d(top - 0.3, 0.0, 0.0),
                                          Eigen::Vector3d(top - 0.05, bottom + 0.1, 0.5),
                                          Eigen::Vector3d(top - 0.2, bottom + 0.02, 1.0)};
  const std::vector<Eigen::VectorXd> v = {Eigen::Vector3d(0.5, 0.0, 0.0),
                                          Eigen::Vector3d(1.5, -0.8, 0.5),
                                          Eigen::Vector3d(0.0, 0.0, 0.5)};
  const Trajectory crossing({0.0, 1.0, 2.0}, q, v);
  ProblemSpec spec;
  ASSERT_GT(ComputeLimitExtrema(crossing, spec, planar).position_excess, 0.05);
  for (const std::pair<bool, bool>& keep : {std::pair{false, false}, std::pair{true, true}}) {
    Trajectory kept = crossing;
    EXPECT_GE(KeepWithinPositionLimits(planar, keep, &kept), 2);
    const LimitExtrema e = ComputeLimitExtrema(kept, spec, planar);
    EXPECT_LE(e.position_excess, 0.0);
    // Not lowered further than it needs: each changed interval touches its limit (to 1e-9).
    Eigen::VectorXd p;
    double highest = -INFINITY, lowest = INFINITY;
    for (int k = 0; k <= 20000; ++k) {
      kept.Evaluate(k / 10000.0, &p);
      highest = std::max(highest, p[0]);
      lowest = std::min(lowest, p[1]);
    }
    EXPECT_NEAR(highest, top, 1e-6);
    EXPECT_NEAR(lowest, bottom, 1e-6);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(kept.positions()[i], q[i]);         // positions never move
      EXPECT_EQ(kept.velocities()[i][2], v[i][2]);  // a joint within is left alone
      EXPECT_LE(kept.velocities()[i].cwiseAbs().maxCoeff(), v[i].cwiseAbs().maxCoeff());
    }
    // Held ends keep their velocities; free ones may be lowered with their interval.
    if (keep.first) {
      EXPECT_EQ(kept.velocities()[0], v[0]);
    }
    if (keep.second) {
      EXPECT_EQ(kept.velocities()[2], v[2]);
    }
  }
  // A support state past a limit cannot be mended by speeds: unchanged, and said.
  std::vector<Eigen::VectorXd> past = q;
  past[1][0] = top + 0.01;
  Trajectory outside({0.0, 1.0, 2.0}, past, v);
  EXPECT_EQ(KeepWithinPositionLimits(planar, {false, false}, &outside), -1);
  EXPECT_EQ(outside.velocities()[1], v[1]);
}

TEST(SafetyTest, TheLimitVerdictDoesNotDependOnTheOutputStep) {
  // Too fast for its duration, with neither speed hinges nor retiming: the speed limit is
  // exceeded, and said so at every --dt.
  const std::vector<std::string> fast = {"trajectory.duration=1", "limits.velocity=false"};
  std::vector<std::string> verdicts;
  for (const char* dt : {"0.01", "0.3", "0.9"}) {
    std::vector<std::string> overrides = fast;
    overrides.push_back(std::string("output.dt=") + dt);
    const Report r = Solve("fig3_goal_config", overrides);
    const Requirement* v = Find(r, "velocity_limits");
    ASSERT_NE(v, nullptr);
    EXPECT_FALSE(v->met) << dt;
    verdicts.push_back(v->detail + " | " + ToString(r.status));
  }
  EXPECT_EQ(verdicts[0], verdicts[1]);
  EXPECT_EQ(verdicts[0], verdicts[2]);
}

TEST(SafetyTest, StartAndGoalVelocitiesAreHeldExactlyByDefault) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"));
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved);
  Eigen::VectorXd q, v;
  result.optimized.Evaluate(result.optimized.start_time(), &q, &v);
  EXPECT_EQ(v.lpNorm<Eigen::Infinity>(), 0.0);
  result.optimized.Evaluate(result.optimized.end_time(), &q, &v);
  EXPECT_EQ(v.lpNorm<Eigen::Infinity>(), 0.0);
  EXPECT_THAT(Find(result.report, "start_kept")->detail, HasSubstr("qd"));
  // A soft prior is an opt-in, and then the velocity is not a requirement.
  const Report soft = Solve("fig3_goal_config", {"start.velocity_covariance=1e-3"});
  EXPECT_GT(soft.start_velocity_error, 0.1);
  EXPECT_TRUE(Find(soft, "start_kept")->met);
  EXPECT_THAT(Find(soft, "start_kept")->detail, HasSubstr("velocity not held"));
  // A given non-zero velocity is held too.
  const Report moving = Solve("fig3_goal_config", {"start.velocity=[0.2, 0, 0, 0, 0, 0]"});
  EXPECT_LT(moving.start_velocity_error, 1e-12);
  EXPECT_THROW(LoadProblem(Scenario("fig3_goal_config"),
                           {"start.velocity_fixed=true", "start.velocity_covariance=1e-3"}),
               Error);
}

TEST(SafetyTest, AReachableTipGoalHoldsOverTheDocumentedWeights) {
  for (const char* covariance : {"1e-6", "1e-5", "1e-4", "1e-3", "1e-2"}) {
    const Report r =
        Solve("ur10_reach_position", {std::string("manipulability.covariance=") + covariance});
    const Requirement* q = Find(r, "end_effector_reached");
    ASSERT_NE(q, nullptr);
    EXPECT_TRUE(q->met) << covariance << ": " << q->detail;
    EXPECT_EQ(r.status, PlanStatus::kSolved) << covariance;
  }
}

TEST(SafetyTest, AnUnconvergedSolveIsNotACleanSuccess) {
  const Report r = Solve("fig3_goal_config", {"solver.max_iterations=3"});
  EXPECT_EQ(r.status, PlanStatus::kNotConverged);
  ASSERT_NE(Find(r, "converged"), nullptr);
  EXPECT_FALSE(Find(r, "converged")->met);
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned = warned || w.find("max_iterations = 3") != std::string::npos;
  EXPECT_TRUE(warned);
  // Opting in to an early stop: solved, and still said.
  const Report early =
      Solve("fig3_goal_config", {"solver.max_iterations=3", "solver.accept_early_stop=true"});
  EXPECT_EQ(early.status, PlanStatus::kSolved);
  EXPECT_FALSE(early.warnings.empty());
  EXPECT_TRUE(Find(Solve("fig3_goal_config"), "converged")->met);
}

TEST(SafetyTest, AJointWithoutASpeedLimitIsWarnedAbout) {
  const std::string urdf = WriteTemp("spinner.urdf", R"(<robot name="spinner">
  <link name="base"/><link name="a"/><link name="b"/><link name="tip"/>
  <joint name="c1" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
  <joint name="c2" type="continuous"><parent link="a"/><child link="b"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="t" type="fixed"><parent link="b"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
</robot>)");
  const LoadedProblem loaded =
      LoadProblemFromString("robot: {urdf: " + urdf +
                                "}\nstart: {position: [0, 0.3]}\ngoal: {position: [3, -0.3]}\n"
                                "trajectory: {duration: 0.01}\noutput: {dt: 0.001}\n",
                            "spin.yaml", ".");
  const std::vector<std::string> warnings = loaded.spec.Warnings(*loaded.robot);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0], HasSubstr("limits.max_velocity"));
  const Report r = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().report;
  bool warned = false;
  for (const std::string& w : r.warnings) warned = warned || w.find("'c1'") != std::string::npos;
  EXPECT_TRUE(warned);
  ProblemSpec limited = loaded.spec;
  limited.limits.max_velocity = Eigen::VectorXd::Constant(1, 2.0);
  EXPECT_TRUE(limited.Warnings(*loaded.robot).empty());
}

TEST(SafetyTest, InfeasibleBoundaryStatesAreRefusedBeforeSolving) {
  ExpectRefused("fig3_goal_config", {"start.position=[7, -1.2, 0.001, -1.9, -1.5707963, 0.4]"},
                "start.position", "shoulder_pan_joint");
  ExpectRefused("fig3_goal_config", {"goal.position=[1.0, -1.4, 1.0, -1.2, -1.5707963, -6.5]"},
                "goal.position", "wrist_3_joint");
  // limits.margin keeps the interior in from the limits: a given goal inside it (or at the
  // limit) is accepted, a waypoint inside it is not.
  EXPECT_NO_THROW(
      LoadProblem(Scenario("fig3_goal_config"),
                  {"limits.margin=0.5", "goal.position=[1.0, -1.4, 1.0, -1.2, -1.5707963, 6.0]"}));
  ExpectRefused("fig3_goal_config",
                {"limits.margin=0.5",
                 "initialization={method: waypoints, waypoints: [[0, 0, 0, 0, 0, 6.0]]}"},
                "initialization.waypoints.0", "limits.margin");
  ExpectRefused("fig3_goal_config", {"start.velocity=[0, 0, 5, 0, 0, 0]"}, "start.velocity",
                "speed limit");
  ExpectRefused("fig3_goal_config", {"goal.velocity=[0, 0, 0, 0, 0, -3.5]"}, "goal.velocity",
                "speed limit");
  ExpectRefused("fig3_goal_config",
                {"initialization={method: waypoints, waypoints: [[0, 0, 9, 0, 0, 0]]}"},
                "initialization.waypoints.0", "elbow_joint");
  ExpectRefused("fig3_goal_config", {"state_priors=[{index: 5, mean: [0, 0, 0, 0, 0, -9]}]"},
                "state_priors.0.mean", "wrist_3_joint");
  ExpectRefused("fig3_goal_config", {"start.position=[1e308, 0, 0, 0, 0, 0]"}, "start.position");
  // A given velocity above the limit is harmless when the velocity is free.
  EXPECT_NO_THROW(LoadProblem(Scenario("fig3_goal_config"), {"start.velocity=free"}));
}

TEST(SafetyTest, AGoalAtAJointLimitIsPlannedWithAMarginForTheInterior) {
  // Wrist 3 ends at its upper limit, 2π; the margin keeps the rest of the way inside.
  const Report r = Solve("fig3_goal_config", {"limits.margin=0.05",
                                              "goal.position=[1.0, -1.4, 1.0, -1.2, -1.5707963, "
                                              "6.283185307179586]"});
  for (const Requirement& q : r.requirements) EXPECT_TRUE(q.met) << q.name << ": " << q.detail;
}

TEST(SafetyTest, APlannerChosenSoftGoalInTheMarginIsNotRefused) {
  // A reaching spec's goal configuration is an inverse-kinematics pick, held softly: in the
  // limits' margin it is the limit hinges' job to move it, not an input error (a given goal
  // there is accepted too: the margin is for the interior).
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"), {"limits.margin=0.5"});
  ProblemSpec spec = loaded.spec;
  spec.goal.fixed = false;
  spec.goal.position[5] = 6.0;  // within the URDF's ±2π, inside the 0.5 margin
  EXPECT_NO_THROW(spec.Validate(*loaded.robot, *loaded.geometry));
  EXPECT_NO_THROW(spec.ValidateRanges(*loaded.robot));
  ProblemBuilder builder(spec, loaded.robot, 0.36);
  EXPECT_NO_THROW(builder.Build(InitialTrajectory(spec)));
}

TEST(SafetyTest, NonPhysicalUrdfMagnitudesAreRefusedWithTheElement) {
  const std::string joint_origin = R"(<robot name="far"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="1e300 0 0"/>
  <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>)";
  try {
    RobotModel::FromUrdfString(joint_origin, "", "", "far.urdf");
    ADD_FAILURE() << "an origin of 1e300 m was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "far.urdf");
    EXPECT_EQ(e.key(), "j");
    EXPECT_EQ(e.line(), 2);
  }
  std::string huge_body = joint_origin;
  huge_body.replace(huge_body.find("1e300"), 5, "0.1");
  huge_body.replace(huge_body.find("<link name=\"b\"/>"), 16,
                    "<link name=\"b\"><collision><geometry><sphere radius=\"1e9\"/></geometry>"
                    "</collision></link>");
  // The body belongs to the geometry: the chain loads, its geometry does not.
  const RobotModel chain = RobotModel::FromUrdfString(huge_body);
  EXPECT_THROW(RobotGeometry::FromUrdfString(chain, huge_body), Error);
  std::string huge_limit = joint_origin;
  huge_limit.replace(huge_limit.find("1e300"), 5, "0.1");
  huge_limit.replace(huge_limit.find("upper=\"1\""), 9, "upper=\"1e9\"");
  EXPECT_THROW(RobotModel::FromUrdfString(huge_limit), Error);
}

TEST(SafetyTest, ManyObstaclesValidateAndDuplicatesAreStillFound) {
  std::ostringstream yaml;
  yaml << "robot: {urdf: " << test::RobotPath("ur10") << "}\n"
       << "start: {position: [0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4]}\n"
       << "goal: {position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5]}\nobstacles:\n";
  for (int i = 0; i < 10000; ++i) {
    yaml << "  - {name: o" << i << ", shape: sphere, radius: 0.01, position: [" << 5 + i % 100
         << ", " << 5 + i / 100 << ", 0]}\n";
  }
  EXPECT_NO_THROW(LoadProblemFromString(yaml.str(), "many.yaml", "."));
  yaml << "  - {name: o42, shape: sphere, radius: 0.01, position: [9, 9, 9]}\n";
  try {
    LoadProblemFromString(yaml.str(), "many.yaml", ".");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "obstacles.10000.name");
    EXPECT_EQ(e.line(), 10005);
  }
}

TEST(SafetyTest, ConcurrentWritersNeverLeaveAHalfWrittenFile) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"), {"output.dt=0.002"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const std::string out = test::ScratchPath("out");
  WriteOutputs(result, loaded.spec, *loaded.robot, *loaded.geometry, "t", out);
  const std::string whole = [&] {
    std::ifstream in(out + "/report.json");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  std::atomic<bool> done{false};
  std::atomic<int> broken{0}, reads{0};
  std::thread reader([&] {
    while (!done) {
      for (const char* name : {"/report.json", "/trajectory.csv"}) {
        std::ifstream in(out + name);
        std::stringstream s;
        s << in.rdbuf();
        const std::string text = s.str();
        if (text.empty() || text.back() != '\n') ++broken;
        if (std::string(name) == "/report.json" && text != whole) ++broken;
        ++reads;
      }
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < 2; ++w) {
    writers.emplace_back([&] {
      for (int round = 0; round < 6; ++round)
        WriteOutputs(result, loaded.spec, *loaded.robot, *loaded.geometry, "t", out);
    });
  }
  for (std::thread& w : writers) w.join();
  done = true;
  reader.join();
  EXPECT_EQ(broken, 0) << "of " << reads << " reads";
  EXPECT_GT(reads, 0);
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

TEST(SafetyTest, TotalTimeCoversEveryPhase) {
  const Report r = Solve("fig4_table_obstacle");
  EXPECT_GT(r.timing_ms.check, 0.0);
  EXPECT_GT(r.timing_ms.report, 0.0);
  EXPECT_GE(r.timing_ms.total, r.timing_ms.init + r.timing_ms.build + r.timing_ms.solve +
                                   r.timing_ms.check + r.timing_ms.report);
}

TEST(SafetyTest, TheSolveBreakdownAccountsForTheSolve) {
  const Report r = Solve("fig4_table_obstacle");
  const SolveBreakdown& b = r.solve_breakdown;
  // Every LM step tried costs a residual evaluation, every accepted one a Jacobian.
  EXPECT_GE(b.residual_evaluations, r.iterations);
  EXPECT_GE(b.jacobian_evaluations, r.iterations - b.rejected_steps);
  EXPECT_LE(b.rejected_steps, r.iterations);
  // The line search along steps projected onto the speed bounds costs residual evaluations.
  EXPECT_GT(b.residual_evaluations, r.iterations + 1);
  EXPECT_GT(b.linear_solver, 0.0);
  EXPECT_GT(b.jacobians, 0.0);
  EXPECT_LE(b.preprocess + b.residuals + b.jacobians + b.linear_solver, r.timing_ms.solve);
}

TEST(SafetyTest, TheSvgOfARetimedTrajectoryPlotsEachSeriesOnItsOwnTimes) {
  LoadedProblem loaded =
      LoadProblem(Scenario("fig3_goal_config"),
                  {"trajectory.duration=2", "output.dt=0.05", "limits.max_velocity=0.3"});
  loaded.spec.trajectory.duration_given = false;  // left to the planner, so retimed
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  ASSERT_GT(result.report.retime_factor, 1.0);
  ASSERT_GT(result.optimized_samples.times.size(), result.initial_samples.times.size());
  std::ostringstream svg;
  WriteManipulabilitySvg(result, "retimed", "m³", svg);
  const std::string text = svg.str();
  // Every polyline point lies inside its panel (x from 80 to 700), and the optimised series has
  // one point per optimised sample.
  const std::regex polyline("<polyline[^>]*points='([^']*)'");
  int lines = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), polyline);
       it != std::sregex_iterator(); ++it, ++lines) {
    std::istringstream points((*it)[1].str());
    std::string point;
    size_t count = 0;
    while (points >> point) {
      const double x = std::stod(point.substr(0, point.find(',')));
      EXPECT_GE(x, 80.0 - 1e-9);
      EXPECT_LE(x, 700.0 + 1e-9);
      ++count;
    }
    const size_t expected =
        lines % 2 ? result.optimized_samples.times.size() : result.initial_samples.times.size();
    EXPECT_EQ(count, expected) << "polyline " << lines;
  }
  EXPECT_EQ(lines, 4);
}

TEST(SafetyTest, EveryEntryPointRefusesMisuseWithAnError) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig3_goal_config"));
  EXPECT_THROW(Planner(loaded.spec, nullptr), Error);
  ProblemSpec wrong_size = loaded.spec;
  wrong_size.goal.position = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(Planner(wrong_size, loaded.robot, loaded.geometry), Error);
  EXPECT_THROW(ProblemBuilder(wrong_size, loaded.robot, 0.36), Error);
  EXPECT_THROW(InitialTrajectory(wrong_size), Error);
  EXPECT_THROW(ProblemBuilder(loaded.spec, nullptr, 0.36), Error);
  EXPECT_THROW(ProblemBuilder(loaded.spec, loaded.robot, NAN), Error);
  // Collision on: the planner needs the robot's geometry (or the config's bodies), and the
  // builder the collision scene made from it.
  const LoadedProblem table = LoadProblem(Scenario("fig4_table_obstacle"));
  try {
    Planner(table.spec, table.robot);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "collision.bodies");
  }
  EXPECT_NO_THROW(Planner(table.spec, table.robot, table.geometry));
  try {
    ProblemBuilder(table.spec, table.robot, 0.36);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "collision");
  }
  // A reaching spec whose goal configuration only Planner::Plan resolves.
  const LoadedProblem reach = LoadProblem(Scenario("ur10_reach_position"));
  try {
    ProblemBuilder(reach.spec, reach.robot, 0.36);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.end_effector");
  }
  EXPECT_THROW(InitialTrajectory(reach.spec), Error);
  // Build with an initial trajectory of the wrong shape.
  ProblemBuilder builder(loaded.spec, loaded.robot, 0.36);
  const Trajectory short_one({0.0, 1.0}, {loaded.spec.start.position, loaded.spec.goal.position},
                             {Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6)});
  EXPECT_THROW(builder.Build(short_one), Error);
  // The trajectory and evaluation helpers: empty, mis-sized or degenerate input.
  const Trajectory empty;
  Eigen::VectorXd q;
  EXPECT_THROW(empty.Evaluate(0.0, &q), Error);
  EXPECT_THROW(empty.SampleTimes(0.1), Error);
  EXPECT_THROW(short_one.SampleTimes(0.0), Error);
  EXPECT_THROW(short_one.SampleTimes(NAN), Error);
  EXPECT_THROW(short_one.Evaluate(NAN, &q), Error);
  EXPECT_THROW(short_one.SmoothnessCost(Eigen::MatrixXd::Identity(2, 2)), Error);
  EXPECT_THROW(Stretched(short_one, 0.0), Error);
  const RobotModel planar = test::LoadRobot("planar3");
  EXPECT_THROW(SampleDensely(short_one, planar, ManipulabilityRows::kAll, 0.1), Error);
  EXPECT_THROW(ComputeLimitExtrema(short_one, loaded.spec, planar), Error);
}

TEST(SafetyTest, ANonFiniteResultFailsAndNoReportTextSaysNan) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig4_table_obstacle"));
  PlanResult result;
  const Eigen::VectorXd q = loaded.spec.start.position;
  Eigen::VectorXd v = Eigen::VectorXd::Zero(6);
  v[2] = NAN;
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(6);
  result.initial = Trajectory({0.0, 10.0}, {q, loaded.spec.goal.position}, {rest, rest});
  result.optimized = Trajectory({0.0, 10.0}, {q, loaded.spec.goal.position}, {v, v});
  RunOutcome outcome;
  outcome.termination = "test";
  EvaluateResult(loaded.spec, *loaded.robot, outcome, &result);
  EXPECT_EQ(result.report.status, PlanStatus::kFailed);
  EXPECT_THAT(result.report.requirements[8].detail, HasSubstr("not finite"));
  EXPECT_FALSE(result.report.requirements[8].met);
  for (const Requirement& r : result.report.requirements) {
    EXPECT_EQ(r.detail.find("nan"), std::string::npos) << r.name << ": " << r.detail;
    EXPECT_EQ(r.detail.find("inf"), std::string::npos) << r.name << ": " << r.detail;
  }
  for (const std::string& w : result.report.warnings) {
    EXPECT_EQ(w.find("nan"), std::string::npos) << w;
  }
}

TEST(SafetyTest, TheObstacleFactorRefusesANonFiniteTrialPoint) {
  const LoadedProblem loaded = LoadProblem(Scenario("fig4_table_obstacle"));
  auto cache = std::make_shared<KinematicsCache>(loaded.robot);
  const int slot = cache->AddSlot();
  auto scene = std::make_shared<const CollisionScene>(
      MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry));
  const ObstacleFactor factor(cache, {slot}, {EvaluationPoint::Support()}, scene, ObstacleHinge());
  std::vector<double> state(12, 0.0);
  for (int j = 0; j < 6; ++j) state[j] = loaded.spec.start.position[j];
  const double* parameters[] = {state.data()};
  std::vector<double> residuals(factor.num_residuals());
  EXPECT_TRUE(factor.Evaluate(parameters, residuals.data(), nullptr));
  state[2] = NAN;
  EXPECT_FALSE(factor.Evaluate(parameters, residuals.data(), nullptr));
}

TEST(SafetyTest, TheDenseCheckSaysWhenItStopsAtItsBudget) {
  const LoadedProblem loaded =
      LoadProblem(Scenario("fig4_table_obstacle"), {"initialization=straight_line"});
  const Trajectory line = InitialTrajectory(loaded.spec);
  const CollisionScene scene = MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry);
  const std::vector<double> times = {0, 2, 4, 6, 8, 10};
  const ClearanceCheck full = CheckClearance(line, *loaded.robot, scene, times, 0.005);
  EXPECT_TRUE(full.complete);
  const ClearanceCheck capped = CheckClearance(line, *loaded.robot, scene, times, 0.005, 50);
  EXPECT_FALSE(capped.complete);
  EXPECT_EQ(capped.at_times.size(), times.size());
  EXPECT_LE(capped.samples, 50 + static_cast<long>(times.size()));
}

TEST(SafetyTest, AnObstacleMovedInPlaceIsNotHiddenByAStaleBroadphase) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  CollisionScene scene;
  scene.bodies = BodiesFromUrdf(ur10, test::LoadGeometry(ur10, "ur10"));
  for (int i = 0; i < 200; ++i) {  // far away, enough for the tree to be used
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() << 20.0 + i, 20.0, 0.0;
    scene.obstacles.emplace_back("far_" + std::to_string(i), Shape::Sphere(0.1), pose);
  }
  scene.obstacle_tree = ObstacleTree(scene.obstacles);
  EXPECT_EQ(CurrentTree(scene), &scene.obstacle_tree);
  // Edited in place: same count, one obstacle now on the arm.
  Eigen::Isometry3d on_arm = Eigen::Isometry3d::Identity();
  on_arm.translation() << 0.0, 0.0, 0.3;
  scene.obstacles[7] = Obstacle("moved", Shape::Sphere(0.1), on_arm);
  EXPECT_EQ(CurrentTree(scene), nullptr);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  const Trajectory still({0.0, 1.0}, {q, q}, {q, q});
  const ClearanceCheck check = CheckClearance(still, ur10, scene, {0.0, 1.0}, 0.005);
  EXPECT_LT(check.min_clearance, 0.0);
  EXPECT_EQ(check.obstacle, "moved");
}

TEST(SafetyTest, MaxManipulabilityIsNotSharedByRobotsThatDifferInOneAxis) {
  std::ifstream in(test::RobotPath("planar3"));
  std::stringstream text;
  text << in.rdbuf();
  std::string tilted = text.str();
  // Joint 3's axis from z to y: same name, same lengths, same limits, other kinematics.
  const size_t joint3 = tilted.find("<joint name=\"joint3\"");
  tilted.replace(tilted.find("<axis xyz=\"0 0 1\"/>", joint3), 19, "<axis xyz=\"0 1 0\"/>");
  const RobotModel planar = RobotModel::FromUrdfString(text.str());
  const RobotModel other = RobotModel::FromUrdfString(tilted);
  ASSERT_EQ(planar.name(), other.name());
  for (ManipulabilityRows rows : {ManipulabilityRows::kAll, ManipulabilityRows::kTranslational}) {
    const double a = EstimateMaxManipulability(planar, rows);
    const double b = EstimateMaxManipulability(other, rows);
    EXPECT_GT(std::abs(a - b), 1e-3 * std::max(a, b)) << a << " vs " << b;
    EXPECT_EQ(EstimateMaxManipulability(other, rows), b);  // and the memo still answers
  }
}

}  // namespace
}  // namespace manipopt
