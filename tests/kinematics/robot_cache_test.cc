// The robot cache: the same URDF, chain and options share one model; anything else loads anew.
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
  const auto first = LoadSharedRobot(urdf, "", "", GeometryOptions{});
  const auto again = LoadSharedRobot(urdf, "", "", GeometryOptions{});
  EXPECT_EQ(first.get(), again.get());
  EXPECT_EQ(RobotLoadCount(), before + 1);
  // Another tip, or other geometry options, is another model.
  const auto shorter = LoadSharedRobot(urdf, "", "wrist_2_link", GeometryOptions{});
  EXPECT_NE(shorter.get(), first.get());
  EXPECT_EQ(shorter->num_joints(), first->num_joints() - 1);
  GeometryOptions padded;
  padded.fit.padding = 0.01;
  EXPECT_NE(LoadSharedRobot(urdf, "", "", padded).get(), first.get());
  EXPECT_EQ(RobotLoadCount(), before + 3);
}

TEST(RobotCacheTest, AnEditedUrdfIsReadAfreshAndErrorsAreNotKept) {
  const std::string path = test::ScratchPath("arm.urdf");
  const std::string source = test::RobotPath("ur10");
  std::ifstream in(source);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(path) << text;
  const auto first = LoadSharedRobot(path, "", "", GeometryOptions{});
  // The same file with one joint's speed limit changed.
  std::string edited = text;
  const size_t at = edited.find("velocity=\"");
  ASSERT_NE(at, std::string::npos);
  edited.insert(at + 10, "1");
  std::ofstream(path) << edited;
  const auto second = LoadSharedRobot(path, "", "", GeometryOptions{});
  EXPECT_NE(first.get(), second.get());
  std::ofstream(path) << "<robot name='broken'>";
  EXPECT_THROW(LoadSharedRobot(path, "", "", GeometryOptions{}), Error);
  EXPECT_THROW(LoadSharedRobot(path, "", "", GeometryOptions{}), Error);
}

}  // namespace
}  // namespace manipopt
