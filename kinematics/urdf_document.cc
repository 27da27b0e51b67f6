// Checks and parses URDF text with urdfdom, keeping its console output off stderr.
#include <manipopt/kinematics/urdf_document.h>

#include <algorithm>
#include <cctype>
#include <mutex>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

// urdfdom reports parse errors through console_bridge; collect them so that our exception can
// say why, instead of letting them go to stderr.
class CollectingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

urdf::ModelInterfaceSharedPtr ParseUrdf(const std::string& xml, std::string* error) {
  static std::mutex console_mutex;  // console_bridge's handler is process-global
  std::lock_guard<std::mutex> lock(console_mutex);
  CollectingOutputHandler handler;
  console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    model.reset();
    if (handler.first_error().empty()) *error = e.what();
  }
  console_bridge::useOutputHandler(previous);
  if (!model && error->empty()) *error = handler.first_error();
  return model;
}

// Offset of the first '%' that could reach urdfdom's error logging, or npos. urdfdom builds
// some error messages from attribute values and hands them to console_bridge as the printf
// format, so a "%n" in, say, an rpy value writes through a garbage pointer (found by the URDF
// fuzzer). Comments are never logged, and a mesh filename only when it is missing, so '%' stays
// allowed there (URL escapes such as %20).
size_t FirstLoggablePercent(const std::string& xml) {
  const size_t n = xml.size();
  bool in_tag = false;
  for (size_t i = 0; i < n;) {
    if (!in_tag) {
      if (xml.compare(i, 4, "<!--") == 0) {
        const size_t end = xml.find("-->", i + 4);
        if (end == std::string::npos) return std::string::npos;  // a parse error, not logged
        i = end + 3;
      } else if (xml[i] == '<') {
        in_tag = true;
        ++i;
      } else if (xml[i] == '%') {
        return i;
      } else {
        ++i;
      }
      continue;
    }
    if (xml[i] == '>') {
      in_tag = false;
      ++i;
    } else if (xml[i] == '"' || xml[i] == '\'') {
      // The attribute's name: the word before the '=' before the quote.
      size_t j = i;
      while (j > 0 && std::isspace(static_cast<unsigned char>(xml[j - 1]))) --j;
      std::string name;
      if (j > 0 && xml[j - 1] == '=') {
        --j;
        while (j > 0 && std::isspace(static_cast<unsigned char>(xml[j - 1]))) --j;
        const size_t end = j;
        while (j > 0 && (std::isalnum(static_cast<unsigned char>(xml[j - 1])) ||
                         xml[j - 1] == '_' || xml[j - 1] == ':' || xml[j - 1] == '-')) {
          --j;
        }
        name = xml.substr(j, end - j);
      }
      const size_t close = xml.find(xml[i], i + 1);
      if (close == std::string::npos) return std::string::npos;
      const size_t percent = xml.find('%', i + 1);
      if (name != "filename" && percent < close) return percent;
      i = close + 1;
    } else if (xml[i] == '%') {
      return i;
    } else {
      ++i;
    }
  }
  return std::string::npos;
}

// Offset of the first byte that breaks UTF-8 (a stray continuation byte, a truncated or
// overlong sequence, a NUL), or npos. TinyXML 2.6 (under urdfdom) steps over multi-byte
// sequences by their lead byte and so reads past the end of a text that ends inside one
// (found by the URDF fuzzer): such input must not reach it.
size_t FirstInvalidUtf8(const std::string& text) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  const size_t size = text.size();
  for (size_t i = 0; i < size;) {
    const unsigned char lead = bytes[i];
    const int length = lead == 0             ? 0
                       : lead < 0x80         ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xE  ? 3
                       : (lead >> 3) == 0x1E ? 4
                                             : 0;
    if (length == 0 || i + length > size || (length == 2 && lead < 0xC2) ||
        (length == 4 && lead > 0xF4)) {
      return i;
    }
    for (int k = 1; k < length; ++k) {
      if ((bytes[i + k] & 0xC0) != 0x80) return i;
    }
    i += length;
  }
  return std::string::npos;
}

// Text urdfdom must not see: invalid UTF-8, and '%' where its messages would print it.
void CheckUrdfText(const std::string& xml, const std::string& source) {
  if (const size_t bad = FirstInvalidUtf8(xml); bad != std::string::npos) {
    throw Error("the URDF is not UTF-8 text (byte " + std::to_string(bad) + ")", source, "",
                1 + static_cast<int>(std::count(xml.begin(), xml.begin() + bad, '\n')));
  }
  if (const size_t percent = FirstLoggablePercent(xml); percent != std::string::npos) {
    throw Error(
        "'%' outside a comment or a mesh filename is refused: urdfdom's error messages would "
        "read it as a printf directive",
        source, "", 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + percent, '\n')));
  }
}

// urdfdom links hold their children by shared_ptr, so a URDF whose joints form a cycle would
// never be freed: every link lets go of its children (found by the URDF fuzzer).
void Release(const urdf::ModelInterfaceSharedPtr& model) {
  if (!model) return;
  for (auto& [name, link] : model->links_) {
    if (!link) continue;
    link->child_links.clear();
    link->child_joints.clear();
  }
}

}  // namespace

UrdfDocument::UrdfDocument(const std::string& xml, const std::string& source) {
  CheckUrdfText(xml, source);
  std::string parse_error;
  model_ = ParseUrdf(xml, &parse_error);
  if (!model_ || !model_->getRoot()) {
    Release(model_);
    throw Error("invalid URDF" + (parse_error.empty() ? std::string() : ": " + parse_error),
                source);
  }
}

UrdfDocument::~UrdfDocument() { Release(model_); }

int LineOfElement(const std::string& xml, const std::string& tag, const std::string& value) {
  const std::string open = "<" + tag;
  for (size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    if (at + open.size() >= xml.size() ||
        !std::isspace(static_cast<unsigned char>(xml[at + open.size()]))) {
      continue;
    }
    const size_t end = xml.find('>', at);
    const std::string element = xml.substr(at, end == std::string::npos ? end : end - at);
    for (const char quote : {'"', '\''}) {
      const std::string attribute = "name=" + std::string(1, quote) + value + quote;
      const size_t found = element.find(attribute);
      if (found != std::string::npos &&
          std::isspace(static_cast<unsigned char>(element[found - 1]))) {
        return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
      }
    }
  }
  return 0;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return t;
}

bool IsPhysical(const Eigen::Isometry3d& t) {
  return t.matrix().allFinite() && t.translation().cwiseAbs().maxCoeff() <= kMaxUrdfLength;
}

}  // namespace manipopt
