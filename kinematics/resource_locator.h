// Where a URDF's `package://`, `file://` and relative URIs point on this machine, found the way
// ROS finds them (docs/own_robot.md, "Package paths").
#pragma once

#include <string>
#include <vector>

namespace manipopt {

/// \brief The folders searched for `package://PKG/...`, in order: `package_paths` (the config's
/// robot.package_paths and the CLI's --package-path), then ROS_PACKAGE_PATH's folders, then
/// each AMENT_PREFIX_PATH prefix's share/. A folder either is the package (its name is PKG) or
/// holds it (PKG is a folder below it, found within kPackageSearchDepth levels, one with a
/// package.xml preferred); package.xml is not required.
struct PackageSearch {
  std::vector<std::string> package_paths;
  /// The search path with the environment's folders appended (read when this is called).
  std::vector<std::string> Folders() const;
};

/// How deep below a search folder a package folder is looked for (ROS_PACKAGE_PATH holds
/// workspaces' src/ folders, whose packages sit one or two levels down).
constexpr int kPackageSearchDepth = 3;

/// \brief The file `uri` names: `package://PKG/rest` through `search`, `file:///abs` or
/// `file://rel`, an absolute path, or a path relative to `base_dir` (the URDF's folder).
/// Returns "" when it is not found, with `*why` saying what was looked for and where.
std::string ResolveUri(const std::string& uri, const std::string& base_dir,
                       const PackageSearch& search, std::string* why);

}  // namespace manipopt
