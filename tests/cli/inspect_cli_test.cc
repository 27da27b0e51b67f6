// `manipopt inspect` run as a user would: exit codes, one-line errors, table and JSON output.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli/cli_support.h"
#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string Ur10() { return test::RobotPath("ur10"); }

TEST(InspectCliTest, TablePrintsConfigurationsSideBySide) {
  const std::string file = TempPath("two.txt");
  std::ofstream(file) << "# near-singular, then dexterous\n"
                         "0, -1.5707963, 0.001, -1.5707963, 0.001, 0\n\n"
                         "0.3 -1.2 1.6 -1.9 -1.5707963 0.4\n";
  const CliRun run = Manipopt("inspect --robot " + Ur10() + " --q-file " + file);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("base_link -> tool0, 6 joints"));
  EXPECT_THAT(run.out, HasSubstr("q1"));
  EXPECT_THAT(run.out, HasSubstr("q2"));
  EXPECT_THAT(run.out, HasSubstr("manipulability (all rows)"));
  EXPECT_THAT(run.out, HasSubstr("inverse condition"));
  EXPECT_THAT(run.out, HasSubstr("joint speed for 1 cm/s along x"));
  EXPECT_THAT(run.out, HasSubstr("0.302589"));  // m of the dexterous configuration
}

TEST(InspectCliTest, JsonHasOneObjectPerConfigurationWithAllKeys) {
  const std::string file = TempPath("three.txt");
  std::ofstream(file) << "0 0 0 0 0 0\n0.1,0.2,0.3,0.4,0.5,0.6\n7 0 0 0 0 0\n";
  const CliRun run = Manipopt("inspect --robot " + Ur10() + " --q-file " + file + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    ++count;
    for (const char* key :
         {"\"q\":", "\"within_limits\":", "\"tip_position\":", "\"tip_quaternion_xyzw\":",
          "\"manipulability\":{\"all\":", "\"translational\":", "\"rotational\":",
          "\"singular_values\":", "\"inverse_condition\":", "\"jacobian\":[[",
          "\"manipulability_gradient\":"}) {
      EXPECT_THAT(line, HasSubstr(key)) << "configuration " << count;
    }
    EXPECT_THAT(line, Not(HasSubstr("nan")));
    EXPECT_THAT(line, Not(HasSubstr("inf")));
  }
  EXPECT_EQ(count, 3);
  // Input order kept; the third lies outside the ±2π limit and is reported, not rejected.
  EXPECT_THAT(run.out, HasSubstr("\"q\":[0.1,0.2,0.3,0.4,0.5,0.6]"));
  EXPECT_THAT(run.out, HasSubstr("\"q\":[7,0,0,0,0,0],\"within_limits\":false"));
}

TEST(InspectCliTest, PandaReadyPoseWithTcp) {
  const CliRun run = Manipopt("inspect --robot " + test::RobotPath("panda") +
                              " --tip panda_hand_tcp --q 0,-0.3,0,-2.2,0,2.0,0.785398163 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("\"all\":0.08375"));
  EXPECT_THAT(run.out, HasSubstr("\"translational\":0.14384"));
}

TEST(InspectCliTest, BadInputIsOneLineAndExitCode2) {
  const std::string robot = " --robot " + Ur10();
  ExpectUsageError(Manipopt("inspect" + robot + " --q 1,2,3"), "expected 6 joint values, got 3");
  ExpectUsageError(Manipopt("inspect" + robot + " --q 1,2,x,4,5,6"), "'x' is not a number");
  ExpectUsageError(Manipopt("inspect" + robot + " --q 1,2,nan,4,5,6"), "not a finite number");
  ExpectUsageError(Manipopt("inspect" + robot + " --q 1,2,inf,4,5,6"), "not a finite number");
  ExpectUsageError(Manipopt("inspect" + robot + " --q 1,2,1e999,4,5,6"), "not a finite number");
  ExpectUsageError(Manipopt("inspect" + robot), "exactly one of --q and --q-file");
  ExpectUsageError(Manipopt("inspect --q 0,0,0,0,0,0"), "--robot");
  ExpectUsageError(Manipopt("inspect" + robot + " --q"), "--q: needs a value");
  ExpectUsageError(Manipopt("inspect" + robot + " --frobnicate 1"), "unknown option");
  ExpectUsageError(Manipopt("inspect" + robot + " --tip nowhere --q 0,0,0,0,0,0"),
                   "no link named 'nowhere'");
  ExpectUsageError(Manipopt("inspect" + robot + " --q-file /nonexistent/q.txt"),
                   "/nonexistent/q.txt");
  ExpectUsageError(Manipopt("inspect --robot /nonexistent.urdf --q 0"), "/nonexistent.urdf");
  ExpectUsageError(Manipopt("frobnicate"), "unknown command");

  const std::string broken = TempPath("broken.urdf");
  std::ofstream(broken) << "<robot name='x'><link name='a'>";
  ExpectUsageError(Manipopt("inspect --robot " + broken + " --q 0"), "invalid URDF");

  const std::string bad_line = TempPath("bad_line.txt");
  std::ofstream(bad_line) << "0 0 0 0 0 0\n\n0 0 0 0 0\n";
  ExpectUsageError(Manipopt("inspect" + robot + " --q-file " + bad_line),
                   bad_line + ":3: expected 6 joint values, got 5");
  const std::string empty = TempPath("empty.txt");
  std::ofstream(empty) << "# nothing\n\n";
  ExpectUsageError(Manipopt("inspect" + robot + " --q-file " + empty), "holds no configuration");
}

TEST(InspectCliTest, HelpExitsZero) {
  const CliRun run = Manipopt("inspect --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("usage: manipopt inspect"));
  EXPECT_EQ(Manipopt("--help").exit_code, 0);
  EXPECT_EQ(Manipopt("").exit_code, 2);
}

TEST(InspectCliTest, CollisionListsBodiesAndSignedDistancesToAConfigsObstacles) {
  const std::string scene =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig4_table_obstacle.yaml";
  // The forearm lies in the table top at pan 0 (its tube's capsule, r 0.0716 m, is 0.0966 m in).
  const std::string q = " --q 0,-0.3,1.2,-2.4,-1.5707963,0";
  const CliRun table =
      Manipopt("inspect --robot " + Ur10() + q + " --collision --obstacles " + scene);
  ASSERT_EQ(table.exit_code, 0) << table.err;
  // The 9 bodies planning checks and the 4 of the base (listed, not checked).
  EXPECT_THAT(table.out, HasSubstr("collision bodies (13)"));
  EXPECT_THAT(table.out, HasSubstr("capsule on forearm_link, r 0.0716 m"));
  EXPECT_THAT(table.out, HasSubstr("forearm_link/0 - table_top"));
  EXPECT_THAT(table.out, HasSubstr("-0.0966"));
  const CliRun json =
      Manipopt("inspect --robot " + Ur10() + q + " --collision --obstacles " + scene + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_THAT(json.out, HasSubstr("\"collision_bodies\":[{\"name\":\"base_link_inertia/0\""));
  EXPECT_THAT(
      json.out,
      HasSubstr("{\"body\":\"forearm_link/0\",\"obstacle\":\"table_top\",\"distance\":-0.0965999"));
  // The sampled self-collision pairs the Fig. 4 problem checks (it has obstacles), the folded
  // elbow's among them.
  EXPECT_THAT(json.out,
              HasSubstr("\"self_collision_pairs\":[[\"shoulder_link\",\"forearm_link\"]"));
  EXPECT_THAT(table.out, HasSubstr("self-collision pairs checked (10 link pairs):"));
  // Bodies alone, without a scene: the pairs the default would check among obstacles.
  const CliRun bodies = Manipopt("inspect --robot " + Ur10() + q + " --collision");
  ASSERT_EQ(bodies.exit_code, 0) << bodies.err;
  EXPECT_THAT(bodies.out, HasSubstr("sphere on wrist_3_link"));
  EXPECT_THAT(bodies.out, HasSubstr("(10 link pairs; among obstacles, by default)"));
  EXPECT_THAT(bodies.out, HasSubstr("  shoulder_link - forearm_link\n"));
  EXPECT_THAT(bodies.out, Not(HasSubstr("signed distance")));
  ExpectUsageError(Manipopt("inspect --robot " + Ur10() + q + " --obstacles " + scene),
                   "needs --collision");
  ExpectUsageError(
      Manipopt("inspect --robot " + Ur10() + q + " --collision --obstacles /nowhere.yaml"),
      "/nowhere.yaml");
}

}  // namespace
}  // namespace manipopt
