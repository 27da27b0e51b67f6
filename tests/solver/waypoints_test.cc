// end_effector_waypoints: tip targets at given times, on support or interpolated states,
// checked at their times; a missed one is named; the deprecated end_effector key warns.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>
#include "solver/solver_test_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using test::FindRequirement;
using test::ScenarioPath;
using ::testing::HasSubstr;

TEST(WaypointsTest, TheTipPassesEachWaypointAtItsTimeWithinAMillimetre) {
  for (const std::vector<std::string>& overrides :
       {std::vector<std::string>{},
        // A waypoint exactly on a support state (t = 5 s of 11 states over 10 s), and a strong
        // manipulability pull that the stiffening must overcome.
        {"end_effector_waypoints.0.time=5.0", "manipulability.covariance=3e-5"},
        // Speed limits the unconstrained plan exceeds: met by the optimiser, not by stretching
        // time past the waypoints.
        {"limits.max_velocity=1.5"}}) {
    const LoadedProblem loaded = LoadProblem(ScenarioPath("ur10_tip_waypoints"), overrides);
    const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
    EXPECT_EQ(result.report.status, PlanStatus::kSolved)
        << FindRequirement(result.report, "waypoints_reached").detail;
    ASSERT_EQ(result.report.waypoint_errors.size(), loaded.spec.end_effector_waypoints.size());
    // The given duration is kept (no stretch), and the speed limits are met without one.
    EXPECT_EQ(result.optimized.end_time(), loaded.spec.trajectory.duration);
    EXPECT_LE(result.report.retime_factor, 1.0);
    EXPECT_TRUE(FindRequirement(result.report, "velocity_limits").met)
        << FindRequirement(result.report, "velocity_limits").detail;
    KinematicsData data(*loaded.robot);
    Eigen::VectorXd q;
    for (size_t k = 0; k < loaded.spec.end_effector_waypoints.size(); ++k) {
      const TipWaypoint& w = loaded.spec.end_effector_waypoints[k];
      // At its given time: retiming never moves a waypoint.
      result.optimized.Evaluate(w.time, &q);
      ComputeForwardKinematics(*loaded.robot, q, &data);
      const TipError miss = MeasureTipError(data.tip_pose, w.target);
      EXPECT_LE(miss.distance, 1e-3) << k;
      if (w.target.orientation) {
        EXPECT_LE(miss.angle, 0.01) << k;
      }
      EXPECT_NEAR(result.report.waypoint_errors[k].distance, miss.distance, 1e-12);
    }
  }
}

TEST(WaypointsTest, AMissedWaypointIsNamedAndFailsThePlan) {
  // Out of the UR10's reach.
  const LoadedProblem loaded = LoadProblem(ScenarioPath("ur10_tip_waypoints"),
                                           {"end_effector_waypoints.0.position=[3.0, 0, 0]"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  EXPECT_EQ(result.report.status, PlanStatus::kRequirementsNotMet);
  const Requirement& r = FindRequirement(result.report, "waypoints_reached");
  EXPECT_FALSE(r.met);
  EXPECT_THAT(r.detail, HasSubstr("end_effector_waypoints.0 missed at t = "));
  EXPECT_THAT(r.detail, HasSubstr("(tolerance 0.001 m)"));
}

TEST(WaypointsTest, BadWaypointsAreRefusedNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"end_effector_waypoints.0.time=11", "end_effector_waypoints.0.time"},
      {"end_effector_waypoints.0.time=-1", "end_effector_waypoints.0.time"},
      {"end_effector_waypoints.0={position: [0.4, 0.4, 1.2]}", "end_effector_waypoints.0.time"},
      {"end_effector_waypoints.0={time: 2}", "end_effector_waypoints.0.position"},
      {"end_effector_waypoints.0.speed=2", "end_effector_waypoints.0.speed"},
      {"end_effector_waypoints.0.covariance=0", "end_effector_waypoints.0.covariance"},
      {"end_effector_waypoints=3", "end_effector_waypoints"},
      {"trajectory.duration=auto", "end_effector_waypoints.0.time"},
  };
  test::ExpectEachOverrideRefused(ScenarioPath("ur10_tip_waypoints"), bad);

  // The baselines servo one target.
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("ur10_tip_waypoints"), {"planner=zhang_qp"});
  EXPECT_THROW(Planner(loaded.spec, loaded.robot, loaded.geometry).Plan(), Error);
}

TEST(WaypointsTest, TheOldEndEffectorKeyStillWorksAndWarns) {
  const LoadedProblem loaded =
      LoadProblem(ScenarioPath("fig3_goal_config"),
                  {"goal.fixed=false", "end_effector={position: [0.45, 0.40, 1.20], index: 3}"});
  const PlanResult result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  bool warned = false;
  for (const std::string& w : result.report.warnings) {
    warned = warned || w.find("end_effector key is deprecated") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  // goal.end_effector does not warn.
  const LoadedProblem reach = LoadProblem(ScenarioPath("ur10_reach_position"));
  for (const std::string& w :
       Planner(reach.spec, reach.robot, reach.geometry).Plan().report.warnings) {
    EXPECT_EQ(w.find("deprecated"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace manipopt
