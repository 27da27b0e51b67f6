// package://, file:// and relative URIs resolved the ROS way.
#include <manipopt/kinematics/resource_locator.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Sets an environment variable for the test's scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

class ResourceLocatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::ScratchPath("tree");
    fs::remove_all(root_);
    // A workspace with the package two levels down (with package.xml), an install prefix, and
    // a bare package folder without package.xml.
    Touch(root_ / "ws/src/vendor/arm_description/package.xml");
    Touch(root_ / "ws/src/vendor/arm_description/meshes/link.stl");
    Touch(root_ / "install/share/ament_arm/meshes/link.stl");
    Touch(root_ / "bare/plain_arm/meshes/link.stl");
    Touch(root_ / "urdf_dir/meshes/relative.stl");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void Touch(const fs::path& path) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "x";
  }
  std::string Resolve(const std::string& uri, const PackageSearch& search = {}) {
    why_.clear();
    return ResolveUri(uri, (root_ / "urdf_dir").string(), search, &why_);
  }
  fs::path root_;
  std::string why_;
};

TEST_F(ResourceLocatorTest, RosPackagePathFoldersHoldOrArePackages) {
  const ScopedEnv ros("ROS_PACKAGE_PATH", (root_ / "nowhere").string() + ":" +
                                              (root_ / "ws/src").string() + ":" +
                                              (root_ / "bare/plain_arm").string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", "");
  EXPECT_EQ(Resolve("package://arm_description/meshes/link.stl"),
            (root_ / "ws/src/vendor/arm_description/meshes/link.stl").string());
  // A folder that is the package itself, without package.xml.
  EXPECT_EQ(Resolve("package://plain_arm/meshes/link.stl"),
            (root_ / "bare/plain_arm/meshes/link.stl").string());
}

TEST_F(ResourceLocatorTest, AmentPrefixPathShareAndConfiguredFolders) {
  const ScopedEnv ros("ROS_PACKAGE_PATH", "");
  const ScopedEnv ament("AMENT_PREFIX_PATH", (root_ / "install").string());
  EXPECT_EQ(Resolve("package://ament_arm/meshes/link.stl"),
            (root_ / "install/share/ament_arm/meshes/link.stl").string());
  PackageSearch search;
  search.package_paths = {(root_ / "bare").string()};
  EXPECT_EQ(Resolve("package://plain_arm/meshes/link.stl", search),
            (root_ / "bare/plain_arm/meshes/link.stl").string());
}

TEST_F(ResourceLocatorTest, FileAndRelativePaths) {
  const std::string file = (root_ / "urdf_dir/meshes/relative.stl").string();
  EXPECT_EQ(Resolve("meshes/relative.stl"), file);
  EXPECT_EQ(Resolve("file://" + file), file);
  EXPECT_EQ(Resolve(file), file);
}

TEST_F(ResourceLocatorTest, WhatIsMissingSaysWhereItLooked) {
  const ScopedEnv ros("ROS_PACKAGE_PATH", (root_ / "ws/src").string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", (root_ / "install").string());
  EXPECT_EQ(Resolve("package://no_such_description/meshes/link.stl"), "");
  EXPECT_THAT(why_, HasSubstr("package 'no_such_description' was not found"));
  EXPECT_THAT(why_, HasSubstr((root_ / "ws/src").string()));
  EXPECT_THAT(why_, HasSubstr((root_ / "install/share").string()));
  EXPECT_EQ(Resolve("package://arm_description/meshes/missing.stl"), "");
  EXPECT_THAT(why_, HasSubstr("has no file 'meshes/missing.stl'"));
  EXPECT_EQ(Resolve("package://"), "");
  EXPECT_EQ(Resolve("http://example.org/link.stl"), "");
  EXPECT_THAT(why_, HasSubstr("unsupported URI scheme"));
  EXPECT_EQ(Resolve("meshes/none.stl"), "");
  EXPECT_THAT(why_, HasSubstr("no file"));
}

}  // namespace
}  // namespace manipopt
