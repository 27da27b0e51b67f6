// Where a URDF's `package://`, `file://` and relative URIs point on this machine, found the way
// ROS finds them (docs/own_robot.md, "Package paths").
#pragma once

#include <string>
#include <vector>

namespace manipopt {

/// \brief The folders searched for `package://PKG/...`, in order: `package_paths` (the config's
/// robot.package_paths and the CLI's --package-path), then ROS_PACKAGE_PATH's folders, then
/// each AMENT_PREFIX_PATH prefix's share/. Each folder is crawled as rospack crawls it: a
/// folder with a package.xml is the package its `<name>` names (its folder name need not be
/// PKG) and is not descended into; folders holding CATKIN_IGNORE, COLCON_IGNORE or
/// AMENT_IGNORE are skipped; a folder without package.xml named PKG is the fallback.
struct PackageSearch {
  std::vector<std::string> package_paths;
  /// The search path with the environment's folders appended (read when this is called).
  std::vector<std::string> Folders() const;
};

/// The bounds of one search folder's crawl: how many levels below it, and how many folders in
/// all (a search folder such as / would otherwise be walked whole). An error for a package not
/// found says when a crawl stopped at one.
constexpr int kPackageCrawlDepth = 8;
constexpr int kPackageCrawlFolders = 20000;

/// \brief The file `uri` names: `package://PKG/rest` through `search`, `file:///abs` or
/// `file://rel`, an absolute path, or a path relative to `base_dir` (the URDF's folder).
/// Returns "" when it is not found, with `*why` saying what was looked for and where.
std::string ResolveUri(const std::string& uri, const std::string& base_dir,
                       const PackageSearch& search, std::string* why);

}  // namespace manipopt
