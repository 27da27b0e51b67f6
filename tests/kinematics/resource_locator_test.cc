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
  static void Touch(const fs::path& path) { std::ofstream(Made(path)) << "x"; }
  // `path`, its folder made.
  static fs::path Made(const fs::path& path) {
    fs::create_directories(path.parent_path());
    return path;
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

// As rospack finds packages: by the <name> in package.xml, whatever the folder is called (the
// layout of moveit_resources, whose fanuc_description/ names itself
// moveit_resources_fanuc_description), never inside another package, never below an ignore
// marker, and by folder name only where there is no package.xml.
TEST_F(ResourceLocatorTest, PackagesAreFoundByTheNameTheirManifestGives) {
  const fs::path src = root_ / "checkout";
  std::ofstream(Made(src / "fanuc_description/package.xml"))
      << "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <!-- <name>not_this</name> -->\n"
         "  <name>\n    moveit_resources_fanuc_description\n  </name>\n  <version>1.0.0</version>\n"
         "</package>\n";
  Touch(src / "fanuc_description/meshes/visual/base_link.stl");
  // A package inside that package is not a package of the search folder.
  std::ofstream(Made(src / "fanuc_description/nested/package.xml"))
      << "<package><name>nested_pkg</name></package>";
  Touch(src / "fanuc_description/nested/mesh.stl");
  // Ignored trees.
  for (const char* marker : {"CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"}) {
    const fs::path tree = src / (std::string("ignored_") + marker);
    Touch(tree / marker);
    std::ofstream(Made(tree / "hidden_pkg/package.xml"))
        << "<package><name>hidden_" << marker << "</name></package>";
    Touch(tree / "hidden_pkg/mesh.stl");
  }
  const ScopedEnv ros("ROS_PACKAGE_PATH", src.string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", "");
  EXPECT_EQ(Resolve("package://moveit_resources_fanuc_description/meshes/visual/base_link.stl"),
            (src / "fanuc_description/meshes/visual/base_link.stl").string());
  EXPECT_EQ(Resolve("package://fanuc_description/meshes/visual/base_link.stl"), "") << why_;
  EXPECT_THAT(why_, HasSubstr("by package.xml <name>, else by folder name"));
  EXPECT_EQ(Resolve("package://not_this/meshes/visual/base_link.stl"), "");
  EXPECT_EQ(Resolve("package://nested_pkg/mesh.stl"), "");
  for (const char* marker : {"CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"}) {
    EXPECT_EQ(Resolve(std::string("package://hidden_") + marker + "/mesh.stl"), "") << marker;
  }
  // The search folder may itself be the package.
  const ScopedEnv one("ROS_PACKAGE_PATH", (src / "fanuc_description").string());
  EXPECT_EQ(Resolve("package://moveit_resources_fanuc_description/meshes/visual/base_link.stl"),
            (src / "fanuc_description/meshes/visual/base_link.stl").string());
}

TEST_F(ResourceLocatorTest, TheCrawlIsBoundedAndSaysWhereItStopped) {
  fs::path deep = root_ / "deep";
  for (int level = 0; level <= kPackageCrawlDepth; ++level) deep /= "d" + std::to_string(level);
  std::ofstream(Made(deep / "far_pkg/package.xml")) << "<package><name>far_pkg</name></package>";
  Touch(deep / "far_pkg/mesh.stl");
  const ScopedEnv ros("ROS_PACKAGE_PATH", (root_ / "deep").string());
  const ScopedEnv ament("AMENT_PREFIX_PATH", "");
  EXPECT_EQ(Resolve("package://far_pkg/mesh.stl"), "");
  EXPECT_THAT(why_, HasSubstr("levels down (kPackageCrawlDepth)"));
  // Found from a folder nearer to it.
  const ScopedEnv nearer("ROS_PACKAGE_PATH", (root_ / "deep/d0/d1").string());
  EXPECT_EQ(Resolve("package://far_pkg/mesh.stl"), (deep / "far_pkg/mesh.stl").string());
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
