// ReadTextFile.
#include <manipopt/core/text_file.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <manipopt/core/error.h>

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
  std::string text = buffer.str();
  // A UTF-8 byte-order mark (as some Windows editors write) is not part of the text; UTF-16 or
  // UTF-32 is named rather than parsed as garbage.
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0 ||
      text.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0) {
    throw Error("the " + what +
                    " file starts with a UTF-16 or UTF-32 byte-order mark; save it "
                    "as UTF-8",
                path, "", 1);
  }
  return text;
}

}  // namespace manipopt
