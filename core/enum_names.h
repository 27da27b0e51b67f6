// An enum's values paired with the words the config and the outputs spell them by, written once
// per enum: the YAML reader's choices (Archive::Choice), ToString and parsing all read the table.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace manipopt {

template <typename Enum>
using EnumNames = std::vector<std::pair<Enum, const char*>>;

/// The word for `value`; "" if the table lacks it.
template <typename Enum>
const char* NameOf(const EnumNames<Enum>& names, Enum value) {
  for (const auto& [entry, name] : names) {
    if (entry == value) return name;
  }
  return "";
}

/// The value spelled `word`; false (and `*value` unchanged) if no entry is.
template <typename Enum>
bool ValueNamed(const EnumNames<Enum>& names, const std::string& word, Enum* value) {
  for (const auto& [entry, name] : names) {
    if (word == name) {
      *value = entry;
      return true;
    }
  }
  return false;
}

}  // namespace manipopt
