// The config schema, written once: each key of a scenario YAML with its default and its
// meaning. The loader takes its allowed keys from it (unknown-key errors), and docs/config.md's
// key table is generated from it (`manipopt keys`; a test fails when the two differ).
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
