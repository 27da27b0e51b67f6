// package:// resolution: each search folder crawled for packages once, as rospack does.
#include <manipopt/kinematics/resource_locator.h>

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <system_error>

#include <tinyxml2.h>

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

// The <name> of a package.xml (format 1, 2 or 3: <package><name>…</name>), "" if it has none.
std::string ManifestName(const fs::path& manifest) {
  tinyxml2::XMLDocument document;
  if (document.LoadFile(manifest.string().c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* package = document.FirstChildElement("package");
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  const char* text = name ? name->GetText() : nullptr;
  if (!text) return "";
  std::string word(text);
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!word.empty() && blank(word.back())) word.pop_back();
  word.erase(word.begin(), std::find_if_not(word.begin(), word.end(), blank));
  return word;
}

bool Ignored(const fs::path& folder) {
  for (const char* marker : {"CATKIN_IGNORE", "COLCON_IGNORE", "AMENT_IGNORE"}) {
    if (IsFile((folder / marker).string())) return true;
  }
  return false;
}

// The packages below one search folder.
struct PackageIndex {
  std::map<std::string, std::string> by_name;    ///< from package.xml's <name>
  std::map<std::string, std::string> by_folder;  ///< folders without package.xml, by name
  std::string stopped;                           ///< why the crawl stopped early, if it did
};

// Breadth first, children in name order (the first of two equal names wins, deterministically),
// hidden folders skipped.
PackageIndex Crawl(const fs::path& root) {
  PackageIndex index;
  if (!IsFolder(root)) return index;
  std::vector<fs::path> level{root};
  int visited = 0;
  for (int depth = 0; !level.empty(); ++depth) {
    std::vector<fs::path> next;
    for (const fs::path& folder : level) {
      if (++visited > kPackageCrawlFolders) {
        index.stopped = "its crawl stopped after " + std::to_string(kPackageCrawlFolders) +
                        " folders (kPackageCrawlFolders)";
        return index;
      }
      if (Ignored(folder)) continue;
      if (IsFile((folder / "package.xml").string())) {
        std::string name = ManifestName(folder / "package.xml");
        if (name.empty()) name = folder.filename().string();  // unreadable: as its folder
        index.by_name.emplace(name, folder.string());
        continue;  // a package holds no packages
      }
      index.by_folder.emplace(folder.filename().string(), folder.string());
      if (depth == kPackageCrawlDepth) {
        index.stopped = "its crawl did not look more than " + std::to_string(kPackageCrawlDepth) +
                        " levels down (kPackageCrawlDepth)";
        continue;
      }
      std::error_code error;
      std::vector<fs::path> children;
      for (fs::directory_iterator it(folder, error), end; !error && it != end;
           it.increment(error)) {
        const std::string name = it->path().filename().string();
        if (!name.empty() && name[0] != '.' && IsFolder(it->path())) children.push_back(it->path());
      }
      std::sort(children.begin(), children.end());
      next.insert(next.end(), children.begin(), children.end());
    }
    level = std::move(next);
  }
  return index;
}

// Each search folder's index, kept for the process: a URDF names dozens of meshes, and a
// replanning loop loads many URDFs. A miss in an index older than kRecrawlAfter (a package added
// or moved since) crawls the folder again, as rospack's cache times out.
class PackageIndexCache {
 public:
  // The package's folder below `root` ("" if none), and why the crawl stopped early, if it did.
  std::string Find(const std::string& root, const std::string& package, std::string* stopped) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    auto it = indices_.find(root);
    if (it == indices_.end()) it = indices_.emplace(root, Entry{Crawl(root), now}).first;
    std::string found = Lookup(it->second.index, package);
    if ((found.empty() || !IsFolder(found)) && now - it->second.crawled > kRecrawlAfter) {
      it->second = Entry{Crawl(root), now};
      found = Lookup(it->second.index, package);
    }
    *stopped = it->second.index.stopped;
    return found;
  }

 private:
  static std::string Lookup(const PackageIndex& index, const std::string& package) {
    if (auto it = index.by_name.find(package); it != index.by_name.end()) return it->second;
    if (auto it = index.by_folder.find(package); it != index.by_folder.end()) return it->second;
    return "";
  }
  struct Entry {
    PackageIndex index;
    std::chrono::steady_clock::time_point crawled;
  };
  static constexpr std::chrono::seconds kRecrawlAfter{1};
  std::mutex mutex_;
  std::map<std::string, Entry> indices_;
};

PackageIndexCache& Packages() {
  static PackageIndexCache cache;
  return cache;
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
    std::string stopped_crawls;
    for (const std::string& folder : folders) {
      // Only the first folder that has the package counts, as in ROS (an overlay hides what
      // it overlays).
      std::string stopped;
      const std::string found = Packages().Find(folder, package, &stopped);
      if (!stopped.empty()) stopped_crawls += "; in " + folder + " " + stopped;
      if (found.empty()) continue;
      const std::string path = (fs::path(found) / inside).string();
      if (IsFile(path)) return path;
      *why = "package '" + package + "' was found at " + found + " but it has no file '" + inside +
             "'";
      return "";
    }
    *why = "package '" + package + "' was not found in robot.package_paths/--package-path, " +
           "ROS_PACKAGE_PATH or AMENT_PREFIX_PATH (searched: " + Joined(folders) + ", by " +
           "package.xml <name>, else by folder name" + stopped_crawls + ")";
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
