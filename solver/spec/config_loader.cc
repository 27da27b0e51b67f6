// The YAML loader: ProblemSpec::Serialize read by a YAML archive (types, unknown keys, lines);
// ranges and the checks among fields in ProblemSpec::Validate, whose key paths are mapped back
// to lines.
#include <manipopt/solver/spec/config_loader.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/resource_locator.h>
#include <manipopt/kinematics/robot_cache.h>
#include <manipopt/kinematics/srdf.h>
#include <manipopt/solver/spec/archive.h>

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

// Where the config came from: errors name its file and line, or the override that set a key.
struct Source {
  std::string name, base_dir;
  std::vector<std::string> overridden;

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    // A key set (or created) by an override, or inside or above one, has no line in the file.
    for (const std::string& path : overridden) {
      if (key == path || key.rfind(path + ".", 0) == 0 || path.rfind(key + ".", 0) == 0) {
        throw Error(message, kOverrideSource, key);
      }
    }
    const int line = node.IsDefined() && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
    throw Error(message, name, key, line);
  }
};

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// The node at a key path, or the deepest existing ancestor (for lines of missing keys).
// (yaml-cpp's Node assignment writes through to the referenced node; reset() rebinds.)
YAML::Node Find(const YAML::Node& root, const std::string& path) {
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

}  // namespace

struct ConfigNode::Impl {
  YAML::Node node;  // null for a missing key
  bool exists = false;
  YAML::Node anchor;  // the nearest node that exists: its line is the error's
  std::string key;
  std::shared_ptr<const Source> source;
  // A section's shorthand (`initialization: planner`): the one key of a mapping made from a
  // scalar, whose errors name the section's key.
  const char* shorthand = nullptr;
};

namespace {

ConfigNode MakeNode(const YAML::Node& node, bool exists, const YAML::Node& anchor, std::string key,
                    std::shared_ptr<const Source> source, const char* shorthand = nullptr) {
  auto impl = std::make_shared<ConfigNode::Impl>();
  impl->node.reset(node);
  impl->exists = exists;
  impl->shorthand = shorthand;
  impl->anchor.reset(exists ? node : anchor);
  impl->key = std::move(key);
  impl->source = std::move(source);
  return ConfigNode(std::move(impl));
}

}  // namespace

const std::string& ConfigNode::key() const { return impl_->key; }
bool ConfigNode::IsMap() const { return impl_->node.IsMap(); }
bool ConfigNode::IsList() const { return impl_->node.IsSequence(); }
bool ConfigNode::IsScalar() const { return impl_->node.IsScalar(); }
bool ConfigNode::Is(const char* word) const { return IsScalar() && impl_->node.Scalar() == word; }
bool ConfigNode::Has(const std::string& name) const {
  return impl_->node.IsMap() && impl_->node[name];
}
size_t ConfigNode::size() const { return IsList() || IsMap() ? impl_->node.size() : 0; }

ConfigNode ConfigNode::operator[](const std::string& name) const {
  YAML::Node child;
  const bool exists = Has(name);
  if (exists) child = impl_->node[name];
  const bool alias = impl_->shorthand && name == impl_->shorthand;
  return MakeNode(child, exists, impl_->anchor, alias ? impl_->key : Join(impl_->key, name),
                  impl_->source);
}

ConfigNode ConfigNode::operator[](size_t index) const {
  YAML::Node child;
  const bool exists = IsList() && index < impl_->node.size();
  if (exists) child = impl_->node[index];
  return MakeNode(child, exists, impl_->anchor, Join(impl_->key, std::to_string(index)),
                  impl_->source);
}

ConfigNode ConfigNode::AsMapOf(const char* name) const {
  YAML::Node map(YAML::NodeType::Map);
  map[name] = impl_->node;
  return MakeNode(map, true, impl_->anchor, impl_->key, impl_->source, name);
}

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> names;
  if (!IsMap()) return names;
  for (const auto& entry : impl_->node) {
    if (!entry.first.IsScalar()) Fail("keys must be plain names");
    names.push_back(entry.first.Scalar());
  }
  return names;
}

void ConfigNode::Fail(const std::string& message) const {
  impl_->source->Fail(impl_->anchor, impl_->key, message);
}

void ConfigNode::Fail(const std::string& name, const std::string& message) const {
  (*this)[name].Fail(message);
}

bool ConfigNode::IsNumber() const {
  double value = 0.0;
  return IsScalar() && YAML::convert<double>::decode(impl_->node, value);
}

double ConfigNode::Number() const {
  double value = 0.0;
  if (!IsScalar() || !YAML::convert<double>::decode(impl_->node, value)) Fail("must be a number");
  if (!std::isfinite(value)) Fail("must be a finite number");
  return value;
}

long ConfigNode::Integer() const {
  const double value = Number();
  if (value != std::floor(value) || std::abs(value) > 1e9) Fail("must be an integer");
  return static_cast<long>(value);
}

bool ConfigNode::Bool() const {
  bool value = false;
  if (!IsScalar() || !YAML::convert<bool>::decode(impl_->node, value)) {
    Fail("must be true or false");
  }
  return value;
}

std::string ConfigNode::Text() const {
  if (!IsScalar()) Fail("must be a string");
  return impl_->node.Scalar();
}

std::string ConfigNode::Path() const {
  const std::string path = Text();
  const std::string& base_dir = impl_->source->base_dir;
  if (path.empty() || path[0] == '/' || base_dir.empty() || path.find("://") != std::string::npos) {
    return path;  // absolute, or a URI (package://, file://) resolved where it is used
  }
  return base_dir + "/" + path;
}

Eigen::VectorXd ConfigNode::Vector() const {
  if (!IsList()) Fail("must be a list of numbers");
  Eigen::VectorXd v(static_cast<Eigen::Index>(size()));
  for (size_t i = 0; i < size(); ++i) v[static_cast<Eigen::Index>(i)] = (*this)[i].Number();
  return v;
}

Eigen::VectorXd ConfigNode::Vector(int count, const std::string& message) const {
  const Eigen::VectorXd v = Vector();
  if (v.size() != count) Fail(message);
  return v;
}

void ConfigNode::RefuseKeysBeyond(const std::vector<std::string>& allowed) const {
  if (!IsMap()) Fail("must be a mapping of keys to values");
  std::set<std::string> seen;
  for (const auto& entry : impl_->node) {
    if (!entry.first.IsScalar()) Fail("keys must be plain names");
    const std::string key = entry.first.Scalar();
    // The key's own node: a key given twice is named at its second line.
    const ConfigNode named =
        MakeNode(entry.first, true, impl_->anchor, Join(impl_->key, key), impl_->source);
    if (!seen.insert(key).second) named.Fail("key given twice");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      named.Fail("unknown key (allowed here: " + list + ")");
    }
  }
}

Eigen::MatrixXd ConfigNode::Matrix() const {
  if (!IsList() || size() == 0) Fail("must be a list of rows");
  const Eigen::VectorXd first = (*this)[size_t{0}].Vector();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(size()), first.size());
  for (size_t r = 0; r < size(); ++r) {
    const Eigen::VectorXd row = (*this)[r].Vector();
    if (row.size() != first.size()) (*this)[r].Fail("rows must all have the same length");
    m.row(static_cast<Eigen::Index>(r)) = row.transpose();
  }
  return m;
}

namespace {

// The names a section's Serialize declares, without reading anything.
class KeyNames final : public Archive {
 public:
  std::vector<std::string> names;

  void Visit(const Field& f, bool*) override { Add(f); }
  void Visit(const Field& f, double*) override { Add(f); }
  void Visit(const Field& f, long*) override { Add(f); }
  void Visit(const Field& f, std::string*) override { Add(f); }
  void Visit(const Field& f, std::optional<double>*) override { Add(f); }
  void Visit(const Field& f, Eigen::VectorXd*) override { Add(f); }
  void Visit(const Field& f, std::vector<std::string>*) override { Add(f); }
  void Section(const Field& f, const std::function<void(Archive*)>&) override { Add(f); }
  void Key(const Field& f) override { Add(f); }

 protected:
  void VisitChoice(const Field& f, int*, const std::vector<const char*>&) override { Add(f); }
  void ListOf(const Field& f, size_t, const std::function<void(size_t)>&,
              const std::function<void(size_t, Archive*)>&) override {
    Add(f);
  }

 private:
  void Add(const Field& f) { names.push_back(f.name); }
};

// The YAML reader: each field from its section's mapping, with its type checked; unknown keys
// and keys given twice are refused. Ranges are the range check's (ValidateRanges).
class YamlReader final : public Archive {
 public:
  void ReadSection(const ConfigNode& node, const std::function<void(Archive*)>& serialize) {
    KeyNames allowed;
    serialize(&allowed);
    node.RefuseKeysBeyond(allowed.names);
    maps_.push_back(node);
    hooks_.emplace_back();
    serialize(this);
    const std::vector<std::function<void(const ConfigNode&)>> hooks = std::move(hooks_.back());
    hooks_.pop_back();
    for (const auto& hook : hooks) hook(node);
    maps_.pop_back();
  }

  void Visit(const Field& f, bool* value) override {
    if (const auto node = Value(f)) *value = node->Bool();
  }
  void Visit(const Field& f, double* value) override {
    if (const auto node = Value(f)) *value = Number(f, *node);
  }
  void Visit(const Field& f, long* value) override {
    if (const auto node = Value(f)) *value = node->Integer();
  }
  void Visit(const Field& f, std::string* value) override {
    if (const auto node = Value(f)) *value = f.file_path ? node->Path() : node->Text();
  }
  void Visit(const Field& f, std::optional<double>* value) override {
    if (Keyword(f)) value->reset();
    if (const auto node = Value(f)) *value = Number(f, *node);
  }
  void Visit(const Field& f, Eigen::VectorXd* value) override {
    const auto node = Value(f);
    if (!node) return;
    *value = f.broadcast && node->IsScalar() ? Eigen::VectorXd::Constant(1, node->Number())
                                             : node->Vector();
  }
  void Visit(const Field& f, std::vector<std::string>* value) override {
    const auto node = Value(f);
    if (!node) return;
    if (!node->IsList())
      node->Fail(f.expect ? std::string("must be ") + f.expect : "must be a list");
    for (size_t i = 0; i < node->size(); ++i) {
      value->push_back(f.file_path ? (*node)[i].Path() : (*node)[i].Text());
    }
  }
  void Section(const Field& f, const std::function<void(Archive*)>& serialize) override {
    const ConfigNode& map = maps_.back();
    if (!map.Has(f.name)) {
      if (f.required) map.Fail(f.name, "is required");
      return;
    }
    if (f.given) *f.given = true;
    const ConfigNode node = map[f.name];
    ReadSection(f.shorthand && !node.IsMap() ? node.AsMapOf(f.shorthand) : node, serialize);
  }
  void Key(const Field&) override {}
  void Read(const std::function<void(const ConfigNode&)>& read) override {
    hooks_.back().push_back(read);
  }

 protected:
  void VisitChoice(const Field& f, int* index, const std::vector<const char*>& words) override {
    const auto node = Value(f);
    if (!node) return;
    const std::string text = node->Text();
    for (size_t i = 0; i < words.size(); ++i) {
      if (text == words[i]) {
        *index = static_cast<int>(i);
        return;
      }
    }
    std::string list;
    for (size_t i = 0; i < words.size(); ++i) {
      list += std::string(i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
    }
    node->Fail("must be " + list);
  }
  void ListOf(const Field& f, size_t, const std::function<void(size_t)>& resize,
              const std::function<void(size_t, Archive*)>& item) override {
    const auto node = Value(f);
    if (!node) return;
    if (!node->IsList()) node->Fail("must be a list");
    resize(node->size());
    for (size_t k = 0; k < node->size(); ++k) {
      ReadSection((*node)[k], [&](Archive* a) { item(k, a); });
    }
  }

 private:
  // The field's node when it gives a value (not its keyword); nothing when absent.
  std::optional<ConfigNode> Value(const Field& f) {
    const ConfigNode& map = maps_.back();
    if (!map.Has(f.name)) {
      if (f.required) map.Fail(f.name, "is required");
      return std::nullopt;
    }
    if (Keyword(f)) return std::nullopt;
    if (f.given) *f.given = true;
    const ConfigNode node = map[f.name];
    if (f.named && node.IsScalar() && !node.IsNumber()) {
      *f.named = node.Text();
      return std::nullopt;
    }
    return node;
  }
  bool Keyword(const Field& f) {
    const ConfigNode& map = maps_.back();
    if (!f.keyword || !map.Has(f.name) || !map[f.name].Is(f.keyword)) return false;
    if (f.keyword_given) *f.keyword_given = true;
    return true;
  }
  // With Field::expect, a value of the wrong type is told what the field takes.
  static double Number(const Field& f, const ConfigNode& node) {
    if (f.expect && !node.IsNumber()) node.Fail(std::string("must be ") + f.expect);
    return node.Number();
  }

  std::vector<ConfigNode> maps_;
  std::vector<std::vector<std::function<void(const ConfigNode&)>>> hooks_;
};

ProblemSpec Read(const YAML::Node& root, const std::shared_ptr<const Source>& source) {
  ProblemSpec spec;
  YamlReader reader;
  reader.ReadSection(MakeNode(root, true, root, "", source),
                     [&](Archive* a) { spec.Serialize(a); });
  return spec;
}

// The config text as a YAML tree; a syntax error names the source and line.
YAML::Node ParseYaml(const std::string& yaml_text, const std::string& source) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error("invalid YAML: " + e.msg, source, "", e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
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

}  // namespace

// A robot file's path: a package:// URI found as the URDF's meshes are, else the path itself.
std::string ResolveRobotFile(const std::string& path, const ProblemSpec& spec,
                             const std::vector<std::string>& package_paths) {
  if (path.rfind("package://", 0) != 0) return path;
  std::string why;
  const std::string found =
      ResolveUri(path, "", GeometryOptionsFor(spec, package_paths).packages, &why);
  if (found.empty()) throw Error(why);
  return found;
}

// robot.srdf, read, and robot.group's chain as the base and tip (none without robot.srdf).
std::optional<Srdf> ReadSrdf(const YAML::Node& root, const Source& origin,
                             const std::vector<std::string>& package_paths, ProblemSpec* spec) {
  RobotSpec& robot = spec->robot;
  const bool named = !spec->start.position_name.empty() || !spec->goal.position_name.empty();
  if (robot.srdf.empty()) {
    if (!robot.group.empty())
      origin.Fail(Find(root, "robot.group"), "robot.group", "needs robot.srdf");
    if (named) {
      const std::string key =
          spec->start.position_name.empty() ? "goal.position" : "start.position";
      origin.Fail(Find(root, key), key,
                  "must be a list of numbers (a named state needs robot.srdf and robot.group)");
    }
    return std::nullopt;
  }
  std::optional<Srdf> srdf;
  try {
    srdf = Srdf::FromFile(ResolveRobotFile(robot.srdf, *spec, package_paths));
  } catch (const Error& e) {
    origin.Fail(Find(root, "robot.srdf"), "robot.srdf", e.what());
  }
  if (robot.group.empty()) {
    if (named) {
      const std::string key =
          spec->start.position_name.empty() ? "goal.position" : "start.position";
      origin.Fail(Find(root, key), key, "a named state needs robot.group (its group)");
    }
    return srdf;
  }
  if (!robot.base.empty() || !robot.tip.empty()) {
    origin.Fail(Find(root, "robot.group"), "robot.group",
                "gives the base and tip: leave out robot.base and robot.tip");
  }
  try {
    const auto [base, tip] =
        GroupChain(*srdf, robot.group, ReadTextFile(robot.urdf, "URDF"), robot.urdf);
    robot.base = base;
    robot.tip = tip;
  } catch (const Error& e) {
    origin.Fail(Find(root, "robot.group"), "robot.group", e.what());
  }
  return srdf;
}

// start.position and goal.position given as group_state names: the state's value of each joint
// of the chain.
void NamedPositions(const YAML::Node& root, const Source& origin, const Srdf& srdf,
                    const RobotModel& robot, ProblemSpec* spec) {
  for (auto [boundary, key] :
       {std::pair(&spec->start, "start.position"), std::pair(&spec->goal, "goal.position")}) {
    if (boundary->position_name.empty()) continue;
    const SrdfState* state = srdf.State(spec->robot.group, boundary->position_name);
    if (!state) {
      std::string known;
      for (const SrdfState& s : srdf.states) {
        if (s.group == spec->robot.group) known += (known.empty() ? "" : ", ") + s.name;
      }
      origin.Fail(Find(root, key), key,
                  "no group_state '" + boundary->position_name + "' of group '" +
                      spec->robot.group + "' in " + srdf.source +
                      " (its states: " + (known.empty() ? "none" : known) + ")");
    }
    boundary->position.resize(robot.num_joints());
    for (int j = 0; j < robot.num_joints(); ++j) {
      const std::string& joint = robot.joints()[j].name;
      const auto value = std::find_if(state->values.begin(), state->values.end(),
                                      [&](const auto& v) { return v.first == joint; });
      if (value == state->values.end()) {
        origin.Fail(Find(root, key), key,
                    srdf.source + ":" + std::to_string(state->line) + ": group_state '" +
                        state->name + "' gives no value for joint '" + joint + "'");
      }
      boundary->position[j] = value->second;
    }
  }
}

LoadedProblem LoadProblemFromString(const std::string& yaml_text, const std::string& source,
                                    const std::string& base_dir,
                                    const std::vector<std::string>& overrides,
                                    const std::vector<std::string>& package_paths) {
  YAML::Node root = ParseYaml(yaml_text, source);
  if (!root.IsDefined() || root.IsNull()) throw Error("the config is empty", source);
  if (!root.IsMap()) throw Error("the config must be a mapping of keys to values", source);

  auto origin = std::make_shared<Source>();
  origin->name = source;
  origin->base_dir = base_dir;
  for (const std::string& assignment : overrides) {
    ApplyOverride(root, assignment, &origin->overridden);
  }

  LoadedProblem loaded;
  loaded.source = source;
  loaded.yaml_text = yaml_text;
  loaded.overrides = overrides;
  try {
    loaded.spec = Read(root, origin);
  } catch (const YAML::Exception& e) {  // conversions are checked above; this is a safety net
    throw Error("unexpected YAML structure: " + e.msg, source, "",
                e.mark.line >= 0 ? e.mark.line + 1 : 0);
  }
  try {
    loaded.spec.robot.urdf = ResolveRobotFile(loaded.spec.robot.urdf, loaded.spec, package_paths);
  } catch (const Error& e) {
    origin->Fail(Find(root, "robot.urdf"), "robot.urdf", e.what());
  }
  const std::optional<Srdf> srdf = ReadSrdf(root, *origin, package_paths, &loaded.spec);
  try {
    loaded.robot = LoadSharedRobot(loaded.spec.robot.urdf, loaded.spec.robot.base,
                                   loaded.spec.robot.tip, loaded.spec.robot.fixed_joints);
    loaded.geometry = LoadSharedGeometry(loaded.spec.robot.urdf, *loaded.robot,
                                         GeometryOptionsFor(loaded.spec, package_paths));
  } catch (const Error& e) {
    const std::string key = e.key() == "base" || e.key() == "tip" || e.key() == "fixed_joints"
                                ? "robot." + e.key()
                                : "robot.urdf";
    origin->Fail(Find(root, key), key, e.what());
  }
  if (srdf) NamedPositions(root, *origin, *srdf, *loaded.robot, &loaded.spec);
  try {
    loaded.spec.Validate(*loaded.robot, *loaded.geometry);
  } catch (const Error& e) {
    origin->Fail(Find(root, e.key()), e.key(), e.message());
  }
  return loaded;
}

std::string ApplyOverrides(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides) {
  YAML::Node root = ParseYaml(yaml_text, source);
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  std::vector<std::string> overridden;
  for (const std::string& assignment : overrides) ApplyOverride(root, assignment, &overridden);
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

Error LocateError(const LoadedProblem& problem, const Error& error) {
  if (!error.file().empty() || error.key().empty() || problem.source.empty()) return error;
  try {
    YAML::Node root = YAML::Load(problem.yaml_text);
    Source origin;
    origin.name = problem.source;
    for (const std::string& assignment : problem.overrides) {
      ApplyOverride(root, assignment, &origin.overridden);
    }
    origin.Fail(Find(root, error.key()), error.key(), error.message());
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
