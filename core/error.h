// The one exception type manipopt throws for bad input: it carries where the problem was found
// (file, key path, line) so that the CLI can print one clear line and exit with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace manipopt {

/// \brief Invalid input detected at a library boundary (URDF, config, command line).
///
/// what() is the full one-line message: "file:line: key: message" with the parts that are known.
class Error : public std::runtime_error {
 public:
  /// \param[in] message what is wrong, phrased for the user.
  /// \param[in] file the file the input came from, empty if none.
  /// \param[in] key the config key path or element name, empty if none.
  /// \param[in] line 1-based line in file, 0 if unknown.
  explicit Error(const std::string& message, const std::string& file = "",
                 const std::string& key = "", int line = 0)
      : std::runtime_error(Format(message, file, key, line)),
        message_(message),
        file_(file),
        key_(key),
        line_(line) {}

  const std::string& message() const { return message_; }
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }

 private:
  static std::string Format(const std::string& message, const std::string& file,
                            const std::string& key, int line) {
    std::string out;
    if (!file.empty()) {
      out += file;
      if (line > 0) out += ":" + std::to_string(line);
      out += ": ";
    }
    if (!key.empty()) out += key + ": ";
    return out + message;
  }

  std::string message_;
  std::string file_;
  std::string key_;
  int line_;
};

}  // namespace manipopt
