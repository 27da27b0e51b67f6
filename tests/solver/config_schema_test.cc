// The config schema: the docs' key table is the generated one, and the loader's allowed keys
// come from it.
#include <manipopt/solver/spec/config_schema.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

TEST(ConfigSchemaTest, DocsTableIsGenerated) {
  std::ifstream in(std::string(MANIPOPT_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "cannot read docs/config.md";
  std::string line, table;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "| key | default | meaning |") inside = true;
    if (inside && line.rfind("|", 0) != 0) break;
    if (inside) table += line + "\n";
  }
  EXPECT_EQ(table, ConfigKeyTable())
      << "docs/config.md's key table is not the schema's: run bash scripts/update_config_docs.sh";
}

TEST(ConfigSchemaTest, SectionsListTheirKeys) {
  EXPECT_THAT(AllowedKeys("robot"),
              ElementsAre("urdf", "base", "tip", "package_paths", "srdf", "group", "fixed_joints"));
  EXPECT_THAT(AllowedKeys("initialization.planner"),
              ElementsAre("seed", "max_iterations", "clearance", "resolution"));
  EXPECT_EQ(AllowedKeys("").size(), 19u);
  // goal takes start's keys (goal.*) and its own.
  std::vector<std::string> goal = AllowedKeys("goal");
  for (const std::string& key : AllowedKeys("start")) {
    EXPECT_NE(std::find(goal.begin(), goal.end(), key), goal.end()) << key;
  }
  EXPECT_NE(std::find(goal.begin(), goal.end(), "end_effector"), goal.end());
  EXPECT_TRUE(AllowedKeys("no_such_section").empty());
  for (const ConfigKey& key : ConfigSchema()) {
    EXPECT_FALSE(key.doc.empty() && key.kind == ConfigKey::Kind::kKey) << key.path;
  }
}

TEST(ConfigSchemaTest, TheLoaderRefusesKeysTheSchemaLacks) {
  const std::string robot = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/ur10.urdf";
  const std::string base = "robot: {urdf: " + robot +
                           "}\nstart: {position: [0, -1, 1, -1, 1, 0]}\n"
                           "goal: {position: [1, -1, 1, -1, 1, 0]}\n";
  for (const std::string extra :
       {"obstacles: [{shape: sphere, radius: 0.1, position: [3, 0, 0], colour: red}]\n",
        "collision: {bodies: [{link: wrist_3_link, shape: sphere, radius: 0.05, mass: 1}]}\n",
        "initialization: {method: straight_line, speed: 2}\n"}) {
    try {
      LoadProblemFromString(base + extra, "test.yaml", "");
      ADD_FAILURE() << extra;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("unknown key (allowed here: ")) << e.what();
    }
  }
  // A key the schema has is accepted where it lives.
  EXPECT_NO_THROW(LoadProblemFromString(
      base + "obstacles: [{shape: box, size: [0.1, 0.1, 0.1], position: [3, 0, 0], "
             "quaternion: [0, 0, 0, 1]}]\n",
      "test.yaml", ""));
}

}  // namespace
}  // namespace manipopt
