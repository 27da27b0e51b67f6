// A small streaming JSON writer for the CLI's outputs (inspect, report.json, trajectory.json).
// Compact (one line per document, so several documents form JSON Lines); non-finite numbers are
// written as null, so no output file ever holds NaN or Infinity.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace manipopt {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// Names the next value inside an object.
  JsonWriter& Key(const std::string& key);
  JsonWriter& Value(double value);
  JsonWriter& Value(int value);
  JsonWriter& Value(bool value);
  JsonWriter& Value(const std::string& value);
  JsonWriter& Value(const char* value) { return Value(std::string(value)); }
  JsonWriter& Null();
  /// Any indexable sequence of numbers (Eigen vector, std::vector) as an array.
  template <typename Sequence>
  JsonWriter& Array(const Sequence& values) {
    BeginArray();
    for (int i = 0; i < static_cast<int>(values.size()); ++i) Value(double(values[i]));
    return EndArray();
  }

  /// Formats a double as the shortest text that reads back to the same value.
  static std::string FormatNumber(double value);
  static std::string Quote(const std::string& text);

 private:
  void BeforeValue();

  std::ostream& out_;
  std::vector<bool> first_in_scope_;
  bool after_key_ = false;
};

}  // namespace manipopt
