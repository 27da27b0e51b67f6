// ReadTextFile.
#include "core/text_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace manipopt {

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw Error("cannot read " + what + " file (no such regular file)", path);
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in || in.bad()) throw Error("cannot read " + what + " file", path);
  return buffer.str();
}

}  // namespace manipopt
