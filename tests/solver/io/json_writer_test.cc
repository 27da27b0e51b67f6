// JsonWriter: structure, escaping, round-trip numbers, and null for non-finite values.
#include <manipopt/solver/io/json_writer.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

namespace manipopt {
namespace {

TEST(JsonWriterTest, WritesNestedDocuments) {
  std::ostringstream out;
  JsonWriter json(out);
  json.BeginObject();
  json.Key("name").Value("a \"quoted\"\nline");
  json.Key("ok").Value(true);
  json.Key("count").Value(3);
  json.Key("values").Array(std::vector<double>{0.1, -2.5, 1e-300});
  json.Key("nested").BeginObject().Key("empty").BeginArray().EndArray().EndObject();
  json.EndObject();
  EXPECT_EQ(out.str(),
            "{\"name\":\"a \\\"quoted\\\"\\nline\",\"ok\":true,\"count\":3,"
            "\"values\":[0.1,-2.5,1e-300],\"nested\":{\"empty\":[]}}");
}

TEST(JsonWriterTest, NonFiniteNumbersBecomeNull) {
  std::ostringstream out;
  JsonWriter json(out);
  json.Array(std::vector<double>{std::nan(""), std::numeric_limits<double>::infinity(), 1.0});
  EXPECT_EQ(out.str(), "[null,null,1]");
}

TEST(JsonWriterTest, NumbersRoundTrip) {
  for (double value : {M_PI, 1.0 / 3.0, -1e-17, 6.02214076e23}) {
    EXPECT_EQ(std::stod(JsonWriter::FormatNumber(value)), value);
  }
}

TEST(JsonWriterTest, ControlCharactersAreEscaped) {
  EXPECT_EQ(JsonWriter::Quote(std::string("\x01", 1)), "\"\\u0001\"");
}

}  // namespace
}  // namespace manipopt
