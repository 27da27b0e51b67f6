// Command-line helpers shared by the manipopt subcommands: flag parsing and number lists.
// Every failure throws manipopt::Error, which main() turns into one stderr line and exit 2.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <manipopt/core/error.h>

namespace manipopt::cli {

/// \brief Parsed "--flag value" and "--switch" arguments of one subcommand.
class Arguments {
 public:
  /// \param[in] args the arguments after the subcommand name.
  /// \param[in] valued flags that take a value; \param[in] switches flags that do not.
  /// Positional arguments are collected in order.
  Arguments(const std::vector<std::string>& args, const std::vector<std::string>& valued,
            const std::vector<std::string>& switches);

  bool Has(const std::string& flag) const { return values_.count(flag) > 0; }
  /// The flag's value, or `fallback` if it was not given.
  std::string Get(const std::string& flag, const std::string& fallback = "") const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

/// \brief Removes every "flag value" pair from args and returns the values in order (for flags
/// that may repeat, such as --set).
std::vector<std::string> TakeRepeated(std::vector<std::string>* args, const std::string& flag);

/// \brief Takes every `--package-path DIR` (a folder searched for package:// URIs) from args,
/// made absolute against the working directory.
std::vector<std::string> PackagePaths(std::vector<std::string>* args);

/// \brief Parses finite numbers separated by commas and/or whitespace; errors name the source
/// by file, key (e.g. "--q") and line where given.
Eigen::VectorXd ParseNumberList(const std::string& text, const std::string& file,
                                const std::string& key, int line = 0);

/// \brief `error` in the command line's terms: what the library names an override (the
/// config_loader's kOverrideSource) is the --set flag here.
Error InCommandLineTerms(const Error& error);

}  // namespace manipopt::cli
