// The robot caches: short lists of (key, value), most recently used first.
#include <manipopt/kinematics/robot_cache.h>

#include <cstdio>
#include <functional>
#include <list>
#include <mutex>
#include <utility>

#include <manipopt/core/text_file.h>

namespace manipopt {
namespace {

// A key is everything a value depends on, as one string: NUL separates the parts, which hold
// none (names and paths), and the URDF text comes last.
class KeyWriter {
 public:
  void Add(const std::string& part) { key_ += part + '\0'; }
  void Add(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", value);
    Add(std::string(text));
  }
  std::string Finish(const std::string& urdf_text) { return key_ + urdf_text; }

 private:
  std::string key_;
};

template <typename T>
class SharedCache {
 public:
  std::shared_ptr<const T> Get(const std::string& key, const std::function<T()>& load) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = entries_.begin(); it != entries_.end(); ++it) {
        if (it->first != key) continue;
        entries_.splice(entries_.begin(), entries_, it);
        return entries_.front().second;
      }
    }
    auto value = std::make_shared<const T>(load());  // outside the lock: loads take long
    const std::lock_guard<std::mutex> lock(mutex_);
    ++loads_;
    entries_.emplace_front(key, value);
    if (entries_.size() > size_t(kRobotCacheSize)) entries_.pop_back();
    return value;
  }
  long loads() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return loads_;
  }

 private:
  mutable std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const T>>> entries_;
  long loads_ = 0;
};

SharedCache<RobotModel>& Models() {
  static SharedCache<RobotModel> cache;
  return cache;
}

SharedCache<RobotGeometry>& Geometries() {
  static SharedCache<RobotGeometry> cache;
  return cache;
}

}  // namespace

std::shared_ptr<const RobotModel> LoadSharedRobot(const std::string& path, const std::string& base,
                                                  const std::string& tip,
                                                  const HeldPositions& held_positions) {
  // The text is read here so that an edited URDF is loaded afresh; FromUrdfString names the
  // path in its errors as FromUrdfFile does.
  const std::string text = ReadTextFile(path, "URDF");
  KeyWriter key;
  key.Add(path);
  key.Add(base);
  key.Add(tip);
  for (const auto& [joint, position] : held_positions) {
    key.Add("held " + joint);
    key.Add(position);
  }
  return Models().Get(key.Finish(text), [&] {
    return RobotModel::FromUrdfString(text, base, tip, path, held_positions);
  });
}

std::shared_ptr<const RobotGeometry> LoadSharedGeometry(const std::string& path,
                                                        const RobotModel& model,
                                                        const GeometryOptions& options) {
  const std::string text = ReadTextFile(path, "URDF");
  KeyWriter key;
  key.Add(path);
  for (const Link& link : model.links()) key.Add("link " + link.name);
  // The self-collision pairs derived with the geometry (RobotGeometry::Derived) depend on the
  // model's held joints too: fingers held open touch other links than closed ones.
  for (const HeldJoint& held : model.held_joints()) {
    key.Add("held " + held.name);
    key.Add(held.position);
  }
  key.Add(options.load_meshes ? "meshes" : "no meshes");
  key.Add(options.load_visuals ? "visuals" : "no visuals");
  for (const std::string& link : options.ignore_links) key.Add("ignore " + link);
  for (const std::string& folder : options.packages.Folders()) key.Add("package " + folder);
  key.Add(options.fit.max_bodies);
  key.Add(options.fit.volume_ratio);
  key.Add(options.fit.padding);
  key.Add(static_cast<double>(options.max_visual_triangles));
  return Geometries().Get(
      key.Finish(text), [&] { return RobotGeometry::FromUrdfString(model, text, path, options); });
}

long RobotLoadCount() { return Models().loads(); }

long GeometryLoadCount() { return Geometries().loads(); }

}  // namespace manipopt
