// Reads a URDF with urdfdom and folds the base-to-tip chain into RobotModel.
#include <manipopt/kinematics/robot_model.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>

namespace manipopt {
namespace {

// urdfdom reports parse errors through console_bridge; collect them so that our exception can
// say why, instead of letting them go to stderr.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& xml, std::string* error) {
  static std::mutex console_mutex;  // console_bridge's handler is process-global
  std::lock_guard<std::mutex> lock(console_mutex);
  CollectingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    model.reset();
    if (handler.first_error().empty()) *error = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!model && error->empty()) *error = handler.first_error();
  return model;
}

// Offset of the first '%' that could reach urdfdom's error logging, or npos. urdfdom builds
// some error messages from attribute values and hands them to console_bridge as the printf
// format, so a "%n" in, say, an rpy value writes through a garbage pointer (found by the URDF
// fuzzer). Comments are never logged, and a mesh filename only when it is missing, so '%' stays
// allowed there (URL escapes such as %20).
size_t FirstLoggablePercent(const std::string& xml) {
  const size_t n = xml.size();
  bool in_tag = false;
  for (size_t i = 0; i < n;) {
    if (!in_tag) {
      if (xml.compare(i, 4, "<!--") == 0) {
        const size_t end = xml.find("-->", i + 4);
        if (end == std::string::npos) return std::string::npos;  // a parse error, not logged
        i = end + 3;
      } else if (xml[i] == '<') {
        in_tag = true;
        ++i;
      } else if (xml[i] == '%') {
        return i;
      } else {
        ++i;
      }
      continue;
    }
    if (xml[i] == '>') {
      in_tag = false;
      ++i;
    } else if (xml[i] == '"' || xml[i] == '\'') {
      // The attribute's name: the word before the '=' before the quote.
      size_t j = i;
      while (j > 0 && std::isspace(static_cast<unsigned char>(xml[j - 1]))) --j;
      std::string name;
      if (j > 0 && xml[j - 1] == '=') {
        --j;
        while (j > 0 && std::isspace(static_cast<unsigned char>(xml[j - 1]))) --j;
        const size_t end = j;
        while (j > 0 && (std::isalnum(static_cast<unsigned char>(xml[j - 1])) ||
                         xml[j - 1] == '_' || xml[j - 1] == ':' || xml[j - 1] == '-')) {
          --j;
        }
        name = xml.substr(j, end - j);
      }
      const size_t close = xml.find(xml[i], i + 1);
      if (close == std::string::npos) return std::string::npos;
      const size_t percent = xml.find('%', i + 1);
      if (name != "filename" && percent < close) return percent;
      i = close + 1;
    } else if (xml[i] == '%') {
      return i;
    } else {
      ++i;
    }
  }
  return std::string::npos;
}

// Offset of the first byte that breaks UTF-8 (a stray continuation byte, a truncated or
// overlong sequence, a NUL), or npos. TinyXML 2.6 (under urdfdom) steps over multi-byte
// sequences by their lead byte and so reads past the end of a text that ends inside one
// (found by the URDF fuzzer): such input must not reach it.
size_t FirstInvalidUtf8(const std::string& text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const size_t size = text.size();
  for (size_t i = 0; i < size;) {
    const unsigned char lead = bytes[i];
    const int length = lead == 0             ? 0
                       : lead < 0x80         ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xE  ? 3
                       : (lead >> 3) == 0x1E ? 4
                                             : 0;
    if (length == 0 || i + length > size || (length == 2 && lead < 0xC2) ||
        (length == 4 && lead > 0xF4)) {
      return i;
    }
    for (int k = 1; k < length; ++k) {
      if ((bytes[i + k] & 0xC0) != 0x80) return i;
    }
    i += length;
  }
  return std::string::npos;
}

// 1-based line of the element <tag ... name="value">, 0 if it cannot be found.
int LineOfElement(const std::string& xml, const std::string& tag, const std::string& value) {
  const std::string open = "<" + tag;
  for (size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    if (at + open.size() >= xml.size() ||
        !std::isspace(static_cast<unsigned char>(xml[at + open.size()]))) {
      continue;
    }
    const size_t end = xml.find('>', at);
    const std::string element = xml.substr(at, end == std::string::npos ? end : end - at);
    for (const char quote : {'"', '\''}) {
      const std::string attribute = "name=" + std::string(1, quote) + value + quote;
      const size_t found = element.find(attribute);
      if (found != std::string::npos &&
          std::isspace(static_cast<unsigned char>(element[found - 1]))) {
        return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
      }
    }
  }
  return 0;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

bool IsFinite(const Eigen::Isometry3d& t) { return t.matrix().allFinite(); }

// Physical magnitudes (docs/kinematics.md): anything beyond them is a unit or typing mistake,
// and would make the kinematics lose every digit (an origin of 1e300 m turns J into rounding).
constexpr double kMaxLength = 1e3;         // [m]: origins, body sizes, prismatic limits
constexpr double kMaxAngle = 1e3;          // [rad]: revolute limits
constexpr double kMaxJointVelocity = 1e6;  // [rad/s or m/s]

bool IsPhysical(const Eigen::Isometry3d& t) {
  return IsFinite(t) && t.translation().cwiseAbs().maxCoeff() <= kMaxLength;
}

// urdfdom links hold their children by shared_ptr, so a URDF whose joints form a cycle (which
// urdfdom accepts and CollectLeaves refuses) would never be freed: on leaving, every link lets
// go of its children (found by the URDF fuzzer).
struct TreeReleaser {
  urdf::ModelInterfaceSharedPtr model;
  ~TreeReleaser() {
    if (!model) return;
    for (auto& [name, link] : model->links_) {
      if (!link) continue;
      link->child_links.clear();
      link->child_joints.clear();
    }
  }
};

struct Leaf {
  urdf::LinkConstSharedPtr link;
  urdf::LinkConstSharedPtr anchor;  // nearest ancestor reached by a moving joint (or the base)
  int fixed_steps = 0;              // fixed (or coupled) joints between anchor and leaf
  bool on_gripper = false;          // beyond a joint coupled through <mimic> (a finger)
};

// Leaves below `link`. urdfdom accepts some cyclic trees (a joint whose parent is its child):
// `visited` turns those into an error instead of endless recursion.
void CollectLeaves(const urdf::LinkConstSharedPtr& link, std::set<const urdf::Link*>* visited,
                   std::vector<Leaf>* leaves, const std::string& source) {
  if (!visited->insert(link.get()).second) {
    throw Error("the URDF's kinematic tree has a cycle through link '" + link->name + "'", source);
  }
  if (link->child_links.empty()) {
    Leaf leaf{link, link, 0, false};
    leaves->push_back(leaf);
    return;
  }
  for (const auto& child : link->child_links) CollectLeaves(child, visited, leaves, source);
}

// The <collision> (or <visual>: `element_kind`) mesh of a link, found, read and put in the link
// frame.
LinkMesh ReadLinkMesh(const urdf::Link& link, const urdf::Mesh& mesh,
                      const Eigen::Isometry3d& origin, int line, const std::string& source,
                      const GeometryOptions& options, const char* element_kind = "collision") {
  LinkMesh loaded;
  loaded.uri = mesh.filename;
  loaded.line = line;
  const std::string element = std::string("<") + element_kind + "> mesh '" + mesh.filename + "'";
  const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!scale.allFinite() || scale.cwiseAbs().minCoeff() < 1e-6 ||
      scale.cwiseAbs().maxCoeff() > 1e6) {
    throw Error(element + ": scale must be finite, 1e-6 to 1e6 in size", source, link.name, line);
  }
  std::string why;
  const std::string base_dir = std::filesystem::path(source).parent_path().string();
  loaded.path = ResolveUri(mesh.filename, base_dir, options.packages, &why);
  if (loaded.path.empty()) throw Error(element + ": " + why, source, link.name, line);
  try {
    loaded.mesh =
        std::make_shared<const TriangleMesh>(ReadMesh(loaded.path).Transformed(origin, scale));
  } catch (const Error& e) {
    throw Error(element + ": " + e.what(), source, link.name, line);
  }
  for (const Eigen::Vector3d& v : loaded.mesh->vertices) {
    if (v.cwiseAbs().maxCoeff() > kMaxLength) {
      throw Error(element + ": a vertex is more than 1e3 m from the link frame (units?)", source,
                  link.name, line);
    }
  }
  return loaded;
}

// The link's <visual> elements, for drawing. One that cannot be loaded (a missing mesh, a bad
// size, the triangle budget spent) is described in geometry->visuals_skipped, never an error:
// the robot plans the same without it.
void ReadVisuals(const urdf::Link& link, const std::string& source, const std::string& xml,
                 const GeometryOptions& options, long* triangles, LinkGeometry* geometry) {
  const int line = LineOfElement(xml, "link", link.name);
  const std::string where = " (link '" + link.name + "' at line " + std::to_string(line) + ")";
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    LinkVisual drawn;
    drawn.origin = ToIsometry(visual->origin);
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      const Eigen::Vector4d rgba(c.r, c.g, c.b, c.a);
      if (rgba.allFinite() && rgba.minCoeff() >= 0.0 && rgba.maxCoeff() <= 1.0) drawn.rgba = rgba;
    }
    const urdf::Geometry& g = *visual->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        drawn.kind = LinkVisual::Kind::kBox;
        drawn.size << d.x, d.y, d.z;
        break;
      }
      case urdf::Geometry::CYLINDER:
        drawn.kind = LinkVisual::Kind::kCylinder;
        drawn.radius = static_cast<const urdf::Cylinder&>(g).radius;
        drawn.length = static_cast<const urdf::Cylinder&>(g).length;
        break;
      case urdf::Geometry::SPHERE:
        drawn.kind = LinkVisual::Kind::kSphere;
        drawn.radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        try {
          LinkMesh loaded = ReadLinkMesh(link, mesh, drawn.origin, line, source, options, "visual");
          const long count = static_cast<long>(loaded.mesh->triangles.size());
          if (*triangles + count > options.max_visual_triangles) {
            geometry->visuals_skipped.push_back(
                "visual mesh '" + mesh.filename + "'" + where + ": over the viewer's budget of " +
                std::to_string(options.max_visual_triangles) + " triangles");
            continue;
          }
          *triangles += count;
          drawn.kind = LinkVisual::Kind::kMesh;
          drawn.mesh = loaded.mesh;
          drawn.origin = Eigen::Isometry3d::Identity();
        } catch (const Error& e) {
          geometry->visuals_skipped.push_back(e.message() + where);
          continue;
        }
        break;
      }
      default:
        geometry->visuals_skipped.push_back("a visual of an unsupported geometry type" + where);
        continue;
    }
    const double extent = std::max({drawn.size.maxCoeff(), drawn.radius, drawn.length});
    if (!IsPhysical(drawn.origin) || !std::isfinite(extent) || extent > kMaxLength ||
        drawn.size.minCoeff() < 0.0 || drawn.radius < 0.0 || drawn.length < 0.0 ||
        (drawn.kind != LinkVisual::Kind::kMesh && !(extent > 0.0))) {
      geometry->visuals_skipped.push_back("a visual of no size, or more than 1e3 m" + where);
      continue;
    }
    geometry->visuals.push_back(drawn);
  }
}

// The link's URDF collision elements as robot bodies (see CollisionPrimitive) and its meshes
// with the bodies fitted to them; elements that give none are described in geometry->skipped.
void ReadCollisions(const urdf::Link& link, const std::string& source, const std::string& xml,
                    const GeometryOptions& options, LinkGeometry* geometry) {
  std::vector<CollisionPrimitive>& bodies = geometry->collisions;
  std::vector<std::string>* skipped = &geometry->skipped;
  const int line = LineOfElement(xml, "link", link.name);
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision) continue;
    if (!collision->geometry) {
      skipped->push_back("a <collision> element without geometry (link at line " +
                         std::to_string(line) + ")");
      continue;
    }
    CollisionPrimitive body;
    body.origin = ToIsometry(collision->origin);
    const urdf::Geometry& g = *collision->geometry;
    double radius = 0.0, length = 0.0;
    switch (g.type) {
      case urdf::Geometry::SPHERE:
        radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::CYLINDER:
        radius = static_cast<const urdf::Cylinder&>(g).radius;
        length = static_cast<const urdf::Cylinder&>(g).length;
        break;
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        Eigen::Vector3d size(d.x, d.y, d.z);
        int longest = 0;
        size.maxCoeff(&longest);
        // The capsule's axis is z: turn the box's longest side onto it.
        body.origin = body.origin * Eigen::Quaterniond::FromTwoVectors(
                                        Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Unit(longest));
        length = size[longest];
        size[longest] = 0.0;
        radius = 0.5 * size.norm();
        break;
      }
      case urdf::Geometry::MESH:
        if (options.load_meshes &&
            std::find(options.ignore_links.begin(), options.ignore_links.end(), link.name) ==
                options.ignore_links.end()) {
          geometry->meshes.push_back(ReadLinkMesh(link, static_cast<const urdf::Mesh&>(g),
                                                  body.origin, line, source, options));
        } else {
          skipped->push_back("mesh '" + static_cast<const urdf::Mesh&>(g).filename +
                             "' (link at line " + std::to_string(line) + "): not loaded");
        }
        continue;
      default:
        skipped->push_back("an unsupported geometry type (link at line " + std::to_string(line) +
                           ")");
        continue;
    }
    if (!IsPhysical(body.origin) || !std::isfinite(radius) || !std::isfinite(length) ||
        radius <= 0.0 || length < 0.0 || radius > kMaxLength || length > kMaxLength) {
      throw Error(
          "collision geometry must have a positive size of at most 1e3 m, at most 1e3 m "
          "from the link frame",
          source, link.name, line);
    }
    body.shape =
        g.type == urdf::Geometry::SPHERE ? Shape::Sphere(radius) : Shape::Capsule(radius, length);
    bodies.push_back(body);
  }
  if (geometry->meshes.empty()) return;
  // One fit over all the link's meshes: housings of one link often come as several files.
  TriangleMesh all;
  for (const LinkMesh& m : geometry->meshes) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.mesh->vertices.begin(), m.mesh->vertices.end());
    for (std::array<int, 3> t : m.mesh->triangles) {
      for (int& v : t) v += offset;
      all.triangles.push_back(t);
    }
  }
  geometry->fit = FitBodies(all, options.fit);
  for (const FittedBody& fitted : geometry->fit.bodies) {
    CollisionPrimitive body;
    body.shape = fitted.shape;
    body.origin = fitted.origin;
    body.fitted = true;
    bodies.push_back(body);
  }
}

// Text urdfdom must not see: invalid UTF-8, and '%' where its messages would print it.
void CheckUrdfText(const std::string& xml, const std::string& source) {
  if (const size_t bad = FirstInvalidUtf8(xml); bad != std::string::npos) {
    throw Error("the URDF is not UTF-8 text (byte " + std::to_string(bad) + ")", source, "",
                1 + static_cast<int>(std::count(xml.begin(), xml.begin() + bad, '\n')));
  }
  if (const size_t percent = FirstLoggablePercent(xml); percent != std::string::npos) {
    throw Error(
        "'%' outside a comment or a mesh filename is refused: urdfdom's error messages would "
        "read it as a printf directive",
        source, "", 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + percent, '\n')));
  }
}

// The default tip: the unique leaf below the base. Tool frames hung off the flange by fixed
// joints (e.g. the Panda's hand TCP) do not make the choice ambiguous: among leaves that share
// the same last moving link, the one fewest fixed joints away (the flange) is chosen.
urdf::LinkConstSharedPtr DefaultTip(const urdf::ModelInterface& urdf,
                                    const urdf::LinkConstSharedPtr& base_link,
                                    const std::string& source) {
  std::vector<Leaf> leaves;
  std::set<const urdf::Link*> visited;
  CollectLeaves(base_link, &visited, &leaves, source);
  // A gripper's fingers hang off the hand by joints coupled through <mimic>: they count as
  // fixed here, so that they do not make the tip ambiguous (they are held: HeldJoint).
  std::set<std::string> coupled;
  for (const auto& [name, joint] : urdf.joints_) {
    if (joint && joint->mimic) {
      coupled.insert(name);
      coupled.insert(joint->mimic->joint_name);
    }
  }
  for (Leaf& leaf : leaves) {
    while (leaf.anchor != base_link && leaf.anchor->parent_joint &&
           (leaf.anchor->parent_joint->type == urdf::Joint::FIXED ||
            coupled.count(leaf.anchor->parent_joint->name)) &&
           leaf.anchor->getParent()) {
      leaf.on_gripper = leaf.on_gripper || coupled.count(leaf.anchor->parent_joint->name) > 0;
      leaf.anchor = leaf.anchor->getParent();
      ++leaf.fixed_steps;
    }
  }
  // A finger is never the tip while another leaf (the TCP, the flange) could be.
  if (std::any_of(leaves.begin(), leaves.end(), [](const Leaf& l) { return !l.on_gripper; })) {
    leaves.erase(
        std::remove_if(leaves.begin(), leaves.end(), [](const Leaf& l) { return l.on_gripper; }),
        leaves.end());
  }
  bool one_anchor = true;
  const Leaf* nearest = &leaves.front();
  int nearest_count = 0;
  for (const Leaf& leaf : leaves) {
    one_anchor = one_anchor && leaf.anchor == leaves.front().anchor;
    if (leaf.fixed_steps < nearest->fixed_steps) {
      nearest = &leaf;
      nearest_count = 0;
    }
    if (leaf.fixed_steps == nearest->fixed_steps) ++nearest_count;
  }
  if (!one_anchor || nearest_count != 1) {
    std::string names;
    for (const Leaf& leaf : leaves) names += (names.empty() ? "" : ", ") + leaf.link->name;
    throw Error("the tip link is ambiguous (leaf links: " + names + "); give it explicitly", source,
                "tip");
  }
  return nearest->link;
}

// The links from the base down to the tip (the walk goes up from the tip), each once.
std::vector<urdf::LinkConstSharedPtr> ChainFromBase(const std::string& xml,
                                                    const urdf::LinkConstSharedPtr& base_link,
                                                    const urdf::LinkConstSharedPtr& tip_link,
                                                    const std::string& source,
                                                    std::set<const urdf::Link*>* on_chain_out) {
  std::set<const urdf::Link*>& on_chain = *on_chain_out;
  std::vector<urdf::LinkConstSharedPtr> chain;  // base ... tip
  for (urdf::LinkConstSharedPtr link = tip_link; link; link = link->getParent()) {
    if (!on_chain.insert(link.get()).second) {
      throw Error("the URDF's kinematic tree has a cycle through link '" + link->name + "'", source,
                  "tip");
    }
    chain.insert(chain.begin(), link);
    if (link == base_link) break;
  }
  if (chain.front() != base_link) {
    throw Error(
        "tip link '" + tip_link->name + "' is not below base link '" + base_link->name + "'",
        source, "tip", LineOfElement(xml, "link", tip_link->name));
  }

  return chain;
}

// A moving joint of the chain, its type, axis and limits checked; `origin` is its pose after
// the previous moving joint.
Joint ReadJoint(const urdf::Joint& uj, const Eigen::Isometry3d& since_last_joint,
                const std::string& source, int line) {
  Joint joint;
  joint.name = uj.name;
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      joint.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      joint.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      joint.type = JointType::kPrismatic;
      break;
    case urdf::Joint::FLOATING:
      throw Error("floating joints are not supported on the chain", source, uj.name, line);
    case urdf::Joint::PLANAR:
      throw Error("planar joints are not supported on the chain", source, uj.name, line);
    default:
      throw Error("unknown joint type", source, uj.name, line);
  }
  joint.origin = since_last_joint;
  joint.axis << uj.axis.x, uj.axis.y, uj.axis.z;
  const double axis_norm = joint.axis.norm();
  if (!std::isfinite(axis_norm) || axis_norm < 1e-9) {
    throw Error("joint axis must be a finite non-zero vector", source, uj.name, line);
  }
  joint.axis /= axis_norm;

  constexpr double kInf = std::numeric_limits<double>::infinity();
  joint.lower = -kInf;
  joint.upper = kInf;
  joint.max_velocity = kInf;
  if (uj.limits) {
    const double velocity = uj.limits->velocity;
    if (!std::isfinite(velocity) || velocity <= 0.0 || velocity > kMaxJointVelocity) {
      throw Error("joint velocity limit must be a positive number of at most 1e6", source, uj.name,
                  line);
    }
    joint.max_velocity = velocity;
    if (joint.has_position_limits()) {
      joint.lower = uj.limits->lower;
      joint.upper = uj.limits->upper;
      const double bound = joint.is_revolute() ? kMaxAngle : kMaxLength;
      if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper ||
          std::abs(joint.lower) > bound || std::abs(joint.upper) > bound) {
        throw Error(
            "joint position limits must be finite with lower <= upper, within ±1e3 "
            "(rad or m)",
            source, uj.name, line);
      }
    }
  } else if (joint.has_position_limits()) {
    throw Error("revolute and prismatic joints need a <limit> element", source, uj.name, line);
  }
  return joint;
}

// Where a movable joint off the chain is held: the position given (robot.fixed_joints), else
// its zero, or the limit nearest zero.
double HeldPosition(const urdf::Joint& joint,
                    const std::vector<std::pair<std::string, double>>& given, bool* was_given) {
  for (const auto& [name, position] : given) {
    if (name == joint.name) {
      *was_given = true;
      return position;
    }
  }
  *was_given = false;
  if (!joint.limits || joint.type == urdf::Joint::CONTINUOUS) return 0.0;
  return std::clamp(0.0, joint.limits->lower, std::max(joint.limits->lower, joint.limits->upper));
}

// The motion of a held joint off the chain (a mimic follows the joint it mimics), recorded in
// *held.
Eigen::Isometry3d HeldMotion(const urdf::ModelInterface& urdf, const urdf::JointSharedPtr& uj,
                             const std::vector<std::pair<std::string, double>>& given,
                             const std::string& source, int line, HeldJoint* held_out) {
  HeldJoint& held = *held_out;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  const urdf::Joint* source_joint = uj.get();
  double scale = 1.0, shift = 0.0;
  if (uj->mimic) {  // a mimic finger follows the joint it mimics, held at its position
    const urdf::JointConstSharedPtr mimicked = urdf.getJoint(uj->mimic->joint_name);
    if (mimicked) source_joint = mimicked.get();
    scale = uj->mimic->multiplier;
    shift = uj->mimic->offset;
  }
  held.position = scale * HeldPosition(*source_joint, given, &held.given) + shift;
  if (uj->mimic) held.given = false;
  if (!std::isfinite(held.position)) held.position = 0.0;
  const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
  if (uj->type == urdf::Joint::REVOLUTE || uj->type == urdf::Joint::CONTINUOUS) {
    if (axis.norm() < 1e-9) {
      throw Error("joint axis must be a finite non-zero vector", source, uj->name, line);
    }
    motion.linear() = Eigen::AngleAxisd(held.position, axis.normalized()).toRotationMatrix();
  } else if (uj->type == urdf::Joint::PRISMATIC) {
    if (axis.norm() < 1e-9) {
      throw Error("joint axis must be a finite non-zero vector", source, uj->name, line);
    }
    motion.translation() = held.position * axis.normalized();
  }  // floating and planar joints off the chain are held at their origin
  return motion;
}

// Every joint robot.fixed_joints names is a movable joint off the chain, held within its limits.
void CheckGivenHeldJoints(const urdf::ModelInterface& urdf,
                          const std::vector<std::pair<std::string, double>>& given,
                          const std::vector<HeldJoint>& held_joints,
                          const urdf::LinkConstSharedPtr& base_link,
                          const urdf::LinkConstSharedPtr& tip_link, const std::string& source) {
  for (const std::pair<std::string, double>& entry : given) {
    const std::string& name = entry.first;
    const double position = entry.second;
    const auto held = std::find_if(held_joints.begin(), held_joints.end(),
                                   [&](const HeldJoint& h) { return h.name == name; });
    const urdf::JointConstSharedPtr joint = urdf.getJoint(name);
    if (held == held_joints.end() || !held->given) {
      throw Error("'" + name + "' is not a movable joint off the chain from '" + base_link->name +
                      "' to '" + tip_link->name + "'" +
                      (joint && joint->mimic
                           ? " (it mimics '" + joint->mimic->joint_name + "': give that one)"
                           : ""),
                  source, "fixed_joints");
    }
    if (joint->limits && joint->type != urdf::Joint::CONTINUOUS &&
        !(position >= joint->limits->lower && position <= joint->limits->upper)) {
      throw Error("'" + name + "' held at " + std::to_string(position) + ", outside its limits [" +
                      std::to_string(joint->limits->lower) + ", " +
                      std::to_string(joint->limits->upper) + "]",
                  source, "fixed_joints");
    }
  }
}

}  // namespace

RobotModel RobotModel::FromUrdfFile(const std::string& path, const std::string& base,
                                    const std::string& tip, const GeometryOptions& geometry) {
  return FromUrdfString(ReadTextFile(path, "URDF"), base, tip, path, geometry);
}

RobotModel RobotModel::FromUrdfString(const std::string& xml, const std::string& base,
                                      const std::string& tip, const std::string& source,
                                      const GeometryOptions& geometry_options) {
  CheckUrdfText(xml, source);
  std::string parse_error;
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(xml, &parse_error);
  const TreeReleaser release_tree{urdf};
  if (!urdf || !urdf->getRoot()) {
    throw Error("invalid URDF" + (parse_error.empty() ? std::string() : ": " + parse_error),
                source);
  }

  // Base link.
  urdf::LinkConstSharedPtr base_link = urdf->getRoot();
  if (!base.empty()) {
    base_link = urdf->getLink(base);
    if (!base_link) throw Error("no link named '" + base + "' in the URDF", source, "base");
  }

  // Tip link: given, or the default (DefaultTip).
  urdf::LinkConstSharedPtr tip_link;
  if (!tip.empty()) {
    tip_link = urdf->getLink(tip);
    if (!tip_link) throw Error("no link named '" + tip + "' in the URDF", source, "tip");
  } else {
    tip_link = DefaultTip(*urdf, base_link, source);
  }

  std::set<const urdf::Link*> on_chain;
  const std::vector<urdf::LinkConstSharedPtr> chain =
      ChainFromBase(xml, base_link, tip_link, source, &on_chain);

  RobotModel model;
  model.name_ = urdf->getName();
  long visual_triangles = 0;  // the visual meshes' share of GeometryOptions::max_visual_triangles
  auto add_link = [&](const urdf::Link& link, int joint, const Eigen::Isometry3d& offset) {
    model.links_.push_back(Link{link.name, joint, offset});
    LinkGeometry geometry;
    ReadCollisions(link, source, xml, geometry_options, &geometry);
    if (geometry_options.load_visuals) {
      ReadVisuals(link, source, xml, geometry_options, &visual_triangles, &geometry);
    }
    model.geometry_.links.push_back(std::move(geometry));
  };
  add_link(*base_link, -1, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d since_last_joint = Eigen::Isometry3d::Identity();
  for (size_t i = 1; i < chain.size(); ++i) {
    const urdf::JointConstSharedPtr& uj = chain[i]->parent_joint;
    const int line = LineOfElement(xml, "joint", uj->name);
    const Eigen::Isometry3d origin = ToIsometry(uj->parent_to_joint_origin_transform);
    if (!IsPhysical(origin)) {
      throw Error("joint origin must be finite, at most 1e3 m from the parent frame", source,
                  uj->name, line);
    }
    if (uj->mimic) {
      throw Error("mimic joints are not supported on the chain", source, uj->name, line);
    }
    since_last_joint = since_last_joint * origin;
    if (uj->type == urdf::Joint::FIXED) {
      add_link(*chain[i], model.num_joints() - 1, since_last_joint);
      continue;
    }
    const Joint joint = ReadJoint(*uj, since_last_joint, source, line);
    if (model.num_joints() == kMaxJoints) {
      throw Error("the chain has more than " + std::to_string(kMaxJoints) + " moving joints",
                  source, uj->name, line);
    }
    model.joints_.push_back(joint);
    since_last_joint = Eigen::Isometry3d::Identity();
    add_link(*chain[i], model.num_joints() - 1, since_last_joint);
  }
  if (model.joints_.empty()) {
    throw Error(
        "the chain from '" + base_link->name + "' to '" + tip_link->name + "' has no moving joint",
        source, "tip");
  }
  model.tip_index_ = static_cast<int>(model.links_.size()) - 1;

  // Links off the chain (a hand beyond the tip, fingers, a camera mount) move with the chain
  // link they hang from; movable joints among them are held (HeldJoint).
  const std::vector<std::pair<std::string, double>>& given = geometry_options.held_positions;
  std::set<const urdf::Link*> placed(on_chain);
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> parents;  // (link, index in links_)
  for (size_t i = 0; i < chain.size(); ++i) parents.emplace_back(chain[i], static_cast<int>(i));
  for (size_t p = 0; p < parents.size(); ++p) {
    const urdf::Link& parent = *parents[p].first;
    const Link carried_by = model.links_[parents[p].second];
    for (const urdf::JointSharedPtr& uj : parent.child_joints) {
      if (!uj) continue;
      const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
      if (!child || on_chain.count(child.get())) continue;
      if (!placed.insert(child.get()).second) {
        throw Error("the URDF's kinematic tree has a cycle through link '" + child->name + "'",
                    source);
      }
      const int line = LineOfElement(xml, "joint", uj->name);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (uj->type != urdf::Joint::FIXED) {
        HeldJoint held;
        held.name = uj->name;
        motion = HeldMotion(*urdf, uj, given, source, line, &held);
        model.held_joints_.push_back(held);
      }
      const Eigen::Isometry3d offset =
          carried_by.offset * ToIsometry(uj->parent_to_joint_origin_transform) * motion;
      if (!IsPhysical(offset)) {
        throw Error("joint origin must be finite, at most 1e3 m from the parent frame", source,
                    uj->name, line);
      }
      add_link(*child, carried_by.joint, offset);
      model.links_.back().on_chain = false;
      parents.emplace_back(child, static_cast<int>(model.links_.size()) - 1);
    }
  }
  CheckGivenHeldJoints(*urdf, given, model.held_joints_, base_link, tip_link, source);
  return model;
}

std::vector<std::string> RobotModel::joint_names() const {
  std::vector<std::string> names;
  for (const Joint& joint : joints_) names.push_back(joint.name);
  return names;
}

int RobotModel::LinkIndex(const std::string& link_name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

bool RobotModel::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_joints()) return false;
  constexpr double kTolerance = 1e-12;
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= joints_[i].lower - kTolerance && q[i] <= joints_[i].upper + kTolerance)) {
      return false;
    }
  }
  return true;
}

}  // namespace manipopt
