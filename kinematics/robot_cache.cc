// The robot cache: a short list of (key, model), most recently used first.
#include <manipopt/kinematics/robot_cache.h>

#include <cstdio>
#include <list>
#include <mutex>
#include <utility>

#include <manipopt/core/text_file.h>

namespace manipopt {
namespace {

std::mutex cache_mutex;
std::list<std::pair<std::string, std::shared_ptr<const RobotModel>>> cache;
long load_count = 0;

// Everything the model depends on, as one string: NUL separates the parts, which hold none.
std::string CacheKey(const std::string& path, const std::string& urdf_text, const std::string& base,
                     const std::string& tip, const GeometryOptions& g) {
  std::string key = path + '\0' + base + '\0' + tip + '\0';
  auto number = [&key](double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", value);
    key += std::string(text) + '\0';
  };
  key += g.load_meshes ? "meshes\0" : "no meshes\0";
  key += g.load_visuals ? "visuals\0" : "no visuals\0";
  for (const std::string& link : g.ignore_links) key += "ignore " + link + '\0';
  for (const std::string& folder : g.packages.Folders()) key += "package " + folder + '\0';
  number(g.fit.max_bodies);
  number(g.fit.volume_ratio);
  number(g.fit.padding);
  number(static_cast<double>(g.max_visual_triangles));
  for (const auto& [joint, position] : g.held_positions) {
    key += "held " + joint + '\0';
    number(position);
  }
  return key + urdf_text;
}

}  // namespace

std::shared_ptr<const RobotModel> LoadSharedRobot(const std::string& path, const std::string& base,
                                                  const std::string& tip,
                                                  const GeometryOptions& geometry) {
  // The text is read here so that an edited URDF is loaded afresh; FromUrdfString names the
  // path in its errors as FromUrdfFile does.
  const std::string text = ReadTextFile(path, "URDF");
  const std::string key = CacheKey(path, text, base, tip, geometry);
  {
    const std::lock_guard<std::mutex> lock(cache_mutex);
    for (auto it = cache.begin(); it != cache.end(); ++it) {
      if (it->first != key) continue;
      cache.splice(cache.begin(), cache, it);
      return cache.front().second;
    }
  }
  auto robot = std::make_shared<const RobotModel>(
      RobotModel::FromUrdfString(text, base, tip, path, geometry));
  const std::lock_guard<std::mutex> lock(cache_mutex);
  ++load_count;
  cache.emplace_front(key, robot);
  if (cache.size() > size_t(kRobotCacheSize)) cache.pop_back();
  return robot;
}

long RobotLoadCount() {
  const std::lock_guard<std::mutex> lock(cache_mutex);
  return load_count;
}

}  // namespace manipopt
