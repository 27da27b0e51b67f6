// Atomic file output: a temporary file in the target's folder, renamed over it.
#include <manipopt/solver/io/file_output.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <manipopt/core/error.h>

namespace manipopt {

std::string XmlEscape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '\'')
      out += "&apos;";
    else
      out += c;
  }
  return out;
}

namespace {

// "<path>.tmp.<pid>.<counter>": unique per process and call, in the target's folder (a rename
// across file systems would not be atomic).
std::string UniqueTemporaryPath(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& writer) {
  std::error_code error;
  const std::string temporary = UniqueTemporaryPath(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    if (out) writer(out);
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, error);
      throw Error("cannot write file", path);
    }
  }
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error("cannot write file: " + error.message(), path);
  }
}

}  // namespace manipopt
