// Shared helpers for the test suite: bundled robot paths and seeded random configurations.
#pragma once

#include <cctype>
#include <memory>
#include <random>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt::test {

/// A path in the test temp folder that no other test uses: ctest runs the tests of one executable
/// in parallel. (The folder is per build tree: tests/CMakeLists.txt sets TEST_TMPDIR.)
inline std::string ScratchPath(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : test) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
  }
  return ::testing::TempDir() + "/manipopt_" + test + "_" + name;
}

inline std::string RobotPath(const std::string& stem) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/" + stem + ".urdf";
}

/// A three-joint chain with a prismatic joint in the middle, to exercise those branches.
inline RobotModel PrismaticArm() {
  return RobotModel::FromUrdfString(R"(<robot name="rpr">
  <link name="l0"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tip"/>
  <joint name="r1" type="revolute"><parent link="l0"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0.2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="p2" type="prismatic"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.1 0 0" rpy="0 0.4 0"/><axis xyz="1 0.5 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="r3" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.2 0" rpy="0 0 0.3"/><axis xyz="0 1 1"/></joint>
  <joint name="t" type="fixed"><parent link="l3"/><child link="tip"/>
    <origin xyz="0.25 0 0.1"/></joint>
</robot>)");
}

/// A bundled robot by file stem, or "prismatic" for PrismaticArm().
inline RobotModel LoadRobot(const std::string& stem, const std::string& tip = "") {
  if (stem == "prismatic") return PrismaticArm();
  return RobotModel::FromUrdfFile(RobotPath(stem), "", tip);
}

/// The URDF geometry of LoadRobot(stem) (meshes loaded and fitted); none for "prismatic".
inline RobotGeometry LoadGeometry(const RobotModel& robot, const std::string& stem) {
  if (stem == "prismatic") return RobotGeometry::None(robot);
  return RobotGeometry::FromUrdfFile(robot, RobotPath(stem));
}

/// Uniform within the limits (±π for unlimited joints), from a generator the caller seeds.
inline Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937* rng) {
  Eigen::VectorXd q(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) {
    const Joint& joint = model.joints()[j];
    const double lo = joint.sampling_lower();
    const double hi = joint.sampling_upper();
    q[j] = UniformReal(lo, hi)(*rng);
  }
  return q;
}

/// The robot's URDF bodies and one sphere (radius 0.3 m) at (0.5, 0.3, 0.4) in the base frame:
/// near the UR10's forearm in ordinary configurations, so that obstacle hinges act.
inline std::shared_ptr<const CollisionScene> BallScene(const RobotModel& robot,
                                                       const RobotGeometry& geometry) {
  auto scene = std::make_shared<CollisionScene>();
  scene->bodies = BodiesFromUrdf(robot, geometry);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() << 0.5, 0.3, 0.4;
  scene->obstacles.emplace_back("ball", Shape::Sphere(0.3), at);
  return scene;
}

}  // namespace manipopt::test
