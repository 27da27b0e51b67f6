// end_effector_path: the tip follows a timed path at every dense sample while the manipulability
// factors work in its null space; IK along the path initialises; paths from files; bad paths
// are refused naming the key (and the file's line); the reactive Zhang QP baseline tracks the
// same path.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/baselines/zhang_qp.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>
#include "solver/solver_test_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using test::FindRequirement;
using test::ScenarioPath;
using ::testing::HasSubstr;

Eigen::Isometry3d TipPose(const RobotModel& robot, const Eigen::VectorXd& q) {
  KinematicsData data(robot);
  ComputeForwardKinematics(robot, q, &data);
  return data.tip_pose;
}

std::string Row(double t, const Eigen::Vector3d& p) {
  char text[160];
  std::snprintf(text, sizeof(text), "[%.9g, %.9g, %.9g, %.9g]", t, p.x(), p.y(), p.z());
  return text;
}

// A UR10 problem whose tip moves from where `start` puts it by `offset` in `duration` seconds
// at constant speed, the end left free.
LoadedProblem LineProblem(const Eigen::VectorXd& start, const Eigen::Vector3d& offset,
                          double duration, const std::vector<std::string>& overrides = {}) {
  const RobotModel ur10 = test::LoadRobot("ur10");
  const Eigen::Vector3d from = TipPose(ur10, start).translation();
  std::string q = "[";
  for (int j = 0; j < start.size(); ++j) q += (j ? ", " : "") + std::to_string(start[j]);
  q += "]";
  const std::string yaml =
      "robot: {urdf: ../robots/ur10.urdf}\n"
      "trajectory: {support_states: 19, qc: 1.0e-3}\n"
      "start: {position: " +
      q +
      "}\n"
      "goal: {position: free}\n"
      "end_effector_path:\n  points: [" +
      Row(0.0, from) + ", " + Row(duration, from + offset) +
      "]\n"
      "output: {dt: 0.01}\n";
  return LoadProblemFromString(yaml, "line.yaml",
                               std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios", overrides);
}

// The largest tip distance to the straight line's point at each time, every 5 ms.
double WorstLineError(const PlanResult& result, const RobotModel& robot,
                      const Eigen::Vector3d& from, const Eigen::Vector3d& to, double duration) {
  double worst = 0.0;
  Eigen::VectorXd q;
  for (double t = 0.0; t <= duration + 1e-12; t += 0.005) {
    result.optimized.Evaluate(t, &q);
    const Eigen::Vector3d wanted = from + (t / duration) * (to - from);
    worst = std::max(worst, (TipPose(robot, q).translation() - wanted).norm());
  }
  return worst;
}

TEST(TipPathTest, TheTipFollowsAStraightLineAtConstantSpeedAndManipulabilityRises) {
  // The bundled scenario, and lines in other directions from other starts.
  struct Case {
    Eigen::VectorXd start;
    Eigen::Vector3d offset;
  };
  Eigen::VectorXd wrist_low(6), elbow_up(6);
  wrist_low << 0.0, -1.3, 1.6, -1.9, 0.3, 0.0;
  elbow_up << 0.5, -1.0, 1.2, -1.5, -1.2, 0.3;
  for (const Case& c : {Case{wrist_low, Eigen::Vector3d(0, -0.9, 0)},
                        Case{elbow_up, Eigen::Vector3d(-0.3, -0.6, 0.2).normalized() * 0.9},
                        Case{wrist_low, Eigen::Vector3d(-0.5, 0.0, 0.4).normalized() * 0.9}}) {
    SCOPED_TRACE(::testing::Message()
                 << "line " << c.offset.transpose() << " from " << c.start.transpose());
    const LoadedProblem loaded = LineProblem(c.start, c.offset, 9.0);
    ASSERT_TRUE(loaded.spec.goal.position_free);
    EXPECT_DOUBLE_EQ(loaded.spec.trajectory.duration, 9.0);  // the path's end
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    const Report& r = result.report;
    EXPECT_EQ(r.status, PlanStatus::kSolved) << FindRequirement(r, "path_tracked").detail;
    const Eigen::Vector3d from = TipPose(*loaded.robot, c.start).translation();
    EXPECT_LE(WorstLineError(result, *loaded.robot, from, from + c.offset, 9.0), 1e-3);
    ASSERT_TRUE(r.path_tracking_optimized.checked);
    EXPECT_LE(r.path_tracking_optimized.max_distance, 1e-3);
    EXPECT_LE(r.path_tracking_optimized.rms_distance, r.path_tracking_optimized.max_distance);
    EXPECT_GE(r.path_tracking_optimized.samples, 900);
    // The null space spent on dexterity: m above the IK initialisation's.
    EXPECT_GT(r.manipulability_optimized.avg, 1.05 * r.manipulability_initial.avg);
    EXPECT_TRUE(FindRequirement(r, "path_tracked").met);
  }
}

TEST(TipPathTest, APathOutOfReachFailsPathTrackedAndSaysWhere) {
  // This line ends 1.04 m out and 0.86 m up: past the UR10's straight-elbow reach.
  Eigen::VectorXd elbow_up(6);
  elbow_up << 0.5, -1.0, 1.2, -1.5, -1.2, 0.3;
  const LoadedProblem loaded =
      LineProblem(elbow_up, Eigen::Vector3d(-0.3, 0.2, 0.3).normalized() * 0.9, 9.0);
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kRequirementsNotMet);
  const Requirement& tracked = FindRequirement(result.report, "path_tracked");
  EXPECT_FALSE(tracked.met);
  EXPECT_THAT(tracked.detail, HasSubstr("worst at t = 9 s"));
  EXPECT_THAT(result.report.warnings,
              ::testing::Contains(HasSubstr("inverse kinematics could not follow")));
}

TEST(TipPathTest, TheBundledScenarioStartsAtThePathsVelocityAndEndsFree) {
  const LoadedProblem loaded = LoadProblem(ScenarioPath("ur10_tip_line"));
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  ASSERT_EQ(result.report.status, PlanStatus::kSolved);
  // J θ̇(0) is the path's 0.1 m/s along −y, with no null-space motion yet.
  Eigen::VectorXd q, v;
  result.optimized.Evaluate(0.0, &q, &v);
  KinematicsData data(*loaded.robot);
  ComputeForwardKinematics(*loaded.robot, q, &data);
  const Eigen::Vector3d tip_velocity = data.jacobian.topRows<3>() * v;
  EXPECT_LT((tip_velocity - Eigen::Vector3d(0, -0.1, 0)).norm(), 1e-4);
  const Eigen::VectorXd least = PathVelocity(*loaded.robot, q, loaded.spec.end_effector_path, 0.0);
  EXPECT_LT((v - least).norm(), 1e-6);
  // The end is the optimiser's: moving, and said so.
  EXPECT_THAT(result.report.warnings, ::testing::Contains(HasSubstr("the arm moves at up to")));
  EXPECT_EQ(result.report.goal_error, 0.0);
  EXPECT_THAT(FindRequirement(result.report, "goal_kept").detail, HasSubstr("position not held"));
  // IK along the path is already on it: the initial trajectory tracks within 1 mm too.
  EXPECT_LE(result.report.path_tracking_initial.max_distance, 1e-3);
}

TEST(TipPathTest, WithoutInterpolatedStatesThePathKeepsItsOwnPointsBetweenSupportStates) {
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("ur10_tip_line"), {"trajectory.interpolated_per_interval=0"});
  const int count = loaded.spec.trajectory.support_states;
  // One factor per support state but the fixed start, one per interval.
  ProblemSpec free_end = loaded.spec;
  free_end.goal.position = loaded.spec.start.position;  // what the planner fills in
  ProblemBuilder filled(free_end, loaded.robot, 0.36);
  filled.Build(InitialTrajectory(free_end));
  EXPECT_EQ(filled.num_residual_blocks("end_effector_path"), (count - 1) + (count - 1));
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved)
      << FindRequirement(result.report, "path_tracked").detail;
  EXPECT_LE(result.report.path_tracking_optimized.max_distance, 1e-3);
}

TEST(TipPathTest, APosePathHoldsPositionAndOrientation) {
  // A 0.3 m line with the start's orientation kept: a 6-joint arm has no null space left.
  const RobotModel ur10 = test::LoadRobot("ur10");
  Eigen::VectorXd start(6);
  start << 0.5, -1.0, 1.2, -1.5, -1.2, 0.3;
  const Eigen::Isometry3d tip = TipPose(ur10, start);
  const Eigen::Quaterniond o(tip.linear());
  char rows[400];
  const Eigen::Vector3d p = tip.translation(), e = p + Eigen::Vector3d(0.0, 0.2, -0.2236);
  std::snprintf(rows, sizeof(rows),
                "[[0, %.9g, %.9g, %.9g, %.9g, %.9g, %.9g, %.9g], [4, %.9g, %.9g, %.9g, %.9g, %.9g, "
                "%.9g, %.9g]]",
                p.x(), p.y(), p.z(), o.x(), o.y(), o.z(), o.w(), e.x(), e.y(), e.z(), o.x(), o.y(),
                o.z(), o.w());
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("ur10_tip_line"),
                  {"start.position=[0.5, -1.0, 1.2, -1.5, -1.2, 0.3]",
                   std::string("end_effector_path.points=") + rows, "trajectory.duration=4"});
  ASSERT_TRUE(loaded.spec.end_effector_path.has_orientation());
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved)
      << FindRequirement(result.report, "path_tracked").detail;
  EXPECT_LE(result.report.path_tracking_optimized.max_distance, 1e-3);
  EXPECT_LE(result.report.path_tracking_optimized.max_angle, 0.01);
}

TEST(TipPathTest, APathFromAFileGivesTheSameResultAsInline) {
  const std::string csv = test::ScratchPath("line.csv");
  {
    std::ofstream out(csv);
    out << "t,x,y,z\n# the bundled line\n0.0, 0.825303, 0.252023, 0.578485\n\n"
           "9.0, 0.825303, -0.647977, 0.578485\r\n";
  }
  const LoadedProblem inline_path = LoadProblem(ScenarioPath("ur10_tip_line"));
  const LoadedProblem from_file = LoadProblem(
      ScenarioPath("ur10_tip_line"),
      {"end_effector_path={file: " + csv + "}", "end_effector_path.tolerance.position=0.001"});
  ASSERT_EQ(from_file.spec.end_effector_path.file, csv);
  EXPECT_EQ(from_file.spec.end_effector_path.file_lines, (std::vector<int>{3, 5}));
  const PlanResult a = Planner(inline_path.spec, inline_path.robot, inline_path.geometry).Plan();
  const PlanResult b = Planner(from_file.spec, from_file.robot, from_file.geometry).Plan();
  ASSERT_EQ(a.optimized.num_support_states(), b.optimized.num_support_states());
  for (int i = 0; i < a.optimized.num_support_states(); ++i) {
    EXPECT_EQ(a.optimized.positions()[i], b.optimized.positions()[i]) << i;
  }
}

TEST(TipPathTest, APathOverPartOfTheTrajectoryHoldsItsSpanAndWarns) {
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("ur10_tip_line"),
                  {"trajectory.duration=10", "end_effector_path.points.1.0=6.0"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kSolved)
      << FindRequirement(result.report, "path_tracked").detail;
  EXPECT_THAT(result.report.warnings,
              ::testing::Contains(HasSubstr("end_effector_path covers t = 0 to 6 s")));
  EXPECT_LE(result.report.path_tracking_optimized.max_distance, 1e-3);
}

TEST(TipPathTest, BadPathsAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"end_effector_path.points.1.0=0.0", "end_effector_path.points.1"},
      {"end_effector_path.points.1=[9, 1, 2]", "end_effector_path.points.1"},
      {"end_effector_path.points.1=[9, 1, 2, 3, 0, 0, 0, 1]", "end_effector_path.points.1"},
      {"end_effector_path.points.0=[0, 1, 2, 3, 0, 0, 0.5, 0.5]", "end_effector_path.points.0"},
      {"end_effector_path.points.1.1=.nan", "end_effector_path.points.1.1"},
      {"end_effector_path.points=[[0, 0.825303, 0.252023, 0.578485]]", "end_effector_path.points"},
      {"end_effector_path.points.0.1=0.9", "end_effector_path.points.0"},  // start off the path
      {"trajectory.duration=5", "end_effector_path.points.1"},
      {"trajectory.duration=auto", "trajectory.duration"},
      {"end_effector_path.interpolation=cubic", "end_effector_path.interpolation"},
      {"end_effector_path.free_axis=z", "end_effector_path.free_axis"},
      {"end_effector_path.orientation_covariance=1e-6", "end_effector_path.orientation_covariance"},
      {"end_effector_path.covariance=0", "end_effector_path.covariance"},
      {"end_effector_path.tolerance.position=-1", "end_effector_path.tolerance.position"},
      {"end_effector_path.file=path.csv", "end_effector_path.file"},  // with points
      {"end_effector_path.speed=1", "end_effector_path.speed"},
      {"goal={end_effector: [0.5, 0.5, 0.5]}", "goal.end_effector"},
      {"goal.fixed=true", "goal.fixed"},
      {"initialization=planner", "initialization"},
      // A fixed goal configuration whose tip is not at the path's end.
      {"goal={position: [0.0, -1.3, 1.6, -1.9, 0.3, 0.0]}", "goal.position"},
  };
  test::ExpectEachOverrideRefused(ScenarioPath("ur10_tip_line"), bad);

  // goal.position: free needs a path.
  try {
    LoadProblem(ScenarioPath("fig3_goal_config"), {"goal.position=free"});
    ADD_FAILURE() << "a free goal without a path was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "goal.position") << e.what();
  }
}

TEST(TipPathTest, AFilesBadRowIsNamedByItsLine) {
  const std::string csv = test::ScratchPath("bad.csv");
  const std::vector<std::pair<std::string, std::string>> files = {
      {"t x y z\n0 0.825303 0.252023 0.578485\n9 0.8 oops 0.5\n",
       "bad.csv:3: 'oops' is not a number"},
      {"0 0.825303 0.252023 0.578485\n9 0.8 -0.6\n", "bad.csv:2: a point is t, x, y, z"},
      {"0 0.825303 0.252023 0.578485\n0 0.8 -0.6 0.5\n", "bad.csv:2: times must increase strictly"},
      {"0 0.825303 0.252023 0.578485\n9 0.8 -0.6 0.5\n", "bad.csv:2: its time must be within"},
      {"# nothing\n\n", "holds no path points"},
  };
  for (const auto& [text, message] : files) {
    {
      std::ofstream out(csv);
      out << text;
    }
    try {
      LoadProblem(ScenarioPath("ur10_tip_line"),
                  {"end_effector_path={file: " + csv + "}", "trajectory.duration=5"});
      ADD_FAILURE() << text << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "end_effector_path.file") << e.what();
      EXPECT_THAT(e.what(), HasSubstr(message)) << e.what();
    }
  }
  try {
    LoadProblem(ScenarioPath("ur10_tip_line"), {"end_effector_path={file: /nonexistent/p.csv}"});
    ADD_FAILURE() << "a missing file was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.key(), "end_effector_path.file") << e.what();
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/p.csv"));
  }
}

TEST(TipPathTest, TheZhangQpBaselineTracksThePathReactively) {
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("ur10_tip_line"), {"planner=zhang_qp", "start.velocity=free"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  const Report& r = result.report;
  EXPECT_EQ(r.method, "zhang_qp");
  EXPECT_EQ(r.iterations, 900);  // 9 s at output.dt = 0.01 s
  ASSERT_TRUE(r.path_tracking_optimized.checked);
  EXPECT_LE(r.path_tracking_optimized.max_distance, 5e-3);
  EXPECT_LE(r.path_tracking_optimized.rms_distance, 1e-3);
  // Its null-space gradient raises m above IK along the path's.
  EXPECT_GT(r.manipulability_optimized.avg, 1.5 * 0.0924);
  // The DLS baseline, or a pose path, is refused naming the planner.
  LoadedProblem dls = LoadProblem(ScenarioPath("ur10_tip_line"), {"planner=chiaverini_dls"});
  LoadedProblem pose = LoadProblem(ScenarioPath("ur10_tip_line"), {"planner=zhang_qp"});
  const Eigen::Quaterniond o(TipPose(*pose.robot, pose.spec.start.position).linear());
  pose.spec.end_effector_path.orientations = {o, o};
  for (const LoadedProblem* refused : {&dls, &pose}) {
    try {
      Planner(refused->spec, refused->robot, refused->geometry).Plan();
      ADD_FAILURE() << ToString(refused->spec.planner.kind) << " was accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), "planner") << e.what();
    }
  }
}

TEST(TipPathTest, TipPathInterpolatesLinearlyAndSlerps) {
  TipPath path;
  path.times = {0.0, 2.0, 3.0};
  path.positions = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(2, 1, 0)};
  EXPECT_TRUE(path.At(1.0).position.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(path.At(2.5).position.isApprox(Eigen::Vector3d(2, 0.5, 0)));
  EXPECT_TRUE(path.At(7.0).position.isApprox(Eigen::Vector3d(2, 1, 0)));  // clamped
  Eigen::Vector3d v, w;
  path.Velocity(1.0, &v, &w);
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(1, 0, 0)));
  path.Velocity(2.0, &v, &w);  // the mean of the two segments at their shared point
  EXPECT_TRUE(v.isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(path.Covers(3.0) && !path.Covers(3.1) && !path.Covers(-0.1));
  path.orientations = {Eigen::Quaterniond::Identity(),
                       Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())),
                       Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()))};
  const Eigen::AngleAxisd half(*path.At(1.0).orientation);
  EXPECT_NEAR(half.angle(), 0.5, 1e-12);
  path.Velocity(1.0, &v, &w);
  EXPECT_TRUE(w.isApprox(Eigen::Vector3d(0, 0, 0.5)));
}

}  // namespace
}  // namespace manipopt
