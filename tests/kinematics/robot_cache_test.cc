// The robot caches: the same URDF and chain share one model, and the same model and geometry
// options one geometry; anything else loads anew.
#include <manipopt/kinematics/robot_cache.h>

#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>

#include "test_support.h"

namespace manipopt {
namespace {

TEST(RobotCacheTest, TheSameRobotIsLoadedOnceAndShared) {
  const std::string urdf = test::RobotPath("ur10");
  const long before = RobotLoadCount();
  const auto first = LoadSharedRobot(urdf, "", "");
  const auto again = LoadSharedRobot(urdf, "", "");
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(RobotLoadCount(), before + 1);
  // Another tip is another model.
  const auto shorter = LoadSharedRobot(urdf, "", "wrist_2_link");
  EXPECT_NE(shorter.get(), first.get());
  EXPECT_EQ(shorter->num_joints(), first->num_joints() - 1);
  EXPECT_EQ(RobotLoadCount(), before + 2);
}

TEST(RobotCacheTest, OtherGeometryOptionsRefitTheMeshesAndKeepTheModel) {
  // The example arm's links are meshes, fitted with bodies as they load.
  const std::string urdf = std::string(MANIPOPT_SOURCE_DIR) +
                           "/configs/robots/example_arm_description/urdf/example_arm.urdf";
  const auto model = LoadSharedRobot(urdf, "", "");
  const long models = RobotLoadCount();
  const long geometries = GeometryLoadCount();
  GeometryOptions options;
  options.packages.package_paths = {std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots"};
  const auto first = LoadSharedGeometry(urdf, *model, options);
  EXPECT_EQ(LoadSharedGeometry(urdf, *model, options).get(), first.get());
  GeometryOptions padded = options;
  padded.fit.padding = 0.01;
  const auto refitted = LoadSharedGeometry(urdf, *model, padded);
  EXPECT_NE(refitted.get(), first.get());
  EXPECT_EQ(GeometryLoadCount(), geometries + 2);
  EXPECT_EQ(LoadSharedRobot(urdf, "", "").get(), model.get());
  EXPECT_EQ(RobotLoadCount(), models);
  // The padding is in the fitted bodies: each radius is 1 cm larger.
  int fitted = 0;
  for (size_t l = 0; l < first->links.size(); ++l) {
    const std::vector<CollisionPrimitive>& a = first->links[l].collisions;
    const std::vector<CollisionPrimitive>& b = refitted->links[l].collisions;
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      if (!a[k].fitted) continue;
      ++fitted;
      EXPECT_NEAR(b[k].shape.radius - a[k].shape.radius, 0.01, 1e-12);
    }
  }
  EXPECT_GT(fitted, 0);
}

TEST(RobotCacheTest, ModelsHeldOtherwiseGetTheirOwnGeometry) {
  // A finger held open and closed: the same links, but the self-collision pairs sampled with the
  // geometry differ, so the geometries are not shared.
  const std::string urdf = test::ScratchPath("gripper.urdf");
  std::ofstream(urdf) << R"(<robot name="g">
  <link name="base"/><link name="arm"><collision><geometry><sphere radius="0.05"/></geometry>
  </collision></link><link name="finger"><collision><geometry><sphere radius="0.02"/></geometry>
  </collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <joint name="grip" type="prismatic"><parent link="arm"/><child link="finger"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" velocity="1"
    effort="1"/></joint>
</robot>)";
  const auto closed = LoadSharedRobot(urdf, "", "arm", {{"grip", 0.0}});
  const auto open = LoadSharedRobot(urdf, "", "arm", {{"grip", 0.04}});
  ASSERT_NE(closed.get(), open.get());
  EXPECT_NE(LoadSharedGeometry(urdf, *closed, GeometryOptions{}).get(),
            LoadSharedGeometry(urdf, *open, GeometryOptions{}).get());
  EXPECT_EQ(LoadSharedGeometry(urdf, *open, GeometryOptions{}).get(),
            LoadSharedGeometry(urdf, *open, GeometryOptions{}).get());
}

TEST(RobotCacheTest, AnEditedUrdfIsReadAfreshAndErrorsAreNotKept) {
  const std::string path = test::ScratchPath("arm.urdf");
  const std::string source = test::RobotPath("ur10");
  std::ifstream in(source);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path) << text;
  const auto first = LoadSharedRobot(path, "", "");
  // The same file with one joint's speed limit changed.
  std::string edited = text;
  const size_t at = edited.find("velocity=\"");
  ASSERT_NE(at, std::string::npos);
  edited.insert(at + 10, "1");
  std::ofstream(path) << edited;
  const auto second = LoadSharedRobot(path, "", "");
  EXPECT_NE(first.get(), second.get());
  std::ofstream(path) << "<robot name='broken'>";
  EXPECT_THROW(LoadSharedRobot(path, "", ""), Error);
  EXPECT_THROW(LoadSharedRobot(path, "", ""), Error);
}

}  // namespace
}  // namespace manipopt
