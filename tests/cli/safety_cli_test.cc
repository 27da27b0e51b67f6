// The safe-by-default promises as a user meets them on the command line: refusals before
// solving with one line and exit code 2, verdicts that do not depend on --dt, hostile files.
#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/cli_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kScenarios = std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/";
const std::string kFig3 = kScenarios + "fig3_goal_config.yaml";
const std::string kUr10 = test::RobotPath("ur10");

TEST(SafetyCliTest, InfeasibleProblemsAreRefusedBeforeSolvingWithOneLine) {
  const std::string out = TempPath("out");
  for (const std::string set :
       {"start.position=[1e308,0,0,0,0,0]", "start.position=[7,-1.2,0.001,-1.9,-1.5707963,0.4]",
        "goal.velocity=[0,0,0,0,0,9]"}) {
    const std::string key = set.substr(0, set.find('='));
    ExpectUsageError(Manipopt("validate " + kFig3 + " --set '" + set + "'"), key);
    ExpectUsageError(Manipopt("solve " + kFig3 + " --out " + out + " --set '" + set + "'"), key);
  }
  // Nothing was solved, so nothing was written.
  struct stat info;
  EXPECT_NE(stat((out + "/report.json").c_str(), &info), 0);
  // A start in the table, from the config's own line.
  const std::string table = TempPath("table.yaml");
  std::ofstream(table) << "robot: {urdf: " << kUr10 << "}\n"
                       << "start: {position: [0, -0.3, 1.2, -2.4, -1.5707963, 0]}\n"
                       << "goal: {position: [1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5]}\n"
                       << "obstacles: [{name: table_top, shape: box, size: [0.7, 1.2, 0.05], "
                          "position: [0.95, 0.0, 0.15]}]\n";
  ExpectUsageError(Manipopt("validate " + table), table + ":2: start.position: is in collision");
}

TEST(SafetyCliTest, AnUnreachableTipTargetNamesTheFileLineAndKey) {
  const std::string far = TempPath("far.yaml");
  std::ofstream(far) << "robot: {urdf: " << kUr10 << "}\n"
                     << "start: {position: [0.3, -1.2, 0.5, -1.9, -1.5707963, 0.4]}\n"
                     << "goal:\n  end_effector: [5, 0, 0]\n";
  ExpectUsageError(Manipopt("solve " + far + " --out " + TempPath("out")),
                   far + ":4: goal.end_effector: no inverse-kinematics solution");
}

TEST(SafetyCliTest, ABadPathFileNamesTheConfigLineTheFileAndItsLine) {
  const std::string csv = TempPath("path.csv");
  std::ofstream(csv) << "t,x,y,z\n0,0.825303,0.252023,0.578485\n9,0.8,-0.6\n";
  const std::string config = TempPath("path.yaml");
  std::ofstream(config) << "robot: {urdf: " << kUr10 << "}\n"
                        << "start: {position: [0.0, -1.3, 1.6, -1.9, 0.3, 0.0]}\n"
                        << "end_effector_path:\n  file: " << csv << "\n";
  ExpectUsageError(Manipopt("solve " + config + " --out " + TempPath("out")),
                   config + ":4: end_effector_path.file: " + csv + ":3: a point is t, x, y, z");
  // The bundled line solves, and its report says how closely the tip followed it.
  const std::string out = TempPath("line");
  const CliRun line = Manipopt("solve " + kScenarios + "ur10_tip_line.yaml --out " + out);
  EXPECT_EQ(line.exit_code, 0) << line.out << line.err;
  EXPECT_THAT(line.out, HasSubstr("path tracking    max "));
  EXPECT_THAT(ReadAll(out + "/report.json"),
              HasSubstr("\"path_tracking\":{\"initial\":{\"max_error\":"));
}

TEST(SafetyCliTest, AMeshThatCannotBeFoundIsAnErrorNamingTheUri) {
  const std::string urdf = TempPath("mixed.urdf");
  std::ofstream(urdf) << R"(<robot name="mixed">
  <link name="base"/>
  <link name="upper"><collision><origin xyz="0.25 0 0"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="fore"><collision><geometry><mesh filename="package://mixed/meshes/fore.stl"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="2" effort="1"/></joint>
</robot>)";
  const std::string config = TempPath("mixed.yaml");
  std::ofstream(config)
      << "robot: {urdf: " << urdf << "}\nstart: {position: [0, 0.5]}\n"
      << "goal: {position: [1.5, -0.5]}\n"
      << "obstacles: [{name: post, shape: sphere, radius: 0.1, position: [0, 0.8, 0]}]\n";
  for (const std::string& command :
       {"validate " + config, "solve " + config + " --out " + TempPath("out")}) {
    const CliRun run = Manipopt(command);
    ExpectUsageError(run, "package://mixed/meshes/fore.stl");
    EXPECT_THAT(run.err, HasSubstr("package 'mixed' was not found"));
  }
  const CliRun ignored = Manipopt("validate " + config + " --set 'collision.ignore_links=[fore]'");
  EXPECT_EQ(ignored.exit_code, 0) << ignored.err;
  // inspect --collision reads the meshes too: the same error, one line, exit 2.
  ExpectUsageError(Manipopt("inspect --robot " + urdf + " --q 0,0 --collision"),
                   "package://mixed/meshes/fore.stl");
  // Kinematics alone do not need the meshes.
  EXPECT_EQ(Manipopt("inspect --robot " + urdf + " --q 0,0").exit_code, 0);
}

TEST(SafetyCliTest, TheVerdictIsTheSameAtEveryOutputStep) {
  std::vector<int> codes;
  std::vector<std::string> verdicts;
  for (const char* dt : {"0.01", "4"}) {
    const CliRun run = Manipopt("solve " + kFig3 + " --out " + TempPath("out") +
                                " --set limits.velocity=false --set trajectory.duration=1"
                                " --set output.dt=" +
                                dt);
    codes.push_back(run.exit_code);
    verdicts.push_back(run.out.substr(run.out.find("NOT MET")).substr(0, 60));
  }
  EXPECT_EQ(codes[0], 1);
  EXPECT_EQ(codes[0], codes[1]);
  EXPECT_EQ(verdicts[0], verdicts[1]);
}

TEST(SafetyCliTest, AnUnconvergedSolveExitsOneWithItsOwnStatus) {
  const CliRun run = Manipopt("solve " + kFig3 + " --out " + TempPath("out") +
                              " --set solver.max_iterations=3 --json");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.out, HasSubstr("\"status\":\"not_converged\""));
  EXPECT_EQ(run.err, "");
}

TEST(SafetyCliTest, HostileQFilesAndListsAreRefused) {
  for (const char* path : {"/dev/zero", "/dev/null"}) {
    ExpectUsageError(Manipopt("inspect --robot " + kUr10 + " --q-file " + path), path);
  }
  const std::string fifo = TempPath("fifo");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectUsageError(Manipopt("inspect --robot " + kUr10 + " --q-file " + fifo), fifo);
  ::unlink(fifo.c_str());
  ExpectUsageError(Manipopt("inspect --robot " + kUr10 + " --q \"1,,2,3,4,5,6\""),
                   "--q: a value is missing");
  ExpectUsageError(Manipopt("inspect --robot " + kUr10 + " --q \"1,2,3,4,5,6,\""),
                   "--q: a value is missing");
  const std::string bom = TempPath("bom.txt");
  std::ofstream(bom) << "\xEF\xBB\xBF"
                     << "0.3 -1.2 0.5 -1.9 -1.57 0.4\n";
  const CliRun ok = Manipopt("inspect --robot " + kUr10 + " --q-file " + bom + " --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("\"q\":[0.3,"));
  const std::string utf16 = TempPath("utf16.txt");
  std::ofstream(utf16) << "\xFF\xFE"
                       << "0";
  ExpectUsageError(Manipopt("inspect --robot " + kUr10 + " --q-file " + utf16), "UTF-16");
}

TEST(SafetyCliTest, AnAbsurdUrdfOriginIsRefusedWithTheElement) {
  const std::string urdf = TempPath("far.urdf");
  std::ofstream(urdf) << "<robot name='far'><link name='a'/><link name='b'/>\n"
                      << "<joint name='j' type='revolute'><parent link='a'/><child link='b'/>"
                         "<origin xyz='1e300 0 0'/><axis xyz='0 0 1'/>"
                         "<limit lower='-1' upper='1' velocity='1' effort='1'/></joint></robot>\n";
  ExpectUsageError(Manipopt("inspect --robot " + urdf + " --q 0"), urdf + ":2: j: joint origin");
}

}  // namespace
}  // namespace manipopt
