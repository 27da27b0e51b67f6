// Config fields written once. Each spec struct lists its keys in one Serialize(Archive*): name,
// member, range and meaning. Everything that needs the keys is an Archive visiting that list:
// the YAML reader (yaml_archive.cc), the range check (ProblemSpec::ValidateRanges), the docs
// table and `manipopt keys` (config_schema.h), Python's typed defaults, and KeyOf, which names
// a member's key path for errors raised elsewhere.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace manipopt {

class ConfigNode;

/// One key of a section: its name, meaning and what values it allows. Built fluently:
/// `Field("candidates").Doc("…").Range(1, 64)`.
struct Field {
  explicit Field(const char* key_name) : name(key_name) {}

  // Texts are literals, so that visiting a spec allocates nothing (the range check runs on
  // every build).
  const char* name;
  const char* doc = "";
  /// The docs' default column; empty: the default-constructed member's value.
  const char* default_text = "";
  /// Numbers (every value of a vector) must lie in [lo, hi], or (lo, hi] when lo_open.
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool has_range = false;
  /// The range check's message instead of the one made from lo and hi.
  const char* range_message = "";
  /// A word the key may give instead of a value (`auto`, `free`, `initial`), and where the
  /// reader records that it was given; an optional member takes the word as "none".
  const char* keyword = nullptr;
  bool* keyword_given = nullptr;
  /// Where the reader puts a word given instead of a value that names one defined elsewhere (an
  /// SRDF's group_state for a position), resolved after reading.
  std::string* named = nullptr;
  /// Set by the reader when the key is present (with a value or the keyword).
  bool* given = nullptr;
  bool required = false;
  /// What a value of the wrong type is told it must be ("a number [s] or auto"); null: the
  /// type's own message.
  const char* expect = nullptr;
  bool file_path = false;  ///< a path, resolved against the config's folder
  /// A vector of one value per joint; with `broadcast`, one number stands for all joints.
  bool per_joint = false;
  bool broadcast = false;
  /// A section whose scalar (or list) form stands for this one key of it:
  /// `initialization: planner` is `{method: planner}`.
  const char* shorthand = nullptr;
  /// Docs only: a section shown in bold, or `goal.*` "as `start.*`".
  bool section = false;
  const char* same_as = nullptr;

  Field&& Doc(const char* text) && { return doc = text, std::move(*this); }
  Field&& Default(const char* text) && { return default_text = text, std::move(*this); }
  Field&& Range(double low, double high) && {
    return lo = low, hi = high, has_range = true, std::move(*this);
  }
  /// (low, high]: "> low".
  Field&& Above(double low, double high = std::numeric_limits<double>::infinity()) && {
    return lo = low, hi = high, lo_open = true, has_range = true, std::move(*this);
  }
  Field&& Message(const char* text) && { return range_message = text, std::move(*this); }
  Field&& Keyword(const char* word, bool* given_flag = nullptr) && {
    return keyword = word, keyword_given = given_flag, std::move(*this);
  }
  Field&& Named(std::string* name) && { return named = name, std::move(*this); }
  Field&& Given(bool* flag) && { return given = flag, std::move(*this); }
  Field&& Expect(const char* what) && { return expect = what, std::move(*this); }
  Field&& Required() && { return required = true, std::move(*this); }
  Field&& FilePath() && { return file_path = true, std::move(*this); }
  Field&& PerJoint(bool one_for_all = false) && {
    return per_joint = true, broadcast = one_for_all, std::move(*this);
  }
  Field&& Shorthand(const char* key) && { return shorthand = key, std::move(*this); }
  Field&& SameAs(const char* other) && { return same_as = other, std::move(*this); }
};

/// \brief Visits a spec's fields. Leaves bind a member; sections and lists nest; `Key` declares
/// a key that its section's `Read` hook reads itself (a form no leaf type expresses: a shape
/// and its sizes, a matrix or a number).
class Archive {
 public:
  virtual ~Archive() = default;

  virtual void Visit(const Field& field, bool* value) = 0;
  virtual void Visit(const Field& field, double* value) = 0;
  virtual void Visit(const Field& field, long* value) = 0;
  virtual void Visit(const Field& field, std::string* value) = 0;
  virtual void Visit(const Field& field, std::optional<double>* value) = 0;
  virtual void Visit(const Field& field, Eigen::VectorXd* value) = 0;
  virtual void Visit(const Field& field, std::vector<std::string>* value) = 0;
  void Visit(const Field& field, int* value) { Integer(field, value); }
  void Visit(const Field& field, unsigned* value) { Integer(field, value); }

  /// \brief An enum spelled by name: `names` pairs each value with its YAML word.
  template <typename Enum>
  void Choice(const Field& field, Enum* value,
              const std::vector<std::pair<Enum, const char*>>& names) {
    Member(field, value);
    std::vector<const char*> words;
    int index = -1;
    for (size_t i = 0; i < names.size(); ++i) {
      words.push_back(names[i].second);
      if (names[i].first == *value) index = static_cast<int>(i);
    }
    VisitChoice(field, &index, words);
    // Written only when read: the range check and KeyOf visit specs they must not change.
    if (index >= 0 && names[static_cast<size_t>(index)].first != *value) {
      *value = names[static_cast<size_t>(index)].first;
    }
  }

  /// \brief A mapping of keys: `serialize` visits them.
  virtual void Section(const Field& field, const std::function<void(Archive*)>& serialize) = 0;
  template <typename T>
  void Section(const Field& field, T* section) {
    Section(field, [section](Archive* a) { section->Serialize(a); });
  }

  /// \brief A list of mappings, each item a T with Serialize(Archive*).
  template <typename T>
  void List(const Field& field, std::vector<T>* items) {
    ListOf(
        field, items->size(), [items](size_t n) { items->resize(n); },
        [items](size_t k, Archive* a) { (*items)[k].Serialize(a); });
  }

  /// A key read by its section's Read hook (documented and allowed here).
  virtual void Key(const Field& field) = 0;
  /// \brief Reading only: `read` gets this section's mapping after its fields were read, for
  /// the keys declared with Key and checks among them. Other archives ignore it.
  virtual void Read(const std::function<void(const ConfigNode& section)>& read) { (void)read; }

 protected:
  /// Called with each member visited through a conversion (an enum, int or unsigned) before
  /// it is visited, so that KeyOf can find it by address.
  virtual void Member(const Field& field, const void* member) {
    (void)field;
    (void)member;
  }
  virtual void VisitChoice(const Field& field, int* index,
                           const std::vector<const char*>& words) = 0;
  /// `size`: the list's current length; `resize` and `item` give access to it.
  virtual void ListOf(const Field& field, size_t size, const std::function<void(size_t)>& resize,
                      const std::function<void(size_t, Archive*)>& item) = 0;

 private:
  template <typename I>
  void Integer(const Field& field, I* value) {
    Member(field, value);
    long wide = static_cast<long>(*value);
    Visit(field, &wide);
    if (wide != static_cast<long>(*value)) *value = static_cast<I>(wide);
  }
};

/// \brief An archive that visits every section and every list item of a spec already filled
/// in, knowing each field's key path ("state_priors.2.index"): the range check and KeyOf.
class KeyPathArchive : public Archive {
 public:
  void Section(const Field& field, const std::function<void(Archive*)>& serialize) override {
    path_.push_back(field.name);
    serialize(this);
    path_.pop_back();
  }
  void Key(const Field&) override {}

 protected:
  void VisitChoice(const Field&, int*, const std::vector<const char*>&) override {}
  void ListOf(const Field& field, size_t size, const std::function<void(size_t)>&,
              const std::function<void(size_t, Archive*)>& item) override {
    for (size_t k = 0; k < size; ++k) {
      path_.push_back(std::string(field.name) + "." + std::to_string(k));
      item(k, this);
      path_.pop_back();
    }
  }
  std::string PathOf(const Field& field) const {
    std::string path;
    for (const std::string& part : path_) path += part + ".";
    return path + field.name;
  }

 private:
  std::vector<std::string> path_;
};

/// \brief The key path of `member` among the fields `serialize` visits ("solver.threads",
/// "state_priors.2.index"), found by its address; empty if it is none of them.
std::string KeyPath(const std::function<void(Archive*)>& serialize, const void* member);

/// \brief The same for a member of `spec` (a ProblemSpec): errors raised outside the loader name
/// their key without spelling it again.
template <typename Spec>
std::string KeyOf(const Spec& spec, const void* member) {
  // Visiting writes nothing (Archive::Choice and the integer conversions write only changes).
  return KeyPath([&spec](Archive* a) { const_cast<Spec&>(spec).Serialize(a); }, member);
}

/// \brief A value of the config being read: a YAML node with its key path and line. Every
/// accessor that finds the wrong type throws manipopt::Error naming the file, key and line.
class ConfigNode {
 public:
  struct Impl;
  explicit ConfigNode(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

  const std::string& key() const;  ///< "goal.end_effector.position"
  bool IsMap() const;
  bool IsList() const;
  bool IsScalar() const;
  bool IsNumber() const;                    ///< a scalar that reads as a number (or ±inf, NaN)
  bool Is(const char* word) const;          ///< a scalar spelling `word`
  bool Has(const std::string& name) const;  ///< a key of this mapping
  /// The key `name` of this mapping (check Has first; a missing key is an undefined node
  /// whose errors name the mapping's line).
  ConfigNode operator[](const std::string& name) const;
  size_t size() const;
  ConfigNode operator[](size_t index) const;  ///< a list's item
  /// This value as the one key `name` of a mapping: a section's shorthand form.
  ConfigNode AsMapOf(const char* name) const;
  /// The mapping's key names, in file order.
  std::vector<std::string> Keys() const;
  /// \brief Throws naming the first key given twice or not in `allowed` (or this node, when it
  /// is no mapping).
  void RefuseKeysBeyond(const std::vector<std::string>& allowed) const;

  double Number() const;
  long Integer() const;
  bool Bool() const;
  std::string Text() const;
  Eigen::VectorXd Vector() const;  ///< a list of numbers
  /// A vector of exactly `size` numbers, else `message` ("needs 3 values (x, y, z)").
  Eigen::VectorXd Vector(int size, const std::string& message) const;
  Eigen::MatrixXd Matrix() const;  ///< a list of equal-length rows
  std::string Path() const;        ///< a text resolved against the config's folder

  /// Throws manipopt::Error with this node's file, key and line.
  [[noreturn]] void Fail(const std::string& message) const;
  /// The same for a key of this mapping (named even where it is missing).
  [[noreturn]] void Fail(const std::string& name, const std::string& message) const;

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace manipopt
