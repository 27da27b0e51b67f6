// package:// resolution.
#include <manipopt/kinematics/resource_locator.h>

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace manipopt {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> SplitPathList(const char* list) {
  std::vector<std::string> folders;
  if (!list) return folders;
  const std::string text(list);
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find(':', start), text.size());
    if (end > start) folders.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return folders;
}

bool IsFolder(const fs::path& path) {
  std::error_code ignored;
  return fs::is_directory(path, ignored);
}

bool IsFile(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && !S_ISDIR(info.st_mode);
}

// A folder named `package` at or below `folder` (depth levels), one with a package.xml first;
// ties go to the shallowest, then the first in name order (deterministic).
std::string FindPackage(const fs::path& folder, const std::string& package, int depth) {
  if (!IsFolder(folder)) return "";
  if (folder.filename() == package) return folder.string();
  std::string without_manifest;
  std::vector<fs::path> level{folder};
  for (int d = 0; d < depth && !level.empty(); ++d) {
    std::vector<fs::path> next;
    for (const fs::path& parent : level) {
      std::error_code error;
      std::vector<fs::path> children;
      for (fs::directory_iterator it(parent, error), end; !error && it != end;
           it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (!name.empty() && name[0] != '.' && IsFolder(it->path())) children.push_back(it->path());
      }
      std::sort(children.begin(), children.end());
      for (const fs::path& child : children) {
        if (child.filename() == package) {
          if (IsFile((child / "package.xml").string())) return child.string();
          if (without_manifest.empty()) without_manifest = child.string();
        }
        next.push_back(child);
      }
    }
    if (!without_manifest.empty()) return without_manifest;
    level = std::move(next);
  }
  return without_manifest;
}

std::string Joined(const std::vector<std::string>& folders) {
  std::string out;
  for (const std::string& f : folders) out += (out.empty() ? "" : ", ") + f;
  return out.empty() ? "none" : out;
}

}  // namespace

std::vector<std::string> PackageSearch::Folders() const {
  std::vector<std::string> folders = package_paths;
  for (const std::string& f : SplitPathList(std::getenv("ROS_PACKAGE_PATH"))) folders.push_back(f);
  for (const std::string& prefix : SplitPathList(std::getenv("AMENT_PREFIX_PATH"))) {
    folders.push_back((fs::path(prefix) / "share").string());
  }
  return folders;
}

std::string ResolveUri(const std::string& uri, const std::string& base_dir,
                       const PackageSearch& search, std::string* why) {
  const std::string package_scheme = "package://", file_scheme = "file://";
  if (uri.rfind(package_scheme, 0) == 0) {
    const std::string rest = uri.substr(package_scheme.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (package.empty() || inside.empty()) {
      *why = "a package:// URI must be package://PACKAGE/path/to/file";
      return "";
    }
    const std::vector<std::string> folders = search.Folders();
    for (const std::string& folder : folders) {
      // Only the first folder that has the package counts, as in ROS (an overlay hides what
      // it overlays).
      const std::string found = FindPackage(folder, package, kPackageSearchDepth);
      if (found.empty()) continue;
      const std::string path = (fs::path(found) / inside).string();
      if (IsFile(path)) return path;
      *why = "package '" + package + "' was found at " + found + " but it has no file '" + inside +
             "'";
      return "";
    }
    *why = "package '" + package + "' was not found in robot.package_paths/--package-path, " +
           "ROS_PACKAGE_PATH or AMENT_PREFIX_PATH (searched: " + Joined(folders) + ")";
    return "";
  }
  std::string path = uri;
  if (uri.rfind(file_scheme, 0) == 0) {
    path = uri.substr(file_scheme.size());
  } else if (const size_t scheme = uri.find("://"); scheme != std::string::npos) {
    *why =
        "unsupported URI scheme '" + uri.substr(0, scheme) + "://' (package://, file:// or a path)";
    return "";
  }
  if (path.empty()) {
    *why = "the file name is empty";
    return "";
  }
  if (fs::path(path).is_relative()) path = (fs::path(base_dir) / path).string();
  if (IsFile(path)) return path;
  *why = "no file " + path;
  return "";
}

}  // namespace manipopt
