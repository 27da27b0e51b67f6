// RobotModel: the bundled robots load as documented, and every URDF error path gives a clear
// manipopt::Error (never a crash).
#include <manipopt/kinematics/robot_model.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include "test_support.h"

namespace manipopt {
namespace {

using test::LoadRobot;
using ::testing::HasSubstr;

TEST(RobotModelTest, BundledRobotsHaveDocumentedChains) {
  const RobotModel ur10 = LoadRobot("ur10");
  EXPECT_EQ(ur10.num_joints(), 6);
  EXPECT_EQ(ur10.base_link(), "base_link");
  EXPECT_EQ(ur10.tip_link(), "tool0");
  EXPECT_EQ(ur10.joint_names().front(), "shoulder_pan_joint");
  EXPECT_NEAR(ur10.joints()[2].max_velocity, M_PI, 1e-12);
  EXPECT_NEAR(ur10.joints()[0].upper, 2 * M_PI, 1e-12);

  const RobotModel panda = LoadRobot("panda");
  EXPECT_EQ(panda.num_joints(), 7);
  EXPECT_EQ(panda.base_link(), "panda_link0");
  EXPECT_EQ(panda.tip_link(), "panda_link8");  // the flange, not the hand TCP beside it
  EXPECT_DOUBLE_EQ(panda.joints()[3].upper, -0.0698);
  EXPECT_DOUBLE_EQ(panda.joints()[5].lower, -0.0175);
  EXPECT_DOUBLE_EQ(panda.joints()[6].max_velocity, 2.61);
  EXPECT_EQ(LoadRobot("panda", "panda_hand_tcp").tip_link(), "panda_hand_tcp");

  const RobotModel iiwa = LoadRobot("iiwa14");
  EXPECT_EQ(iiwa.num_joints(), 7);
  EXPECT_EQ(iiwa.tip_link(), "iiwa_link_ee");
  EXPECT_NEAR(iiwa.joints()[6].upper, 175 * M_PI / 180, 1e-12);

  const RobotModel planar = LoadRobot("planar3");
  EXPECT_EQ(planar.num_joints(), 3);
  EXPECT_EQ(planar.tip_link(), "tip");
}

TEST(RobotModelTest, FixedJointsFoldIntoLinksOnTheChain) {
  const RobotModel ur10 = LoadRobot("ur10");
  // base_link, base_link_inertia, six moving links, flange, tool0.
  ASSERT_EQ(ur10.links().size(), 10u);
  EXPECT_EQ(ur10.links()[1].name, "base_link_inertia");
  EXPECT_EQ(ur10.links()[1].joint, -1);
  EXPECT_EQ(ur10.LinkIndex("wrist_3_link"), 7);
  EXPECT_EQ(ur10.links()[7].joint, 5);
  EXPECT_EQ(ur10.LinkIndex("tool0"), 9);
  EXPECT_EQ(ur10.LinkIndex("no_such_link"), -1);
  // The π yaw of base_link_inertia is folded into the first joint's origin.
  EXPECT_NEAR(ur10.joints()[0].origin.linear()(0, 0), -1.0, 1e-12);
  EXPECT_NEAR(ur10.joints()[0].origin.translation().z(), 0.1273, 1e-12);
}

TEST(RobotModelTest, BaseAndTipCanBeChosen) {
  const RobotModel sub =
      RobotModel::FromUrdfFile(test::RobotPath("ur10"), "upper_arm_link", "wrist_2_link");
  EXPECT_EQ(sub.num_joints(), 3);  // elbow, wrist 1, wrist 2
  EXPECT_EQ(sub.joint_names().front(), "elbow_joint");
}

// The manufacturer's layout of a hand on a flange: the hand fixed to the flange link, a TCP
// frame, and two prismatic fingers coupled through <mimic>.
std::string ArmWithGripper() {
  return R"(<?xml version="1.0"?>
<robot name="g">
  <link name="base"/>
  <link name="arm"/>
  <link name="flange"/>
  <link name="hand"><collision><geometry><sphere radius="0.04"/></geometry></collision></link>
  <link name="tcp"/>
  <link name="left"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <link name="right"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="flange_joint" type="fixed"><parent link="arm"/><child link="flange"/>
    <origin xyz="0.5 0 0"/></joint>
  <joint name="hand_joint" type="fixed"><parent link="flange"/><child link="hand"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.5"/></joint>
  <joint name="tcp_joint" type="fixed"><parent link="hand"/><child link="tcp"/>
    <origin xyz="0 0 0.1"/></joint>
  <joint name="finger1" type="prismatic"><parent link="hand"/><child link="left"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/></joint>
  <joint name="finger2" type="prismatic"><parent link="hand"/><child link="right"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.2" effort="20"/><mimic joint="finger1"/></joint>
</robot>
)";
}

TEST(RobotModelTest, FingersCoupledByMimicDoNotMakeTheTipAmbiguous) {
  const RobotModel model = RobotModel::FromUrdfString(ArmWithGripper());
  EXPECT_EQ(model.tip_link(), "tcp");
  EXPECT_EQ(model.tip_index(), model.LinkIndex("tcp"));
  EXPECT_TRUE(model.links()[model.LinkIndex("hand")].on_chain);
  EXPECT_FALSE(model.links()[model.LinkIndex("left")].on_chain);
}

TEST(RobotModelTest, LinksOffTheChainMoveWithTheLinkTheyHangFrom) {
  // With the flange as the tip, the hand, its TCP and both fingers hang beyond it.
  const RobotModel model = RobotModel::FromUrdfString(ArmWithGripper(), "", "flange");
  ASSERT_EQ(model.tip_link(), "flange");
  ASSERT_EQ(model.links().size(), 7u);
  for (const char* name : {"hand", "tcp", "left", "right"}) {
    const int l = model.LinkIndex(name);
    ASSERT_GE(l, 0) << name;
    EXPECT_FALSE(model.links()[l].on_chain) << name;
    EXPECT_EQ(model.links()[l].joint, 0) << name;
  }
  const RobotGeometry geometry = RobotGeometry::FromUrdfString(model, ArmWithGripper());
  EXPECT_EQ(geometry.links[model.LinkIndex("hand")].collisions.size(), 1u);
  EXPECT_EQ(geometry.links[model.LinkIndex("left")].collisions.size(), 1u);
  const Eigen::Isometry3d& tcp = model.links()[model.LinkIndex("tcp")].offset;
  EXPECT_NEAR((tcp.translation() - Eigen::Vector3d(0.5, 0, 0.2)).norm(), 0.0, 1e-12);

  // Both fingers are held, at their zero by default.
  ASSERT_EQ(model.held_joints().size(), 2u);
  EXPECT_EQ(model.held_joints()[0].name, "finger1");
  EXPECT_EQ(model.held_joints()[0].position, 0.0);
  EXPECT_FALSE(model.held_joints()[0].given);
  const Eigen::Vector3d left_closed = model.links()[model.LinkIndex("left")].offset.translation();
  EXPECT_NEAR((left_closed - Eigen::Vector3d(0.5, 0, 0.15)).norm(), 0.0, 1e-12);

  // Held open at 3 cm: the left finger moves along the hand's y (turned by 0.5 rad), the
  // mimicking right one the other way.
  const RobotModel held =
      RobotModel::FromUrdfString(ArmWithGripper(), "", "flange", "g", {{"finger1", 0.03}});
  const Eigen::Vector3d y(-std::sin(0.5), std::cos(0.5), 0.0);
  EXPECT_NEAR(
      (held.links()[held.LinkIndex("left")].offset.translation() - left_closed - 0.03 * y).norm(),
      0.0, 1e-12);
  EXPECT_NEAR(
      (held.links()[held.LinkIndex("right")].offset.translation() - left_closed + 0.03 * y).norm(),
      0.0, 1e-12);
  EXPECT_TRUE(held.held_joints()[0].given);
  EXPECT_DOUBLE_EQ(held.held_joints()[1].position, 0.03);
}

TEST(RobotModelErrorTest, HeldPositionsNameAMovableJointOffTheChainWithinItsLimits) {
  for (const auto& [joint, position, fragment] :
       std::vector<std::tuple<std::string, double, std::string>>{
           {"shoulder", 0.0, "not a movable joint off the chain"},
           {"hand_joint", 0.0, "not a movable joint off the chain"},
           {"no_such_joint", 0.0, "not a movable joint off the chain"},
           {"finger2", 0.01, "mimics 'finger1'"},
           {"finger1", 0.05, "outside its limits"}}) {
    try {
      RobotModel::FromUrdfString(ArmWithGripper(), "", "", "g.urdf", {{joint, position}});
      ADD_FAILURE() << joint;
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr(fragment)) << joint;
      EXPECT_EQ(e.key(), "fixed_joints");
    }
  }
}

TEST(RobotModelTest, BundledPandaCarriesItsHandAndFingersBeyondTheFlange) {
  const RobotModel panda = LoadRobot("panda");
  const RobotGeometry geometry = test::LoadGeometry(panda, "panda");
  ASSERT_EQ(panda.tip_link(), "panda_link8");
  for (const char* name : {"panda_hand", "panda_leftfinger", "panda_rightfinger"}) {
    const int l = panda.LinkIndex(name);
    ASSERT_GE(l, 0) << name;
    EXPECT_EQ(panda.links()[l].joint, 6) << name;
    EXPECT_FALSE(geometry.links[l].collisions.empty()) << name;
  }
  // Held open: 8 cm between the finger joints' frames.
  const Eigen::Vector3d left =
      panda.links()[panda.LinkIndex("panda_leftfinger")].offset.translation();
  const Eigen::Vector3d right =
      panda.links()[panda.LinkIndex("panda_rightfinger")].offset.translation();
  EXPECT_NEAR((left - right).norm(), 0.08, 1e-12);
}

TEST(RobotModelTest, WithinLimits) {
  const RobotModel panda = LoadRobot("panda");
  Eigen::VectorXd q(7);
  q << 0, -0.3, 0, -2.2, 0, 2.0, M_PI / 4;
  EXPECT_TRUE(panda.WithinLimits(q));
  q[3] = 0.0;  // above joint 4's upper limit of -0.0698
  EXPECT_FALSE(panda.WithinLimits(q));
  EXPECT_FALSE(panda.WithinLimits(Eigen::VectorXd::Zero(6)));
}

// ---------------------------------------------------------------- error paths

std::string Robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + body + "</robot>\n";
}

std::string RevoluteJoint(const std::string& name, const std::string& parent,
                          const std::string& child, const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"revolute\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n    <axis xyz=\"0 0 1\"/>\n" +
         (extra.empty() ? "    <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>\n"
                        : extra) +
         "  </joint>\n";
}

const std::string kTwoLinks = "  <link name=\"a\"/>\n  <link name=\"b\"/>\n";

// Expects FromUrdfString to throw an Error whose message contains every fragment.
void ExpectUrdfError(const std::string& xml, const std::vector<std::string>& fragments,
                     const std::string& base = "", const std::string& tip = "") {
  try {
    RobotModel::FromUrdfString(xml, base, tip, "robot.urdf");
    FAIL() << "no error for:\n" << xml;
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.urdf"));
    for (const std::string& fragment : fragments) EXPECT_THAT(e.what(), HasSubstr(fragment));
  }
}

TEST(RobotModelErrorTest, MissingFile) {
  try {
    RobotModel::FromUrdfFile("/nonexistent/robot.urdf");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/robot.urdf"));
    EXPECT_THAT(e.what(), HasSubstr("cannot read"));
  }
}

TEST(RobotModelErrorTest, BrokenXml) {
  ExpectUrdfError("<robot name=\"r\"><link name=\"a\">", {"invalid URDF"});
  ExpectUrdfError("", {"invalid URDF"});
  ExpectUrdfError("not xml at all", {"invalid URDF"});
}

TEST(RobotModelErrorTest, UrdfdomReasonIsReported) {
  // A joint whose child link does not exist: urdfdom's own message is passed on.
  ExpectUrdfError(Robot("  <link name=\"a\"/>\n" + RevoluteJoint("j", "a", "missing")),
                  {"invalid URDF", "missing"});
}

TEST(RobotModelErrorTest, UnknownLinks) {
  const std::string xml = Robot(kTwoLinks + RevoluteJoint("j", "a", "b"));
  ExpectUrdfError(xml, {"base", "no link named 'nope'"}, "nope", "");
  ExpectUrdfError(xml, {"tip", "no link named 'nope'"}, "", "nope");
}

TEST(RobotModelErrorTest, TipNotBelowBase) {
  const std::string xml = Robot(kTwoLinks + RevoluteJoint("j", "a", "b"));
  ExpectUrdfError(xml, {"not below base"}, "b", "a");
}

TEST(RobotModelErrorTest, AmbiguousTip) {
  const std::string xml = Robot(kTwoLinks + "  <link name=\"c\"/>\n" +
                                RevoluteJoint("j1", "a", "b") + RevoluteJoint("j2", "a", "c"));
  ExpectUrdfError(xml, {"ambiguous", "b", "c"});
  EXPECT_EQ(RobotModel::FromUrdfString(xml, "", "c").num_joints(), 1);
}

TEST(RobotModelErrorTest, NoMovingJoint) {
  const std::string xml = Robot(kTwoLinks +
                                "  <joint name=\"f\" type=\"fixed\"><parent link=\"a\"/>"
                                "<child link=\"b\"/></joint>\n");
  ExpectUrdfError(xml, {"no moving joint"});
}

TEST(RobotModelErrorTest, UnsupportedJointsNameTheJointAndLine) {
  const std::string mimic =
      Robot(kTwoLinks +
            RevoluteJoint("j_mimic", "a", "b",
                          "    <limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>\n"
                          "    <mimic joint=\"j_mimic\"/>\n"));
  // The joint element starts on line 5 (after the XML header, robot and two links).
  ExpectUrdfError(mimic, {"robot.urdf:5", "j_mimic", "mimic"});
  const std::string floating = Robot(kTwoLinks +
                                     "  <joint name=\"free\" type=\"floating\"><parent link=\"a\"/>"
                                     "<child link=\"b\"/></joint>\n");
  ExpectUrdfError(floating, {"free", "floating"});
  const std::string planar = Robot(kTwoLinks +
                                   "  <joint name=\"flat\" type=\"planar\"><parent link=\"a\"/>"
                                   "<child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n");
  ExpectUrdfError(planar, {"flat", "planar"});
}

TEST(RobotModelErrorTest, BadLimitsAndAxes) {
  ExpectUrdfError(
      Robot(kTwoLinks +
            RevoluteJoint("j", "a", "b",
                          "    <limit lower=\"1\" upper=\"-1\" velocity=\"1\" effort=\"1\"/>\n")),
      {"j", "lower <= upper"});
  ExpectUrdfError(
      Robot(kTwoLinks +
            RevoluteJoint("j", "a", "b",
                          "    <limit lower=\"-1\" upper=\"1\" velocity=\"0\" effort=\"1\"/>\n")),
      {"j", "velocity"});
  const std::string zero_axis =
      Robot(kTwoLinks +
            "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
            "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" velocity=\"1\" "
            "effort=\"1\"/></joint>\n");
  ExpectUrdfError(zero_axis, {"j", "axis"});
  const std::string nan_origin =
      Robot(kTwoLinks +
            "  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
            "<origin xyz=\"nan 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
            "velocity=\"1\" effort=\"1\"/></joint>\n");
  try {
    RobotModel::FromUrdfString(nan_origin, "", "", "robot.urdf");
    FAIL() << "a NaN origin was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("robot.urdf"));
  }
}

TEST(RobotModelErrorTest, ContinuousJointsNeedNoLimits) {
  const std::string xml = Robot(kTwoLinks +
                                "  <joint name=\"spin\" type=\"continuous\"><parent link=\"a\"/>"
                                "<child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n");
  const RobotModel model = RobotModel::FromUrdfString(xml);
  EXPECT_FALSE(model.joints()[0].has_position_limits());
  EXPECT_TRUE(std::isinf(model.joints()[0].max_velocity));
  EXPECT_TRUE(model.WithinLimits(Eigen::VectorXd::Constant(1, 100.0)));
}

TEST(RobotModelErrorTest, CyclicTreesAreRejectedNotLoopedOn) {
  // urdfdom accepts a joint whose child is its own parent; walking such a tree never ends.
  // (Found by the URDF fuzzer: tests/fuzz/regressions/urdf/cyclic_tree_hang.urdf.)
  const std::string loop = Robot(kTwoLinks + RevoluteJoint("j1", "a", "b") +
                                 "  <joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/>"
                                 "<child link=\"b\"/></joint>\n");
  ExpectUrdfError(loop, {"cycle", "'b'"});
  ExpectUrdfError(loop, {"cycle"}, "", "b");
}

TEST(RobotModelErrorTest, TextThatIsNotUtf8IsRejectedBeforeParsing) {
  // TinyXML, under urdfdom, reads past the end of a text that ends inside a multi-byte
  // sequence (found by the URDF fuzzer: tests/fuzz/regressions/urdf/tinyxml_utf8_overread.urdf).
  const std::string good = Robot(kTwoLinks + RevoluteJoint("j1", "a", "b"));
  ExpectUrdfError(good + "\xF3\xF3", {"not UTF-8", "byte " + std::to_string(good.size())});
  ExpectUrdfError(good.substr(0, 10) + "\x80" + good.substr(10), {"not UTF-8", "byte 10", ":1"});
  ExpectUrdfError(good + std::string(1, '\0'), {"not UTF-8"});
  ExpectUrdfError("<robot name=\"\xC0\xAF\"/>", {"not UTF-8"});  // overlong
  // Well-formed multi-byte text (a comment in Greek and a name with an umlaut) loads.
  const RobotModel model = RobotModel::FromUrdfString(
      "<!-- σ_min -->" + Robot(kTwoLinks + RevoluteJoint("gelenk_ü", "a", "b")));
  EXPECT_EQ(model.joints()[0].name, "gelenk_ü");
}

TEST(RobotModelErrorTest, APercentSignUrdfdomWouldLogIsRejectedBeforeParsing) {
  // urdfdom passes messages built from attribute values to printf as the format: "%n" in an
  // rpy crashed it (found by the URDF fuzzer: tests/fuzz/regressions/urdf/
  // urdfdom_percent_in_logged_value.urdf).
  const std::string joint =
      "  <joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/>"
      "<child link=\"b\"/><origin rpy=\"0 %n%n 0\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"-1\" upper=\"1\" velocity=\"1\" effort=\"1\"/>"
      "</joint>\n";
  ExpectUrdfError(Robot(kTwoLinks + joint), {"'%' outside a comment or a mesh filename", ":"});
  ExpectUrdfError(Robot(kTwoLinks + RevoluteJoint("j%s", "a", "b")), {"'%'"});
  ExpectUrdfError(Robot(kTwoLinks + RevoluteJoint("j1", "a", "b")) + "100%", {"'%'"});
  // In a comment, and in a mesh filename (a URL escape), it loads.
  const std::string mesh =
      "  <link name=\"c\"><visual><geometry><mesh filename="
      "\"package://arm/meshes/upper%20arm.stl\"/></geometry></visual></link>\n";
  const RobotModel model = RobotModel::FromUrdfString(
      "<!-- 100 % -->" +
      Robot(kTwoLinks + mesh + RevoluteJoint("j1", "a", "b") + RevoluteJoint("j2", "b", "c")));
  EXPECT_EQ(model.num_joints(), 2);
}

TEST(RobotModelErrorTest, TooManyJoints) {
  std::string body = "  <link name=\"l0\"/>\n";
  for (int i = 1; i <= kMaxJoints + 1; ++i) {
    body += "  <link name=\"l" + std::to_string(i) + "\"/>\n" +
            RevoluteJoint("j" + std::to_string(i), "l" + std::to_string(i - 1),
                          "l" + std::to_string(i));
  }
  ExpectUrdfError(Robot(body), {"more than"});
}

}  // namespace
}  // namespace manipopt
