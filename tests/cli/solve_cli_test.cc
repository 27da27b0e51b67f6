// `manipopt solve`, `manipopt validate` and `manipopt view` run as a user would: exit codes,
// output files, one-line errors.
#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/cli_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kFig3 =
    std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml";

TEST(SolveCliTest, WritesEveryOutputAndExitsZero) {
  const std::string out = TempPath("out");
  const CliRun run = Manipopt("solve " + kFig3 + " --out " + out + " --dt 0.05");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("manipulability   avg"));
  EXPECT_THAT(run.out, HasSubstr("status: solved"));

  const std::string csv = ReadAll(out + "/trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,shoulder_pan_joint_pos,shoulder_lift_joint_pos,elbow_joint_pos,wrist_1_joint_pos,"
            "wrist_2_joint_pos,wrist_3_joint_pos,shoulder_pan_joint_vel,shoulder_lift_joint_vel,"
            "elbow_joint_vel,wrist_1_joint_vel,wrist_2_joint_vel,wrist_3_joint_vel,"
            "shoulder_pan_joint_acc,shoulder_lift_joint_acc,elbow_joint_acc,wrist_1_joint_acc,"
            "wrist_2_joint_acc,wrist_3_joint_acc,manipulability,sigma_min");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 201);  // header + 10 s / 0.05 s + 1
  const std::string json = ReadAll(out + "/trajectory.json");
  EXPECT_THAT(json, HasSubstr("\"joint_names\":[\"shoulder_pan_joint\""));
  EXPECT_THAT(json, HasSubstr("\"time_from_start\":10"));
  const std::string report = ReadAll(out + "/report.json");
  for (const char* key :
       {"\"status\":\"solved\"", "\"iterations\":", "\"termination\":", "\"timing_ms\":{\"init\":",
        "\"manipulability\":{\"initial\":{\"avg\":", "\"sigma_min\":", "\"smoothness_cost\":",
        "\"max_joint_speed\":", "\"goal_error\":", "\"factor_costs\":{",
        "\"gp_prior\":", "\"manipulability\":", "\"requirements\":["}) {
    EXPECT_THAT(report, HasSubstr(key));
  }
  const std::string svg = ReadAll(out + "/manipulability.svg");
  EXPECT_THAT(svg, HasSubstr("<svg"));
  EXPECT_THAT(svg, HasSubstr("optimised"));
  for (const std::string* text : {&csv, &json, &report, &svg}) {
    EXPECT_THAT(*text, Not(HasSubstr("nan")));
    EXPECT_THAT(*text, Not(HasSubstr("inf")));
  }
}

TEST(SolveCliTest, JsonPrintsTheReport) {
  const CliRun run = Manipopt("solve " + kFig3 + " --out " + TempPath("out") + " --json --dt 0.1");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out.substr(0, 20), "{\"status\":\"solved\",\"");
}

TEST(SolveCliTest, UnmetRequirementExitsOne) {
  const CliRun run = Manipopt("solve " + kFig3 + " --out " + TempPath("out") +
                              " --set limits.max_velocity=0.05 --set limits.retime=false --dt 0.1");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_THAT(run.out, HasSubstr("NOT MET: velocity_limits"));
}

TEST(SolveCliTest, BadInputExitsTwoWithOneLine) {
  ExpectUsageError(Manipopt("solve /nonexistent.yaml"), "/nonexistent.yaml");
  ExpectUsageError(Manipopt("solve"), "exactly one CONFIG.yaml");
  ExpectUsageError(Manipopt("solve " + kFig3 + " --set manipulability.covariance=0"),
                   "--set: manipulability.covariance");
  ExpectUsageError(Manipopt("solve " + kFig3 + " --set"), "--set: needs a value");
  ExpectUsageError(Manipopt("solve " + kFig3 + " --dt -1"), "--dt");
  ExpectUsageError(Manipopt("solve " + kFig3 + " --dt abc"), "--dt");
  const std::string bad = TempPath("bad.yaml");
  std::ofstream(bad) << "robot:\n  urdf: " << test::RobotPath("ur10")
                     << "\nstart:\n  position: [0, 0, 0]\ngoal:\n  position: [0, 0, 0, 0, 0, 0]\n";
  ExpectUsageError(Manipopt("solve " + bad), bad + ":4: start.position: needs 6 values");
  ExpectUsageError(Manipopt("validate " + bad), bad + ":4: start.position");
}

TEST(CliTest, VersionFromCMakeAndHelp) {
  const CliRun version = Manipopt("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, std::string("manipopt ") + MANIPOPT_PROJECT_VERSION + "\n");
  for (const char* help : {"help", "--help"}) {
    const CliRun run = Manipopt(help);
    EXPECT_EQ(run.exit_code, 0) << help;
    EXPECT_THAT(run.out, HasSubstr("usage: manipopt <command>"));
    EXPECT_EQ(run.err, "");
  }
  const CliRun none = Manipopt("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("usage: manipopt"));
}

TEST(ValidateCliTest, AcceptsTheBundledScenario) {
  const CliRun run = Manipopt("validate " + kFig3);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("valid (ur10, 6 joints, 11 support states)"));
}

TEST(ViewCliTest, SolveWritesTheViewerAndViewRewritesIt) {
  const std::string out = TempPath("out");
  const CliRun solve = Manipopt("solve " + kFig3 + " --out " + out + " --dt 0.1");
  ASSERT_EQ(solve.exit_code, 0) << solve.err;
  EXPECT_THAT(solve.out, HasSubstr("scene.json, viewer.html}"));
  const std::string page = ReadAll(out + "/viewer.html");
  ASSERT_GT(page.size(), 100000u);
  std::filesystem::remove(out + "/viewer.html");
  const CliRun view = Manipopt("view " + out);
  ASSERT_EQ(view.exit_code, 0) << view.err;
  EXPECT_EQ(view.out, out + "/viewer.html\n");
  EXPECT_EQ(view.err, "");
  EXPECT_TRUE(ReadAll(out + "/viewer.html") == page);

  const std::string off = TempPath("off");
  const CliRun quiet =
      Manipopt("solve " + kFig3 + " --out " + off + " --dt 0.1 --set output.viewer=false");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_FALSE(std::filesystem::exists(off + "/viewer.html"));
  EXPECT_THAT(quiet.out, Not(HasSubstr("viewer.html")));
}

TEST(ViewCliTest, BadInputExitsTwoWithOneLine) {
  ExpectUsageError(Manipopt("view"), "exactly one OUT_DIR");
  ExpectUsageError(Manipopt("view /nonexistent_folder"), "/nonexistent_folder: not a folder");
  const std::string empty = TempPath("empty");
  std::filesystem::create_directories(empty);
  ExpectUsageError(Manipopt("view " + empty), empty + "/scene.json");
  std::ofstream(empty + "/scene.json") << "[1, 2]\n";
  ExpectUsageError(Manipopt("view " + empty), empty + "/scene.json:1: format: not a scene.json");
  EXPECT_FALSE(std::filesystem::exists(empty + "/viewer.html"));
}

}  // namespace
}  // namespace manipopt
