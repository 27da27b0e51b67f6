// SRDF reading: groups, named states and disabled pairs, a group's serial chain, and every
// malformed or unknown reference refused with the SRDF's line.
#include <manipopt/kinematics/srdf.h>

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>

#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;

// The bundled UR10's chain as a MoveIt config would describe it.
const char* const kUr10Srdf = R"(<?xml version="1.0"?>
<robot name="ur10">
  <group name="manipulator">
    <chain base_link="base_link" tip_link="tool0"/>
  </group>
  <group name="by_joints">
    <joint name="wrist_1_joint"/>
    <joint name="shoulder_pan_joint"/>
    <joint name="elbow_joint"/>
    <joint name="shoulder_lift_joint"/>
  </group>
  <group name="by_links">
    <link name="wrist_2_link"/>
    <link name="wrist_3_link"/>
  </group>
  <group name="nested">
    <group name="by_links"/>
  </group>
  <group name="branching">
    <joint name="shoulder_pan_joint"/>
    <joint name="wrist_2_joint"/>
  </group>
  <group_state name="home" group="manipulator">
    <joint name="shoulder_pan_joint" value="0.1"/>
    <joint name="shoulder_lift_joint" value="-1.5"/>
    <joint name="elbow_joint" value="1.2"/>
    <joint name="wrist_1_joint" value="-1.3"/>
    <joint name="wrist_2_joint" value="-1.57"/>
    <joint name="wrist_3_joint" value="0"/>
  </group_state>
  <virtual_joint name="fixed_base" type="fixed" parent_frame="world" child_link="base_link"/>
  <disable_collisions link1="base_link" link2="shoulder_link" reason="Adjacent"/>
  <disable_collisions link1="upper_arm_link" link2="wrist_1_link" reason="Never"/>
</robot>
)";

TEST(SrdfTest, GroupsStatesAndDisabledPairsAreRead) {
  const Srdf srdf = Srdf::FromString(kUr10Srdf, "ur10.srdf");
  EXPECT_EQ(srdf.robot, "ur10");
  ASSERT_EQ(srdf.groups.size(), 5u);
  ASSERT_NE(srdf.Group("manipulator"), nullptr);
  EXPECT_EQ(srdf.Group("manipulator")->line, 3);
  EXPECT_EQ(srdf.Group("by_joints")->joints.size(), 4u);
  const SrdfState* home = srdf.State("manipulator", "home");
  ASSERT_NE(home, nullptr);
  ASSERT_EQ(home->values.size(), 6u);
  EXPECT_EQ(home->values[1].first, "shoulder_lift_joint");
  EXPECT_DOUBLE_EQ(home->values[1].second, -1.5);
  EXPECT_EQ(srdf.State("by_joints", "home"), nullptr);
  ASSERT_EQ(srdf.disabled.size(), 2u);
  EXPECT_TRUE(srdf.Disabled("shoulder_link", "base_link"));
  EXPECT_FALSE(srdf.Disabled("shoulder_link", "forearm_link"));
}

TEST(SrdfTest, AGroupIsOneSerialChainOfTheUrdf) {
  const Srdf srdf = Srdf::FromString(kUr10Srdf, "ur10.srdf");
  const std::string urdf_path = test::RobotPath("ur10");
  const std::string urdf = ReadTextFile(urdf_path, "URDF");
  using Chain = std::pair<std::string, std::string>;
  EXPECT_EQ(GroupChain(srdf, "manipulator", urdf, urdf_path), Chain("base_link", "tool0"));
  // Joints in any order, ordered parent to child; links by their parent joints; subgroups.
  EXPECT_EQ(GroupChain(srdf, "by_joints", urdf, urdf_path),
            Chain("base_link_inertia", "wrist_1_link"));
  EXPECT_EQ(GroupChain(srdf, "by_links", urdf, urdf_path), Chain("wrist_1_link", "wrist_3_link"));
  EXPECT_EQ(GroupChain(srdf, "nested", urdf, urdf_path), Chain("wrist_1_link", "wrist_3_link"));
  try {
    GroupChain(srdf, "branching", urdf, urdf_path);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("group 'branching' is not one serial chain"));
    EXPECT_EQ(e.file(), "ur10.srdf");
    EXPECT_EQ(e.line(), 19);
  }
  try {
    GroupChain(srdf, "arm", urdf, urdf_path);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("no group 'arm' (groups: manipulator, by_joints"));
  }
}

TEST(SrdfTest, MalformedOrUnknownReferencesNameTheLine) {
  struct Case {
    std::string xml, fragment;
    int line;
  };
  for (const Case& c :
       std::vector<Case>{{"<robot name='r'>\n<group name='a'>\n</robot>", "invalid SRDF", 2},
                         // (tinyxml2 names the element left open)
                         {"<robot>\n<group>\n<chain base_link='a' tip_link='b'/></group></robot>",
                          "<group> needs a name attribute", 2},
                         {"<robot>\n<group name='a'><chain base_link='x'/></group></robot>",
                          "<chain> needs a tip_link attribute", 2},
                         {"<robot>\n<group name='a'/>\n<group_state name='s' group='a'>\n"
                          "<joint name='j' value='1.5rad'/></group_state></robot>",
                          "value '1.5rad' is not a number", 4},
                         {"<robot>\n<group name='a'/>\n<group_state name='s' group='b'/></robot>",
                          "<group_state> 's' is of no group 'b'", 3},
                         {"<robot>\n<group name='a'><group name='c'/></group></robot>",
                          "<group> 'a' names no group 'c'", 2},
                         {"<robot>\n<group name='a'/>\n<group name='a'/></robot>",
                          "a second <group> named 'a'", 3},
                         {"<robot>\n<group name='a'>\n<passive_joint name='p'/></group></robot>",
                          "unknown element <passive_joint>", 3},
                         {"<not_a_robot/>", "<robot> root element", 0}}) {
    try {
      Srdf::FromString(c.xml, "bad.srdf");
      ADD_FAILURE() << c.xml;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(c.fragment)) << c.xml;
      EXPECT_EQ(e.file(), "bad.srdf");
      EXPECT_EQ(e.line(), c.line) << c.xml;
    }
  }
}

}  // namespace
}  // namespace manipopt
