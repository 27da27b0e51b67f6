// The config schema: ProblemSpec::Serialize visited by an archive that writes one row per key,
// in the order of docs/config.md's key table (which is generated from it: `manipopt keys`).
#include <manipopt/solver/spec/config_schema.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <manipopt/solver/spec/archive.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {
namespace {

// The shortest text that reads back as `value`.
std::string ShortestNumber(double value) {
  char text[32];
  // At least the integer part's digits: 10 is "10", not "1e+01".
  const double magnitude = std::abs(value);
  const int whole = magnitude >= 1.0 && std::isfinite(magnitude)
                        ? static_cast<int>(std::floor(std::log10(magnitude))) + 1
                        : 1;
  for (int digits = std::min(whole, 17); digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

// A default as the docs write it: powers of ten and their small multiples as "1e5", "3e-4".
std::string DocsNumber(double value) {
  if (value != 0.0 && std::isfinite(value)) {
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const double mantissa = value / std::pow(10.0, exponent);
    if (std::abs(exponent) >= 3 && std::abs(mantissa - std::round(mantissa)) < 1e-9) {
      return std::to_string(static_cast<long>(std::round(mantissa))) + "e" +
             std::to_string(exponent);
    }
  }
  return ShortestNumber(value);
}

std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

// One row per key, with the default-constructed member's value as its default.
class SchemaArchive final : public Archive {
 public:
  std::vector<ConfigKey> keys;

  void Visit(const Field& f, bool* v) override {
    Leaf(f, *v ? "true" : "false", *v ? "true" : "false");
  }
  void Visit(const Field& f, double* v) override { Leaf(f, DocsNumber(*v), ShortestNumber(*v)); }
  void Visit(const Field& f, long* v) override { Leaf(f, std::to_string(*v), std::to_string(*v)); }
  void Visit(const Field& f, std::string* v) override {
    Leaf(f, v->empty() ? "—" : *v, v->empty() ? "null" : Quoted(*v));
  }
  void Visit(const Field& f, std::optional<double>* v) override {
    if (*v) return Leaf(f, DocsNumber(**v), ShortestNumber(**v));
    Keyword(f);
  }
  void Visit(const Field& f, Eigen::VectorXd* v) override {
    if (v->size() == 0) return Leaf(f, "none", "null");  // no plain value: the docs say
    std::string text;
    for (Eigen::Index i = 0; i < v->size(); ++i) text += (i ? ", " : "") + ShortestNumber((*v)[i]);
    Leaf(f, "[" + text + "]", "[" + text + "]");
  }
  void Visit(const Field& f, std::vector<std::string>* v) override {
    std::string text;
    for (const std::string& s : *v) text += (text.empty() ? "" : ", ") + Quoted(s);
    Leaf(f, v->empty() ? "[]" : "[" + text + "]", "[" + text + "]");
  }
  void Section(const Field& f, const std::function<void(Archive*)>& serialize) override {
    Row(f, f.default_text, ConfigKey::Kind::kSection);
    path_.push_back(f.name);
    if (f.same_as) {
      ConfigKey all(Path("*"), "", "the same for the last support state", ConfigKey::Kind::kSameAs,
                    f.same_as);
      keys.push_back(all);
      same_as_.push_back(f.same_as);
    }
    serialize(this);
    if (f.same_as) same_as_.pop_back();
    path_.pop_back();
  }
  void Key(const Field& f) override { Leaf(f, "—", "null"); }

 protected:
  void VisitChoice(const Field& f, int* index, const std::vector<const char*>& words) override {
    if (*index < 0) return Leaf(f, "none", "null");
    const std::string word = words[static_cast<size_t>(*index)];
    Leaf(f, "`" + word + "`", Quoted(word));
  }
  void ListOf(const Field& f, size_t size, const std::function<void(size_t)>& resize,
              const std::function<void(size_t, Archive*)>& item) override {
    Row(f, *f.default_text ? f.default_text : "[]", ConfigKey::Kind::kSection);
    // The keys of an item, from a default one ("obstacles.K.radius").
    resize(size + 1);
    path_.push_back(std::string(f.name) + ".K");
    item(size, this);
    path_.pop_back();
    resize(size);
  }

 private:
  std::string Path(const std::string& name) const {
    std::string path;
    for (const std::string& part : path_) path += part + ".";
    return path + name;
  }
  void Keyword(const Field& f) {
    if (f.keyword) return Leaf(f, std::string("`") + f.keyword + "`", Quoted(f.keyword));
    Leaf(f, "none", "null");
  }
  void Row(const Field& f, const std::string& text, ConfigKey::Kind kind) {
    keys.emplace_back(Path(f.name), text, f.doc, kind);
  }
  void Leaf(const Field& f, const std::string& text, const std::string& json) {
    // A section that takes another's keys (goal.*) lists only those that differ from it.
    if (!same_as_.empty() && path_.size() == 1) {
      const std::string twin = same_as_.back() + "." + f.name;
      for (const ConfigKey& key : keys) {
        if (key.path == twin && key.doc == f.doc) return;
      }
    }
    ConfigKey key(Path(f.name), *f.default_text ? f.default_text : text, f.doc);
    key.value_json = json;
    keys.push_back(key);
  }

  std::vector<std::string> path_;
  std::vector<std::string> same_as_;
};

}  // namespace

const std::vector<ConfigKey>& ConfigSchema() {
  static const std::vector<ConfigKey> keys = [] {
    ProblemSpec defaults;
    SchemaArchive schema;
    defaults.Serialize(&schema);
    return schema.keys;
  }();
  return keys;
}

std::vector<std::string> AllowedKeys(const std::string& section) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::vector<std::string> names;
  auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  for (const ConfigKey& key : ConfigSchema()) {
    if (key.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.path.substr(prefix.size());
    if (rest == "*") {
      for (const std::string& name : AllowedKeys(key.same_as)) add(name);
    } else if (!rest.empty()) {
      add(rest.substr(0, rest.find('.')));
    }
  }
  return names;
}

std::string ConfigKeyTable() {
  std::string table = "| key | default | meaning |\n|---|---|---|\n";
  for (const ConfigKey& key : ConfigSchema()) {
    const std::string name =
        key.kind == ConfigKey::Kind::kSection ? "**" + key.path + "**" : "`" + key.path + "`";
    const std::string value =
        key.kind == ConfigKey::Kind::kSameAs ? "as `" + key.same_as + ".*`" : key.default_text;
    const auto cell = [](const std::string& text) { return text.empty() ? " " : " " + text + " "; };
    table += "|" + cell(name) + "|" + cell(value) + "|" + cell(key.doc) + "|\n";
  }
  return table;
}

}  // namespace manipopt
