// The YAML loader: type conversion and unknown keys here, with line numbers; semantic checks in
// ProblemSpec::Validate, whose key paths are mapped back to lines.
#include <manipopt/solver/config_loader.h>

#include <cmath>
#include <initializer_list>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/solver/config_schema.h>

namespace manipopt {
namespace {

std::vector<std::string> SplitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

bool IsIndex(const std::string& text) {
  return !text.empty() && text.size() < 9 &&
         text.find_first_not_of("0123456789") == std::string::npos;
}

class Reader {
 public:
  Reader(std::string source, std::vector<std::string> overridden)
      : source_(std::move(source)), overridden_(std::move(overridden)) {}

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    // A key set (or created) by an override, or inside or above one, has no line in the file.
    for (const std::string& path : overridden_) {
      if (key == path || key.rfind(path + ".", 0) == 0 || path.rfind(key + ".", 0) == 0) {
        throw Error(message, kOverrideSource, key);
      }
    }
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw Error(message, source_, key, line);
  }

  // `allowed`: AllowedKeys of the mapping's schema section.
  void Keys(const YAML::Node& map, const std::string& path,
            const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) Fail(map, path, "must be a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& entry : map) {
      if (!entry.first.IsScalar()) Fail(entry.first, path, "keys must be plain names");
      const std::string key = entry.first.Scalar();
      if (!seen.insert(key).second) Fail(entry.first, Join(path, key), "key given twice");
      bool known = false;
      std::string list;
      for (const std::string& a : allowed) {
        known = known || key == a;
        list += (list.empty() ? "" : ", ") + a;
      }
      if (!known) {
        Fail(entry.first, Join(path, key), "unknown key (allowed here: " + list + ")");
      }
    }
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
      Fail(node, key, "must be a number");
    }
    if (!std::isfinite(value)) Fail(node, key, "must be a finite number");
    return value;
  }

  int Integer(const YAML::Node& node, const std::string& key) const {
    const double value = Number(node, key);
    if (value != std::floor(value) || std::abs(value) > 1e9) Fail(node, key, "must be an integer");
    return static_cast<int>(value);
  }

  bool Bool(const YAML::Node& node, const std::string& key) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      Fail(node, key, "must be true or false");
    }
    return value;
  }

  std::string String(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(node, key, "must be a string");
    return node.Scalar();
  }

  Eigen::VectorXd Vector(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) Fail(node, key, "must be a list of numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
    for (size_t i = 0; i < node.size(); ++i) v[i] = Number(node[i], key + "." + std::to_string(i));
    return v;
  }

  Eigen::MatrixXd Matrix(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() == 0) Fail(node, key, "must be a list of rows");
    const Eigen::VectorXd first = Vector(node[0], key + ".0");
    Eigen::MatrixXd m(static_cast<Eigen::Index>(node.size()), first.size());
    for (size_t r = 0; r < node.size(); ++r) {
      const Eigen::VectorXd row = Vector(node[r], key + "." + std::to_string(r));
      if (row.size() != first.size()) Fail(node[r], key, "rows must all have the same length");
      m.row(static_cast<Eigen::Index>(r)) = row.transpose();
    }
    return m;
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // The node at a key path, or the deepest existing ancestor (for lines of missing keys).
  // (yaml-cpp's Node assignment writes through to the referenced node; reset() rebinds.)
  static YAML::Node Find(const YAML::Node& root, const std::string& path) {
    YAML::Node node;
    node.reset(root);
    for (const std::string& part : SplitPath(path)) {
      YAML::Node child;
      if (node.IsMap() && node[part])
        child = node[part];
      else if (node.IsSequence() && IsIndex(part) && std::stoul(part) < node.size())
        child = node[std::stoul(part)];
      else
        break;
      node.reset(child);
    }
    return node;
  }

 private:
  std::string source_;
  std::vector<std::string> overridden_;
};

std::string Resolve(const std::string& path, const std::string& base_dir) {
  if (path.empty() || path[0] == '/' || base_dir.empty()) return path;
  return base_dir + "/" + path;
}

void ApplyOverride(YAML::Node root, const std::string& assignment,
                   std::vector<std::string>* overridden) {
  const size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw Error("expected key.path=value, got '" + assignment + "'", "", kOverrideSource);
  }
  const std::string path = assignment.substr(0, equals);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(equals + 1));
  } catch (const YAML::Exception& e) {
    throw Error("value is not valid YAML: " + e.msg, kOverrideSource, path);
  }
  const std::vector<std::string> parts = SplitPath(path);
  if (parts.empty() || path.back() == '.') throw Error("empty key path", kOverrideSource, path);
  for (const std::string& part : parts) {
    if (part.empty()) throw Error("empty component in key path", kOverrideSource, path);
  }
  // Walk down, creating what is missing: a map for a name, a list for an index. In a list,
  // the index one past the end appends an item (`state_priors.0.index=4` on a config without
  // priors creates the list and its first prior).
  auto out_of_range = [&](size_t size) {
    return Error("list index out of range: the list has " + std::to_string(size) +
                     " items (index " + std::to_string(size) + " appends one)",
                 kOverrideSource, path);
  };
  YAML::Node node;
  node.reset(root);
  for (size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    const bool next_is_index = !last && IsIndex(parts[i + 1]);
    if (node.IsSequence()) {
      if (!IsIndex(parts[i])) {
        throw Error("'" + parts[i] + "' is not a list index", kOverrideSource, path);
      }
      const size_t index = std::stoul(parts[i]);
      if (index > node.size()) throw out_of_range(node.size());
      if (last) {
        if (index == node.size()) {
          node.push_back(value);
        } else {
          node[index] = value;
        }
        break;
      }
      if (index == node.size()) {
        node.push_back(YAML::Node(next_is_index ? YAML::NodeType::Sequence : YAML::NodeType::Map));
      }
      YAML::Node child = node[index];
      node.reset(child);
      continue;
    }
    if (last) {
      node[parts[i]] = value;
      break;
    }
    YAML::Node existing = node[parts[i]];
    const bool usable = existing && (existing.IsMap() || (existing.IsSequence() && next_is_index));
    if (!usable) {
      node[parts[i]] = YAML::Node(next_is_index ? YAML::NodeType::Sequence : YAML::NodeType::Map);
    }
    YAML::Node child = node[parts[i]];
    node.reset(child);
  }
  overridden->push_back(path);
}

// R = Rz(yaw)·Ry(pitch)·Rx(roll): URDF's and ROS's fixed-axis roll, pitch, yaw.
Eigen::Quaterniond FromRpy(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
}

// `free_axis`: x, y or z, the tool axis a pose target keeps.
FreeAxis ParseFreeAxis(const Reader& r, const YAML::Node& node, const std::string& key) {
  const std::string name = r.String(node, key);
  if (name == "x") return FreeAxis::kX;
  if (name == "y") return FreeAxis::kY;
  if (name != "z") r.Fail(node, key, "must be x, y or z");
  return FreeAxis::kZ;
}

// A tip target's position, orientation | rpy, free_axis and tolerance (goal.end_effector's map
// form, or an end-effector waypoint), under `key`.
struct ParsedTip {
  TipTarget target;
  std::optional<double> position_tolerance;
  double orientation_tolerance = 0.01;
};
ParsedTip ParseTipFields(const Reader& r, const YAML::Node& node, const std::string& key,
                         const std::string& section) {
  ParsedTip tip;
  if (!node["position"]) r.Fail(node, key + ".position", "is required");
  const Eigen::VectorXd p = r.Vector(node["position"], key + ".position");
  if (p.size() != 3) r.Fail(node["position"], key + ".position", "needs 3 values (x, y, z)");
  tip.target.position = p;
  if (node["orientation"] && node["rpy"]) {
    r.Fail(node["rpy"], key + ".rpy", "give orientation or rpy, not both");
  }
  if (const YAML::Node o = node["orientation"]) {
    const Eigen::VectorXd q = r.Vector(o, key + ".orientation");
    if (q.size() != 4) r.Fail(o, key + ".orientation", "needs 4 values (qx, qy, qz, qw)");
    // Rounded quaternions as people type them are fine; anything further from unit is a typo.
    if (std::abs(q.norm() - 1.0) > 1e-2) {
      r.Fail(o, key + ".orientation", "must be a unit quaternion [qx, qy, qz, qw]");
    }
    tip.target.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  }
  if (const YAML::Node rpy = node["rpy"]) {
    const Eigen::VectorXd v = r.Vector(rpy, key + ".rpy");
    if (v.size() != 3) r.Fail(rpy, key + ".rpy", "needs 3 values (roll, pitch, yaw) [rad]");
    tip.target.orientation = FromRpy(v);
  }
  if (const YAML::Node axis = node["free_axis"]) {
    if (!tip.target.orientation) {
      r.Fail(axis, key + ".free_axis", "needs an orientation (or rpy) whose axis it keeps");
    }
    tip.target.free_axis = ParseFreeAxis(r, axis, key + ".free_axis");
  }
  if (const YAML::Node t = node["tolerance"]) {
    r.Keys(t, key + ".tolerance", AllowedKeys(section + ".tolerance"));
    if (t["position"]) {
      tip.position_tolerance = r.Number(t["position"], key + ".tolerance.position");
    }
    if (t["orientation"]) {
      tip.orientation_tolerance = r.Number(t["orientation"], key + ".tolerance.orientation");
    }
  }
  return tip;
}

// goal.end_effector: [x, y, z], or {position, orientation | rpy, free_axis, tolerance}.
void ParseTipGoal(const Reader& r, const YAML::Node& node, const std::string& key,
                  BoundarySpec* b) {
  b->reach = true;
  if (!node.IsMap()) {
    const Eigen::VectorXd p = r.Vector(node, key);
    if (p.size() != 3) r.Fail(node, key, "needs 3 values (x, y, z) or a position/orientation map");
    b->end_effector = p;
    return;
  }
  r.Keys(node, key, AllowedKeys("goal.end_effector"));
  const ParsedTip tip = ParseTipFields(r, node, key, "goal.end_effector");
  b->end_effector = tip.target.position;
  b->end_effector_orientation = tip.target.orientation;
  b->end_effector_free_axis = tip.target.free_axis;
  b->end_effector_position_tolerance = tip.position_tolerance;
  b->end_effector_orientation_tolerance = tip.orientation_tolerance;
}

BoundarySpec ParseBoundary(const Reader& r, const YAML::Node& node, const std::string& key,
                           BoundarySpec b) {
  const bool goal = key == "goal";
  if (goal) {
    r.Keys(node, key, AllowedKeys("goal"));
  } else {
    r.Keys(node, key, AllowedKeys("start"));
  }
  if (goal && node["end_effector"]) {
    ParseTipGoal(r, node["end_effector"], key + ".end_effector", &b);
    if (node["end_effector_covariance"]) {
      b.end_effector_covariance =
          r.Number(node["end_effector_covariance"], key + ".end_effector_covariance");
    }
    if (const YAML::Node c = node["end_effector_orientation_covariance"]) {
      if (!b.end_effector_orientation) {
        r.Fail(c, key + ".end_effector_orientation_covariance",
               "applies only to a goal.end_effector with an orientation");
      }
      b.end_effector_orientation_covariance =
          r.Number(c, key + ".end_effector_orientation_covariance");
    }
  } else if (goal) {
    for (const char* name : {"end_effector_covariance", "end_effector_orientation_covariance"}) {
      if (node[name]) r.Fail(node[name], key + "." + name, "applies only with goal.end_effector");
    }
  }
  if (!node["position"] && !b.reach) {
    r.Fail(node, key + ".position", goal ? "is required (or goal.end_effector)" : "is required");
  }
  if (const YAML::Node p = node["position"]) {
    if (goal && p.IsScalar() && p.Scalar() == "free") {
      b.position_free = true;  // Validate requires an end_effector_path for it
      b.fixed = false;
    } else {
      b.position = r.Vector(p, key + ".position");
    }
  }
  if (node["fixed"]) b.fixed = r.Bool(node["fixed"], key + ".fixed");
  // The velocity is held exactly unless `velocity: free`, or a velocity_covariance (or
  // velocity_fixed: false) asks for a soft prior.
  bool free = false;
  if (node["velocity"]) {
    const YAML::Node v = node["velocity"];
    if (v.IsScalar() && v.Scalar() == "free") {
      free = true;
    } else {
      b.velocity = r.Vector(v, key + ".velocity");
    }
  }
  if (node["covariance"]) b.covariance = r.Number(node["covariance"], key + ".covariance");
  b.velocity_covariance = b.covariance;
  bool prior = false;
  if (node["velocity_covariance"]) {
    b.velocity_covariance = r.Number(node["velocity_covariance"], key + ".velocity_covariance");
    prior = true;
  }
  if (const YAML::Node f = node["velocity_fixed"]) {
    const bool fixed = r.Bool(f, key + ".velocity_fixed");
    if (fixed && (free || prior)) {
      r.Fail(
          f, key + ".velocity_fixed",
          free ? "contradicts velocity: free" : "contradicts velocity_covariance (a soft prior)");
    }
    prior = prior || !fixed;
  }
  if (free && prior) {
    r.Fail(node["velocity"], key + ".velocity", "free contradicts a velocity prior");
  }
  b.velocity_hold = free    ? BoundarySpec::VelocityHold::kFree
                    : prior ? BoundarySpec::VelocityHold::kPrior
                            : BoundarySpec::VelocityHold::kExact;
  return b;
}

// A pose from `position` [x, y, z] and `rpy` [roll, pitch, yaw] (URDF convention,
// R = Rz(yaw)·Ry(pitch)·Rx(roll)) or `quaternion` [x, y, z, w]; both default to identity.
Eigen::Isometry3d ParsePose(const Reader& r, const YAML::Node& node, const std::string& key) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (node["position"]) {
    const Eigen::VectorXd p = r.Vector(node["position"], key + ".position");
    if (p.size() != 3) r.Fail(node["position"], key + ".position", "needs 3 values (x, y, z)");
    pose.translation() = p;
  }
  if (node["rpy"] && node["quaternion"]) {
    r.Fail(node["quaternion"], key + ".quaternion", "give rpy or quaternion, not both");
  }
  if (node["rpy"]) {
    const Eigen::VectorXd a = r.Vector(node["rpy"], key + ".rpy");
    if (a.size() != 3) r.Fail(node["rpy"], key + ".rpy", "needs 3 angles (roll, pitch, yaw) [rad]");
    pose.linear() = (Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  if (node["quaternion"]) {
    const Eigen::VectorXd q = r.Vector(node["quaternion"], key + ".quaternion");
    if (q.size() != 4)
      r.Fail(node["quaternion"], key + ".quaternion", "needs 4 values (x, y, z, w)");
    if (!(q.norm() > 1e-9)) r.Fail(node["quaternion"], key + ".quaternion", "must not be zero");
    pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  }
  return pose;
}

// `shape` and its sizes: sphere (radius), box (size [x, y, z]), cylinder and capsule (radius,
// length along z). Ranges are checked by Validate.
Shape ParseShape(const Reader& r, const YAML::Node& node, const std::string& key) {
  if (!node["shape"])
    r.Fail(node, key + ".shape", "is required (sphere, box, cylinder or capsule)");
  Shape shape;
  if (!ParseShapeKind(r.String(node["shape"], key + ".shape"), &shape.kind)) {
    r.Fail(node["shape"], key + ".shape", "must be sphere, box, cylinder or capsule");
  }
  auto require = [&](const char* name) {
    if (!node[name]) {
      r.Fail(node, key + "." + name, std::string("is required for a ") + ToString(shape.kind));
    }
    return node[name];
  };
  auto forbid = [&](const char* name) {
    if (node[name]) {
      r.Fail(node[name], key + "." + name,
             std::string("does not apply to a ") + ToString(shape.kind));
    }
  };
  // The sizes this kind takes are required, the others refused (SizesOf).
  const ShapeSizes sizes = SizesOf(shape.kind);
  if (sizes.size) {
    const Eigen::VectorXd size = r.Vector(require("size"), key + ".size");
    if (size.size() != 3) r.Fail(node["size"], key + ".size", "needs 3 side lengths (x, y, z)");
    shape.size = size;
  }
  if (sizes.radius) shape.radius = r.Number(require("radius"), key + ".radius");
  if (!sizes.radius) forbid("radius");
  if (!sizes.size) forbid("size");
  if (sizes.length) shape.length = r.Number(require("length"), key + ".length");
  if (!sizes.length) forbid("length");
  return shape;
}

// `shape: mesh` (file, scale) or `shape: point_cloud` (file, resolution), read now: an error
// in the file is an error of this key.
ObstacleSpec ParseFileObstacle(const Reader& r, const YAML::Node& node, const std::string& key,
                               const ObstacleSpec& given, const std::string& base_dir) {
  const bool mesh = node["shape"].Scalar() == "mesh";
  for (const char* name : {"radius", "length", "size"}) {
    if (node[name])
      r.Fail(node[name], key + "." + name, "does not apply to a " + node["shape"].Scalar());
  }
  if (mesh && node["resolution"]) {
    r.Fail(node["resolution"], key + ".resolution", "applies to a point_cloud only");
  }
  if (!mesh && node["scale"]) r.Fail(node["scale"], key + ".scale", "applies to a mesh only");
  if (!node["file"]) r.Fail(node, key + ".file", "is required for a " + node["shape"].Scalar());
  const std::string path = Resolve(r.String(node["file"], key + ".file"), base_dir);
  try {
    if (mesh) {
      Eigen::Vector3d scale = Eigen::Vector3d::Ones();
      if (node["scale"]) {
        const Eigen::VectorXd s = r.Vector(node["scale"], key + ".scale");
        if (s.size() == 1) {
          scale.setConstant(s[0]);
        } else if (s.size() == 3) {
          scale = s;
        } else {
          r.Fail(node["scale"], key + ".scale", "must be one number or three [x, y, z]");
        }
        if (!(scale.cwiseAbs().minCoeff() >= 1e-6 && scale.cwiseAbs().maxCoeff() <= 1e6)) {
          r.Fail(node["scale"], key + ".scale", "must be 1e-6 to 1e6 in size");
        }
      }
      return MeshObstacle(given.name, path, given.pose, scale);
    }
    if (!node["resolution"]) r.Fail(node, key + ".resolution", "is required for a point_cloud [m]");
    const double resolution = r.Number(node["resolution"], key + ".resolution");
    if (!(resolution >= 1e-3 && resolution <= 1.0)) {
      r.Fail(node["resolution"], key + ".resolution", "must be from 0.001 to 1 [m]");
    }
    return PointCloudObstacle(given.name, path, resolution, given.pose);
  } catch (const Error& e) {
    if (e.key() == key + ".resolution" || e.key() == key + ".scale" || e.key() == key + ".file")
      throw;
    r.Fail(node["file"], key + ".file", e.what());
  }
  return given;
}

// end_effector_path: {points: [[t, x, y, z(, qx, qy, qz, qw)], ...] | file, interpolation,
// free_axis, tolerance, covariance, orientation_covariance}.
TipPath ParseTipPath(const Reader& r, const YAML::Node& node, const std::string& base_dir) {
  const std::string key = "end_effector_path";
  r.Keys(node, key, AllowedKeys(key));
  TipPath path;
  if (node["points"] && node["file"])
    r.Fail(node["file"], key + ".file", "give points or file, not both");
  if (!node["points"] && !node["file"]) r.Fail(node, key + ".points", "is required (or file)");
  std::vector<TipPathRow> rows;
  if (const YAML::Node points = node["points"]) {
    if (!points.IsSequence())
      r.Fail(points, key + ".points", "must be a list of [t, x, y, z] rows");
    for (size_t k = 0; k < points.size(); ++k) {
      const std::string row_key = key + ".points." + std::to_string(k);
      const Eigen::VectorXd v = r.Vector(points[k], row_key);
      rows.push_back({0, std::vector<double>(v.data(), v.data() + v.size())});
    }
  } else {
    path.file = Resolve(r.String(node["file"], key + ".file"), base_dir);
    try {
      rows = ReadTipPathFile(path.file, key + ".file");
    } catch (const Error& e) {
      const std::string line = e.line() > 0 ? ":" + std::to_string(e.line()) : "";
      r.Fail(node["file"], key + ".file", e.file() + line + ": " + e.message());
    }
  }
  if (rows.size() < 2) {
    r.Fail(node["file"] ? node["file"] : node["points"], key + (node["file"] ? ".file" : ".points"),
           "needs at least two points (t, x, y, z)");
  }
  const size_t width = rows.empty() ? 0 : rows.front().values.size();
  for (size_t k = 0; k < rows.size(); ++k) {
    const std::vector<double>& v = rows[k].values;
    auto fail = [&](const std::string& message) {
      if (path.file.empty())
        r.Fail(node["points"][k], key + ".points." + std::to_string(k), message);
      r.Fail(node["file"], key + ".file",
             path.file + ":" + std::to_string(rows[k].line) + ": " + message);
    };
    if (v.size() != 4 && v.size() != 8) fail("a point is t, x, y, z or t, x, y, z, qx, qy, qz, qw");
    if (v.size() != width) fail("every point needs the same columns as the first");
    path.times.push_back(v[0]);
    path.positions.emplace_back(v[1], v[2], v[3]);
    if (v.size() == 8) {
      const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
      // Rounded quaternions as people type them are fine; anything further from unit is a typo.
      if (std::abs(q.norm() - 1.0) > 1e-2) fail("the orientation must be a unit quaternion");
      path.orientations.push_back(q.normalized());
    }
    if (k > 0 && !(v[0] > path.times[k - 1])) fail("times must increase strictly");
    path.file_lines.push_back(rows[k].line);
  }
  if (const YAML::Node i = node["interpolation"]) {
    if (r.String(i, key + ".interpolation") != "linear") {
      r.Fail(i, key + ".interpolation", "must be linear (the only interpolation so far)");
    }
  }
  if (const YAML::Node axis = node["free_axis"]) {
    if (!path.has_orientation()) {
      r.Fail(axis, key + ".free_axis", "needs orientations on the points (qx, qy, qz, qw)");
    }
    path.free_axis = ParseFreeAxis(r, axis, key + ".free_axis");
  }
  if (const YAML::Node t = node["tolerance"]) {
    r.Keys(t, key + ".tolerance", AllowedKeys(key + ".tolerance"));
    if (t["position"])
      path.position_tolerance = r.Number(t["position"], key + ".tolerance.position");
    if (t["orientation"]) {
      path.orientation_tolerance = r.Number(t["orientation"], key + ".tolerance.orientation");
    }
  }
  if (node["covariance"]) path.covariance = r.Number(node["covariance"], key + ".covariance");
  if (const YAML::Node c = node["orientation_covariance"]) {
    if (!path.has_orientation()) {
      r.Fail(c, key + ".orientation_covariance", "needs orientations on the points");
    }
    path.orientation_covariance = r.Number(c, key + ".orientation_covariance");
  }
  return path;
}

ProblemSpec Parse(const Reader& r, const YAML::Node& root, const std::string& base_dir) {
  ProblemSpec spec;
  r.Keys(root, "", AllowedKeys(""));
  if (const YAML::Node p = root["planner"]) {
    const std::string name = r.String(p, "planner");
    bool found = false;
    for (auto kind : {MethodSpec::Kind::kGpManipulability, MethodSpec::Kind::kZhangQp,
                      MethodSpec::Kind::kChiaveriniDls}) {
      if (name == ToString(kind)) {
        spec.planner.kind = kind;
        found = true;
      }
    }
    if (!found) r.Fail(p, "planner", "must be gp_manipulability, zhang_qp or chiaverini_dls");
  }
  if (const YAML::Node b = root["baselines"]) {
    r.Keys(b, "baselines", AllowedKeys("baselines"));
    if (const YAML::Node z = b["zhang_qp"]) {
      const std::string k = "baselines.zhang_qp";
      r.Keys(z, k, AllowedKeys("baselines.zhang_qp"));
      ZhangQpOptions& o = spec.planner.zhang_qp;
      if (z["kappa"]) o.kappa = r.Number(z["kappa"], k + ".kappa");
      if (z["beta"]) o.beta = r.Number(z["beta"], k + ".beta");
      if (z["mu"]) o.mu = r.Number(z["mu"], k + ".mu");
      if (z["tracking_gain"]) o.tracking_gain = r.Number(z["tracking_gain"], k + ".tracking_gain");
    }
    if (const YAML::Node d = b["chiaverini_dls"]) {
      const std::string k = "baselines.chiaverini_dls";
      r.Keys(d, k, AllowedKeys("baselines.chiaverini_dls"));
      DlsOptions& o = spec.planner.chiaverini_dls;
      if (d["gain"]) o.gain = r.Number(d["gain"], k + ".gain");
      if (d["beta"]) o.beta = r.Number(d["beta"], k + ".beta");
      if (d["epsilon"]) o.epsilon = r.Number(d["epsilon"], k + ".epsilon");
      if (d["lambda_max"]) o.lambda_max = r.Number(d["lambda_max"], k + ".lambda_max");
    }
  }
  if (root["description"]) r.String(root["description"], "description");

  if (!root["robot"]) r.Fail(root, "robot", "is required");
  const YAML::Node robot = root["robot"];
  r.Keys(robot, "robot", AllowedKeys("robot"));
  if (!robot["urdf"]) r.Fail(robot, "robot.urdf", "is required");
  spec.robot.urdf = Resolve(r.String(robot["urdf"], "robot.urdf"), base_dir);
  if (robot["base"]) spec.robot.base = r.String(robot["base"], "robot.base");
  if (robot["tip"]) spec.robot.tip = r.String(robot["tip"], "robot.tip");
  if (const YAML::Node held = robot["fixed_joints"]) {
    if (!held.IsMap()) {
      r.Fail(held, "robot.fixed_joints", "must be a mapping of joint names to positions");
    }
    for (const auto& entry : held) {
      const std::string name = r.String(entry.first, "robot.fixed_joints");
      spec.robot.fixed_joints.emplace_back(name,
                                           r.Number(entry.second, "robot.fixed_joints." + name));
    }
  }
  if (const YAML::Node paths = robot["package_paths"]) {
    if (!paths.IsSequence()) r.Fail(paths, "robot.package_paths", "must be a list of folders");
    for (size_t i = 0; i < paths.size(); ++i) {
      spec.robot.package_paths.push_back(
          Resolve(r.String(paths[i], "robot.package_paths." + std::to_string(i)), base_dir));
    }
  }

  if (const YAML::Node t = root["trajectory"]) {
    r.Keys(t, "trajectory", AllowedKeys("trajectory"));
    if (const YAML::Node d = t["duration"]) {
      if (d.IsScalar() && d.Scalar() == "auto") {
        spec.trajectory.auto_duration = true;
      } else {
        double value = 0.0;
        if (!d.IsScalar() || !YAML::convert<double>::decode(d, value)) {
          r.Fail(d, "trajectory.duration", "must be a number [s] or auto");
        }
        spec.trajectory.duration = r.Number(d, "trajectory.duration");
        spec.trajectory.duration_given = true;
      }
    }
    if (t["support_states"]) {
      spec.trajectory.support_states = r.Integer(t["support_states"], "trajectory.support_states");
    }
    if (t["interpolated_per_interval"]) {
      spec.trajectory.interpolated_per_interval =
          r.Integer(t["interpolated_per_interval"], "trajectory.interpolated_per_interval");
    }
    if (const YAML::Node qc = t["qc"]) {
      if (qc.IsScalar()) {
        spec.trajectory.qc_scale = r.Number(qc, "trajectory.qc");
      } else if (qc.IsSequence() && qc.size() > 0 && qc[0].IsSequence()) {
        spec.trajectory.qc = r.Matrix(qc, "trajectory.qc");
      } else {
        spec.trajectory.qc = r.Vector(qc, "trajectory.qc").asDiagonal();
      }
    }
  }

  if (!root["start"]) r.Fail(root, "start", "is required");
  spec.start = ParseBoundary(r, root["start"], "start", spec.start);
  const YAML::Node path_node = root["end_effector_path"];
  if (root["goal"]) {
    spec.goal = ParseBoundary(r, root["goal"], "goal", spec.goal);
  } else if (path_node) {
    spec.goal.position_free = true;  // the path says where the tip goes
    spec.goal.fixed = false;
  } else {
    r.Fail(root, "goal", "is required");
  }
  if (path_node) {
    spec.end_effector_path = ParseTipPath(r, path_node, base_dir);
    const TipPath& path = spec.end_effector_path;
    const YAML::Node trajectory = root["trajectory"];
    if (!trajectory || !trajectory["duration"]) spec.trajectory.duration = path.times.back();
    // A path that moves at its end sets the velocity there, unless the config holds it (at the
    // start, the planner holds the velocity the path needs: PathVelocity).
    auto velocity_given = [](const YAML::Node& b) {
      return b && (b["velocity"] || b["velocity_covariance"] || b["velocity_fixed"]);
    };
    const bool path_at_end = path.times.back() >= spec.trajectory.duration - 1e-9;
    if ((path_at_end || spec.goal.position_free) && !velocity_given(root["goal"])) {
      spec.goal.velocity_hold = BoundarySpec::VelocityHold::kFree;
    }
  }

  if (const YAML::Node m = root["manipulability"]) {
    const std::string k = "manipulability";
    r.Keys(m, k, AllowedKeys("manipulability"));
    ManipulabilitySpec& s = spec.manipulability;
    if (m["enabled"]) s.enabled = r.Bool(m["enabled"], k + ".enabled");
    if (m["covariance"]) s.covariance = r.Number(m["covariance"], k + ".covariance");
    if (m["c"]) s.c = r.Number(m["c"], k + ".c");
    if (m["m_max"]) {
      if (m["m_max"].IsScalar() && m["m_max"].Scalar() == "auto") {
        s.m_max.reset();
      } else {
        s.m_max = r.Number(m["m_max"], k + ".m_max");
      }
    }
    if (m["rows"]) {
      const std::string rows = r.String(m["rows"], k + ".rows");
      if (!ParseManipulabilityRows(rows, &s.rows)) {
        r.Fail(m["rows"], k + ".rows", "must be all, translational or rotational");
      }
    }
    if (m["interpolated"]) s.interpolated = r.Bool(m["interpolated"], k + ".interpolated");
  }

  if (const YAML::Node priors = root["state_priors"]) {
    if (!priors.IsSequence()) r.Fail(priors, "state_priors", "must be a list");
    for (size_t i = 0; i < priors.size(); ++i) {
      const std::string k = "state_priors." + std::to_string(i);
      const YAML::Node p = priors[i];
      r.Keys(p, k, AllowedKeys("state_priors.K"));
      StatePriorSpec prior;
      if (!p["index"]) r.Fail(p, k + ".index", "is required");
      prior.index = r.Integer(p["index"], k + ".index");
      if (p["mean"]) {
        if (p["mean"].IsScalar() && p["mean"].Scalar() == "initial") {
          prior.mean_from_initial = true;
        } else {
          prior.mean_from_initial = false;
          prior.position = r.Vector(p["mean"], k + ".mean");
        }
      }
      if (p["covariance"]) prior.covariance = r.Number(p["covariance"], k + ".covariance");
      if (p["velocity_covariance"]) {
        prior.velocity_covariance = r.Number(p["velocity_covariance"], k + ".velocity_covariance");
      }
      spec.state_priors.push_back(prior);
    }
  }

  if (const YAML::Node list = root["end_effector_waypoints"]) {
    if (!list.IsSequence()) r.Fail(list, "end_effector_waypoints", "must be a list");
    for (size_t k = 0; k < list.size(); ++k) {
      const YAML::Node w = list[k];
      const std::string key = "end_effector_waypoints." + std::to_string(k);
      if (!w.IsMap()) r.Fail(w, key, "must be a map with time and position");
      r.Keys(w, key, AllowedKeys("end_effector_waypoints.K"));
      if (!w["time"]) r.Fail(w, key + ".time", "is required");
      const ParsedTip tip = ParseTipFields(r, w, key, "end_effector_waypoints.K");
      TipWaypoint waypoint;
      waypoint.time = r.Number(w["time"], key + ".time");
      waypoint.target = tip.target;
      waypoint.position_tolerance = tip.position_tolerance;
      waypoint.orientation_tolerance = tip.orientation_tolerance;
      if (w["covariance"]) waypoint.covariance = r.Number(w["covariance"], key + ".covariance");
      if (w["orientation_covariance"]) {
        waypoint.orientation_covariance =
            r.Number(w["orientation_covariance"], key + ".orientation_covariance");
      }
      spec.end_effector_waypoints.push_back(waypoint);
    }
  }

  if (const YAML::Node e = root["end_effector"]) {
    const std::string k = "end_effector";
    r.Keys(e, k, AllowedKeys("end_effector"));
    if (!e["position"]) r.Fail(e, k + ".position", "is required");
    const Eigen::VectorXd p = r.Vector(e["position"], k + ".position");
    if (p.size() != 3) r.Fail(e["position"], k + ".position", "needs 3 values (x, y, z)");
    spec.end_effector.enabled = true;
    spec.end_effector.position = p;
    if (e["index"]) spec.end_effector.index = r.Integer(e["index"], k + ".index");
    if (e["covariance"])
      spec.end_effector.covariance = r.Number(e["covariance"], k + ".covariance");
  }

  if (const YAML::Node l = root["limits"]) {
    const std::string k = "limits";
    r.Keys(l, k, AllowedKeys("limits"));
    LimitsSpec& s = spec.limits;
    if (l["retime"]) s.retime = r.Bool(l["retime"], k + ".retime");
    if (l["position"]) s.position = r.Bool(l["position"], k + ".position");
    if (l["velocity"]) s.velocity = r.Bool(l["velocity"], k + ".velocity");
    if (l["interpolated"]) s.interpolated = r.Bool(l["interpolated"], k + ".interpolated");
    if (l["covariance"]) s.covariance = r.Number(l["covariance"], k + ".covariance");
    if (l["margin"]) s.margin = r.Number(l["margin"], k + ".margin");
    if (l["velocity_margin"])
      s.velocity_margin = r.Number(l["velocity_margin"], k + ".velocity_margin");
    if (const YAML::Node v = l["max_velocity"]) {
      s.max_velocity = v.IsScalar() ? Eigen::VectorXd::Constant(1, r.Number(v, k + ".max_velocity"))
                                    : r.Vector(v, k + ".max_velocity");
    }
    if (const YAML::Node a = l["max_acceleration"]) {
      s.max_acceleration = a.IsScalar()
                               ? Eigen::VectorXd::Constant(1, r.Number(a, k + ".max_acceleration"))
                               : r.Vector(a, k + ".max_acceleration");
    }
    if (l["acceleration_margin"]) {
      s.acceleration_margin = r.Number(l["acceleration_margin"], k + ".acceleration_margin");
    }
  }

  if (const YAML::Node list = root["obstacles"]) {
    if (!list.IsSequence()) r.Fail(list, "obstacles", "must be a list");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string k = "obstacles." + std::to_string(i);
      const YAML::Node o = list[i];
      r.Keys(o, k, AllowedKeys("obstacles.K"));
      ObstacleSpec obstacle;
      obstacle.name =
          o["name"] ? r.String(o["name"], k + ".name") : "obstacle_" + std::to_string(i);
      obstacle.pose = ParsePose(r, o, k);
      if (o["shape"] && o["shape"].IsScalar() &&
          (o["shape"].Scalar() == "mesh" || o["shape"].Scalar() == "point_cloud")) {
        obstacle = ParseFileObstacle(r, o, k, obstacle, base_dir);
      } else {
        for (const char* key : {"file", "scale", "resolution"}) {
          if (o[key]) r.Fail(o[key], k + "." + key, "applies to a mesh or point_cloud only");
        }
        obstacle.shape = ParseShape(r, o, k);
      }
      spec.obstacles.push_back(obstacle);
    }
  }

  if (const YAML::Node c = root["collision"]) {
    const std::string k = "collision";
    r.Keys(c, k, AllowedKeys("collision"));
    if (const YAML::Node links = c["ignore_links"]) {
      if (!links.IsSequence()) r.Fail(links, k + ".ignore_links", "must be a list of link names");
      for (size_t i = 0; i < links.size(); ++i) {
        spec.collision.ignore_links.push_back(
            r.String(links[i], k + ".ignore_links." + std::to_string(i)));
      }
    }
    if (const YAML::Node pairs = c["self_pairs"]) {
      if (!pairs.IsSequence())
        r.Fail(pairs, k + ".self_pairs", "must be a list of [link, link] pairs");
      for (size_t i = 0; i < pairs.size(); ++i) {
        const std::string pk = k + ".self_pairs." + std::to_string(i);
        if (!pairs[i].IsSequence() || pairs[i].size() != 2) {
          r.Fail(pairs[i], pk, "must be a pair of link names: [link, link]");
        }
        spec.collision.self_pairs.emplace_back(r.String(pairs[i][0], pk + ".0"),
                                               r.String(pairs[i][1], pk + ".1"));
      }
    }
    CollisionSpec& s = spec.collision;
    if (const YAML::Node self = c["self_collision"]) {
      const std::string name = r.String(self, k + ".self_collision");
      if (name == "auto") {
        s.self_collision = CollisionSpec::SelfCollision::kAuto;
      } else if (name == "true") {
        s.self_collision = CollisionSpec::SelfCollision::kOn;
      } else if (name == "false") {
        s.self_collision = CollisionSpec::SelfCollision::kOff;
      } else {
        r.Fail(self, k + ".self_collision", "must be auto, true or false");
      }
    }
    if (c["enabled"]) s.enabled = r.Bool(c["enabled"], k + ".enabled");
    if (c["epsilon"]) s.epsilon = r.Number(c["epsilon"], k + ".epsilon");
    if (c["self_epsilon"]) s.self_epsilon = r.Number(c["self_epsilon"], k + ".self_epsilon");
    if (c["covariance"]) s.covariance = r.Number(c["covariance"], k + ".covariance");
    if (c["interpolated"]) s.interpolated = r.Bool(c["interpolated"], k + ".interpolated");
    if (c["check_step"]) s.check_step = r.Number(c["check_step"], k + ".check_step");
    if (const YAML::Node g = c["check_geometry"]) {
      const std::string geometry = r.String(g, k + ".check_geometry");
      if (geometry == "meshes") {
        s.check_geometry = CollisionSpec::CheckGeometry::kMeshes;
      } else if (geometry != "bodies") {
        r.Fail(g, k + ".check_geometry", "must be bodies or meshes");
      }
    }
    if (const YAML::Node fit = c["fit"]) {
      r.Keys(fit, k + ".fit", AllowedKeys("collision.fit"));
      if (fit["max_bodies"]) s.fit.max_bodies = r.Integer(fit["max_bodies"], k + ".fit.max_bodies");
      if (fit["volume_ratio"]) {
        s.fit.volume_ratio = r.Number(fit["volume_ratio"], k + ".fit.volume_ratio");
      }
      if (fit["padding"]) s.fit.padding = r.Number(fit["padding"], k + ".fit.padding");
    }
    if (const YAML::Node bodies = c["bodies"]) {
      if (!bodies.IsSequence()) r.Fail(bodies, k + ".bodies", "must be a list");
      for (size_t i = 0; i < bodies.size(); ++i) {
        const std::string bk = k + ".bodies." + std::to_string(i);
        const YAML::Node b = bodies[i];
        r.Keys(b, bk, AllowedKeys("collision.bodies.K"));
        CollisionBodySpec body;
        if (!b["link"]) r.Fail(b, bk + ".link", "is required");
        body.link = r.String(b["link"], bk + ".link");
        if (b["name"]) body.name = r.String(b["name"], bk + ".name");
        body.shape = ParseShape(r, b, bk);
        body.origin = ParsePose(r, b, bk);
        s.bodies.push_back(body);
      }
    }
  }

  if (const YAML::Node init = root["initialization"]) {
    const std::string k = "initialization";
    YAML::Node method;
    method.reset(init);
    if (init.IsMap()) {
      r.Keys(init, k, AllowedKeys("initialization"));
      if (init["ik_solutions"]) {
        spec.initialization.ik_solutions = r.Integer(init["ik_solutions"], k + ".ik_solutions");
      }
      if (init["candidates"]) {
        spec.initialization.candidates = r.Integer(init["candidates"], k + ".candidates");
      }
      if (init["ik_seed"]) {
        const int seed = r.Integer(init["ik_seed"], k + ".ik_seed");
        if (seed < 0) r.Fail(init["ik_seed"], k + ".ik_seed", "must be an integer >= 0");
        spec.initialization.ik_seed = static_cast<unsigned>(seed);
      }
      if (const YAML::Node p = init["planner"]) {
        const std::string pk = k + ".planner";
        r.Keys(p, pk, AllowedKeys("initialization.planner"));
        SamplingPlannerOptions& o = spec.initialization.planner;
        if (p["seed"]) {
          const int seed = r.Integer(p["seed"], pk + ".seed");
          if (seed < 0) r.Fail(p["seed"], pk + ".seed", "must be an integer >= 0");
          o.seed = static_cast<unsigned>(seed);
        }
        if (p["max_iterations"])
          o.max_iterations = r.Integer(p["max_iterations"], pk + ".max_iterations");
        if (p["clearance"]) o.clearance = r.Number(p["clearance"], pk + ".clearance");
        if (p["resolution"]) o.resolution = r.Number(p["resolution"], pk + ".resolution");
      }
      method.reset(init["method"] ? init["method"] : YAML::Node("auto"));
      if (const YAML::Node w = init["waypoints"]) {
        if (!w.IsSequence()) r.Fail(w, k + ".waypoints", "must be a list of configurations");
        for (size_t i = 0; i < w.size(); ++i) {
          spec.initialization.waypoints.push_back(
              r.Vector(w[i], k + ".waypoints." + std::to_string(i)));
        }
      }
    }
    const std::string name = r.String(method, init.IsMap() ? k + ".method" : k);
    if (name == "auto") {
      spec.initialization.kind = InitializationSpec::Kind::kAuto;
    } else if (name == "straight_line") {
      spec.initialization.kind = InitializationSpec::Kind::kStraightLine;
    } else if (name == "waypoints") {
      spec.initialization.kind = InitializationSpec::Kind::kWaypoints;
    } else if (name == "planner") {
      spec.initialization.kind = InitializationSpec::Kind::kPlanner;
    } else {
      r.Fail(method, init.IsMap() ? k + ".method" : k,
             "must be auto, straight_line, waypoints or planner");
    }
  }

  if (const YAML::Node s = root["solver"]) {
    const std::string k = "solver";
    r.Keys(s, k, AllowedKeys("solver"));
    SolverSpec& o = spec.solver;
    if (s["accept_early_stop"])
      o.accept_early_stop = r.Bool(s["accept_early_stop"], k + ".accept_early_stop");
    if (s["coarse_to_fine"]) o.coarse_to_fine = r.Bool(s["coarse_to_fine"], k + ".coarse_to_fine");
    if (s["threads"]) o.threads = r.Integer(s["threads"], k + ".threads");
    if (s["max_iterations"])
      o.max_iterations = r.Integer(s["max_iterations"], k + ".max_iterations");
    if (s["function_tolerance"]) {
      o.function_tolerance = r.Number(s["function_tolerance"], k + ".function_tolerance");
    }
    if (s["gradient_tolerance"]) {
      o.gradient_tolerance = r.Number(s["gradient_tolerance"], k + ".gradient_tolerance");
    }
    if (s["parameter_tolerance"]) {
      o.parameter_tolerance = r.Number(s["parameter_tolerance"], k + ".parameter_tolerance");
    }
    if (s["initial_trust_region_radius"]) {
      o.initial_trust_region_radius =
          r.Number(s["initial_trust_region_radius"], k + ".initial_trust_region_radius");
    }
    if (s["linear_solver"]) {
      const std::string name = r.String(s["linear_solver"], k + ".linear_solver");
      bool found = false;
      for (auto solver : {SolverSpec::LinearSolver::kAuto, SolverSpec::LinearSolver::kDenseQr,
                          SolverSpec::LinearSolver::kDenseNormalCholesky,
                          SolverSpec::LinearSolver::kSparseNormalCholesky}) {
        if (name == ToString(solver)) {
          o.linear_solver = solver;
          found = true;
        }
      }
      if (!found) {
        r.Fail(s["linear_solver"], k + ".linear_solver",
               "must be auto, dense_qr, dense_normal_cholesky or sparse_normal_cholesky");
      }
    }
  }

  if (const YAML::Node o = root["output"]) {
    r.Keys(o, "output", AllowedKeys("output"));
    if (o["dt"]) spec.output.dt = r.Number(o["dt"], "output.dt");
    if (o["viewer"]) spec.output.viewer = r.Bool(o["viewer"], "output.viewer");
  }
  if (const YAML::Node q = root["requirements"]) {
    r.Keys(q, "requirements", AllowedKeys("requirements"));
    if (q["min_clearance"]) {
      spec.requirements.min_clearance = r.Number(q["min_clearance"], "requirements.min_clearance");
    }
    if (q["boundary_tolerance"]) {
      spec.requirements.boundary_tolerance =
          r.Number(q["boundary_tolerance"], "requirements.boundary_tolerance");
    }
    if (q["tip_tolerance"]) {
      spec.requirements.tip_tolerance = r.Number(q["tip_tolerance"], "requirements.tip_tolerance");
    }
    if (q["limit_tolerance"]) {
      spec.requirements.limit_tolerance =
          r.Number(q["limit_tolerance"], "requirements.limit_tolerance");
    }
  }
  return spec;
}

}  // namespace

LoadedProblem LoadProblemFromString(const std::string& yaml_text, const std::string& source,
                                    const std::string& base_dir,
                                    const std::vector<std::string>& overrides,
                                    const std::vector<std::string>& package_paths) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error("invalid YAML: " + e.msg, source, "", e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
  if (!root.IsDefined() || root.IsNull()) throw Error("the config is empty", source);
  if (!root.IsMap()) throw Error("the config must be a mapping of keys to values", source);

  std::vector<std::string> overridden;
  for (const std::string& assignment : overrides) ApplyOverride(root, assignment, &overridden);
  const Reader reader(source, overridden);

  LoadedProblem loaded;
  loaded.source = source;
  loaded.yaml_text = yaml_text;
  loaded.overrides = overrides;
  try {
    loaded.spec = Parse(reader, root, base_dir);
  } catch (const YAML::Exception& e) {  // conversions are checked above; this is a safety net
    throw Error("unexpected YAML structure: " + e.msg, source, "",
                e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
  try {
    // Meshes are read and fitted only when something is checked against them.
    GeometryOptions geometry;
    geometry.load_meshes = loaded.spec.CollisionActive() && loaded.spec.collision.bodies.empty();
    geometry.ignore_links = loaded.spec.collision.ignore_links;
    geometry.packages.package_paths = package_paths;
    for (const std::string& folder : loaded.spec.robot.package_paths) {
      geometry.packages.package_paths.push_back(folder);
    }
    geometry.fit = loaded.spec.collision.fit;
    geometry.load_visuals = loaded.spec.output.viewer;  // drawn by viewer.html, nothing else
    geometry.held_positions = loaded.spec.robot.fixed_joints;
    loaded.robot = std::make_shared<const RobotModel>(RobotModel::FromUrdfFile(
        loaded.spec.robot.urdf, loaded.spec.robot.base, loaded.spec.robot.tip, geometry));
  } catch (const Error& e) {
    const std::string key = e.key() == "base" || e.key() == "tip" || e.key() == "fixed_joints"
                                ? "robot." + e.key()
                                : "robot.urdf";
    reader.Fail(Reader::Find(root, key), key, e.what());
  }
  try {
    loaded.spec.Validate(*loaded.robot);
  } catch (const Error& e) {
    reader.Fail(Reader::Find(root, e.key()), e.key(), e.message());
  }
  return loaded;
}

Error LocateError(const LoadedProblem& problem, const Error& error) {
  if (!error.file().empty() || error.key().empty() || problem.source.empty()) return error;
  try {
    YAML::Node root = YAML::Load(problem.yaml_text);
    std::vector<std::string> overridden;
    for (const std::string& assignment : problem.overrides) {
      ApplyOverride(root, assignment, &overridden);
    }
    Reader(problem.source, overridden)
        .Fail(Reader::Find(root, error.key()), error.key(), error.message());
  } catch (const Error& located) {
    return located;
  } catch (const YAML::Exception&) {
  }
  return Error(error.message(), problem.source, error.key());
}

LoadedProblem LoadProblem(const std::string& yaml_path, const std::vector<std::string>& overrides,
                          const std::vector<std::string>& package_paths) {
  const std::string text = ReadTextFile(yaml_path, "config");
  const size_t slash = yaml_path.find_last_of('/');
  const std::string base_dir = slash == std::string::npos ? "." : yaml_path.substr(0, slash);
  return LoadProblemFromString(text, yaml_path, base_dir, overrides, package_paths);
}

}  // namespace manipopt
