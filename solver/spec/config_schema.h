// The config schema: every key of a scenario YAML with its default and meaning, as
// ProblemSpec::Serialize lists them (spec_fields.cc). docs/config.md's key table is generated
// from it (`manipopt keys`; a test fails when the two differ), and Python takes its typed
// defaults from it.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace manipopt {

struct ConfigKey {
  enum class Kind {
    kKey,      ///< a key
    kSection,  ///< a key that holds others (or a scalar form of them), shown in bold
    kSameAs,   ///< `section.*`: the section takes the keys of `same_as`
  };
  std::string path;          ///< "start.position"; K stands for a list index: "obstacles.K.shape"
  std::string default_text;  ///< as the docs give it: "1e-3", "required", "`auto`"
  std::string doc;           ///< what it means (Markdown, one table cell)
  Kind kind = Kind::kKey;
  std::string same_as;  ///< kSameAs: the section whose keys apply
  /// The default-constructed member's value as JSON ("11", "true", "\"auto\"", "null" where
  /// the default is not a plain value): Python's typed defaults.
  std::string value_json = "null";

  ConfigKey(std::string key_path, std::string default_value, std::string meaning,
            Kind key_kind = Kind::kKey, std::string same_as_section = "")
      : path(std::move(key_path)),
        default_text(std::move(default_value)),
        doc(std::move(meaning)),
        kind(key_kind),
        same_as(std::move(same_as_section)) {}
};

/// Every key, in the order of the docs' table.
const std::vector<ConfigKey>& ConfigSchema();

/// \brief The keys a mapping may hold: "" for the top level, "start", "state_priors.K",
/// "initialization.planner", ... In schema order.
std::vector<std::string> AllowedKeys(const std::string& section);

/// docs/config.md's key table (Markdown), generated from the schema.
std::string ConfigKeyTable();

}  // namespace manipopt
