// Readers for .xyz, .ply and .pcd point clouds.
#include <manipopt/kinematics/point_cloud.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string Extension(const std::string& name) {
  const size_t dot = name.find_last_of('.');
  const size_t slash = name.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return Lower(name.substr(dot + 1));
}

// Reads the text after the end of the header line by line, counting lines for errors.
class Lines {
 public:
  Lines(const std::string& text, size_t from, int first_line)
      : text_(text), at_(from), line_(first_line - 1) {}
  bool Next(std::string* out) {
    if (at_ >= text_.size()) return false;
    const size_t end = std::min(text_.find('\n', at_), text_.size());
    *out = text_.substr(at_, end - at_);
    if (!out->empty() && out->back() == '\r') out->pop_back();
    at_ = end + 1;
    ++line_;
    return true;
  }
  int line() const { return line_; }
  size_t offset() const { return std::min(at_, text_.size()); }

 private:
  const std::string& text_;
  size_t at_;
  int line_;
};

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

bool ParseDouble(const std::string& word, double* value) {
  if (word.empty()) return false;
  char* end = nullptr;
  *value = std::strtod(word.c_str(), &end);
  return end == word.c_str() + word.size();
}

bool ParseCount(const std::string& word, long* value) {
  if (word.empty() || word.size() > 12 || !std::all_of(word.begin(), word.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
      })) {
    return false;
  }
  *value = std::strtol(word.c_str(), nullptr, 10);
  return true;
}

void Add(const Eigen::Vector3d& p, const std::string& name, int line,
         std::vector<Eigen::Vector3d>* points) {
  if (!p.allFinite()) throw Error("a point has a non-finite coordinate", name, "", line);
  if (static_cast<long>(points->size()) >= kMaxCloudPoints) {
    throw Error("more than " + std::to_string(kMaxCloudPoints) + " points", name);
  }
  points->push_back(p);
}

std::vector<Eigen::Vector3d> ParseXyz(const std::string& text, const std::string& name) {
  std::vector<Eigen::Vector3d> points;
  Lines lines(text, 0, 1);
  for (std::string row; lines.Next(&row);) {
    const size_t comment = row.find('#');
    if (comment != std::string::npos) row.resize(comment);
    std::replace(row.begin(), row.end(), ',', ' ');
    const std::vector<std::string> words = Words(row);
    if (words.empty()) continue;
    Eigen::Vector3d p;
    if (words.size() != 3 || !ParseDouble(words[0], &p.x()) || !ParseDouble(words[1], &p.y()) ||
        !ParseDouble(words[2], &p.z())) {
      throw Error("expected three numbers \"x y z\" on the line", name, "", lines.line());
    }
    Add(p, name, lines.line(), &points);
  }
  return points;
}

// A scalar type of PLY or PCD: its size and how to read one as a double.
struct Scalar {
  int bytes = 0;
  char kind = 'F';  // 'F' float, 'I' signed, 'U' unsigned
};

double ReadScalar(const unsigned char* at, const Scalar& type, bool big_endian) {
  unsigned char buffer[8];
  std::memcpy(buffer, at, type.bytes);
  if (big_endian) std::reverse(buffer, buffer + type.bytes);
  switch (type.kind) {
    case 'F':
      if (type.bytes == 4) {
        float f;
        std::memcpy(&f, buffer, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, buffer, 8);
        return d;
      }
    case 'I': {
      int64_t v = 0;
      std::memcpy(&v, buffer, type.bytes);
      const int shift = 64 - 8 * type.bytes;  // sign-extend
      return static_cast<double>(static_cast<int64_t>(static_cast<uint64_t>(v) << shift) >> shift);
    }
    default: {
      uint64_t v = 0;
      std::memcpy(&v, buffer, type.bytes);
      return static_cast<double>(v);
    }
  }
}

bool PlyScalar(const std::string& name, Scalar* type) {
  static const std::pair<const char*, Scalar> kTypes[] = {
      {"char", {1, 'I'}},  {"int8", {1, 'I'}},    {"uchar", {1, 'U'}},  {"uint8", {1, 'U'}},
      {"short", {2, 'I'}}, {"int16", {2, 'I'}},   {"ushort", {2, 'U'}}, {"uint16", {2, 'U'}},
      {"int", {4, 'I'}},   {"int32", {4, 'I'}},   {"uint", {4, 'U'}},   {"uint32", {4, 'U'}},
      {"float", {4, 'F'}}, {"float32", {4, 'F'}}, {"double", {8, 'F'}}, {"float64", {8, 'F'}}};
  for (const auto& [n, t] : kTypes) {
    if (name == n) {
      *type = t;
      return true;
    }
  }
  return false;
}

struct PlyProperty {
  std::string name;
  Scalar type;
  bool list = false;
  Scalar count_type;
};

struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<PlyProperty> properties;
};

// A face's vertex index list (PLY names it vertex_indices or vertex_index).
bool IsFaceIndex(const PlyElement& element, const PlyProperty& property) {
  return element.name == "face" && property.list &&
         (property.name == "vertex_indices" || property.name == "vertex_index");
}

int FaceIndex(double value, const std::string& name) {
  if (!(value >= 0 && value < 2e9) || value != std::floor(value)) {
    throw Error("a face's vertex index is not a vertex number", name);
  }
  return static_cast<int>(value);
}

// A PLY header: its format, elements, and which element and properties hold x, y and z.
struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  int vertex = -1;  ///< the vertex element, in elements
  int xyz[3] = {-1, -1, -1};
};

PlyHeader ReadPlyHeader(Lines* lines_in, const std::string& name) {
  Lines& lines = *lines_in;
  std::string row;
  PlyHeader header;
  std::string& format = header.format;
  std::vector<PlyElement>& elements = header.elements;
  bool ended = false;
  while (lines.Next(&row)) {
    const std::vector<std::string> w = Words(row);
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    const auto bad = [&](const std::string& why) { return Error(why, name, "", lines.line()); };
    if (w[0] == "format") {
      if (w.size() != 3)
        throw bad("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      format = w[1];
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw bad("unknown PLY format '" + format + "'");
      }
    } else if (w[0] == "element") {
      PlyElement e;
      if (w.size() != 3 || !ParseCount(w[2], &e.count))
        throw bad("expected 'element <name> <count>'");
      if (e.count > kMaxCloudPoints)
        throw bad("more than " + std::to_string(kMaxCloudPoints) + " items");
      e.name = w[1];
      elements.push_back(e);
    } else if (w[0] == "property") {
      if (elements.empty()) throw bad("a property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        if (!PlyScalar(w[2], &p.count_type) || p.count_type.kind == 'F' ||
            !PlyScalar(w[3], &p.type)) {
          throw bad("unknown PLY list property types");
        }
        p.name = w[4];
      } else if (w.size() == 3 && PlyScalar(w[1], &p.type)) {
        p.name = w[2];
      } else {
        throw bad("expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      }
      elements.back().properties.push_back(p);
    } else {
      throw bad("unknown PLY header line '" + w[0] + "'");
    }
  }
  if (!ended) throw Error("the PLY header has no end_header line", name);
  if (format.empty()) throw Error("the PLY header has no format line", name);
  int* xyz = header.xyz;
  for (size_t v = 0; v < elements.size(); ++v) {
    const PlyElement& e = elements[v];
    if (e.name != "vertex") continue;
    header.vertex = static_cast<int>(v);
    for (size_t k = 0; k < e.properties.size(); ++k) {
      for (int a = 0; a < 3; ++a) {
        if (e.properties[k].name == std::string(1, "xyz"[a]) && !e.properties[k].list)
          xyz[a] = static_cast<int>(k);
      }
    }
  }
  if (header.vertex < 0 || xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) {
    throw Error("the PLY file has no vertex element with x, y and z", name);
  }
  return header;
}

// The ASCII body: one item per line.
class AsciiPlyData {
 public:
  AsciiPlyData(Lines* lines, const std::string& name) : lines_(*lines), name_(name) {}
  void BeginItem(const PlyElement& e) {
    std::string row;
    if (!lines_.Next(&row)) {
      throw Error("the file ends before its " + e.name + " data do (truncated?)", name_);
    }
    words_ = Words(row);
    at_ = 0;
  }
  long ListLength(const PlyElement&, const PlyProperty&) {
    double count = 0;
    if (at_ >= words_.size() || !ParseDouble(words_[at_++], &count) || count < 0 || count > 1e6) {
      throw Error("bad list length", name_, "", lines_.line());
    }
    return static_cast<long>(count);
  }
  void Reserve(const PlyProperty&, long) {}
  double Value(const PlyElement& e, const PlyProperty&) {
    double value = 0;
    if (at_ >= words_.size() || !ParseDouble(words_[at_++], &value)) {
      throw Error("expected " + std::to_string(e.properties.size()) + " values for the " + e.name,
                  name_, "", lines_.line());
    }
    return value;
  }
  int line() const { return lines_.line(); }

 private:
  Lines& lines_;
  const std::string& name_;
  std::vector<std::string> words_;
  size_t at_ = 0;
};

// The binary body, little- or big-endian, from `offset` on.
class BinaryPlyData {
 public:
  BinaryPlyData(const std::string& text, size_t offset, bool big_endian, const std::string& name)
      : text_(text), at_(offset), big_endian_(big_endian), name_(name) {}
  void BeginItem(const PlyElement&) {}
  long ListLength(const PlyElement&, const PlyProperty& property) {
    Need(property.count_type.bytes);
    const double count = Read(property.count_type);
    if (count < 0 || count > 1e6) throw Error("bad list length in the binary data", name_);
    return static_cast<long>(count);
  }
  void Reserve(const PlyProperty& property, long items) {
    Need(static_cast<size_t>(items) * property.type.bytes);
  }
  double Value(const PlyElement&, const PlyProperty& property) { return Read(property.type); }
  int line() const { return 0; }

 private:
  void Need(size_t bytes) const {
    if (at_ + bytes > text_.size()) {
      throw Error("the file ends before its binary data do (truncated?)", name_);
    }
  }
  double Read(const Scalar& type) {
    const double value =
        ReadScalar(reinterpret_cast<const unsigned char*>(text_.data()) + at_, type, big_endian_);
    at_ += type.bytes;
    return value;
  }

  const std::string& text_;
  size_t at_;
  bool big_endian_;
  const std::string& name_;
};

// The elements' items, from either body: the vertices' x, y, z and the faces' index lists.
template <typename Data>
std::vector<Eigen::Vector3d> ReadPlyItems(const PlyHeader& header, const std::string& name,
                                          Data* data, std::vector<std::vector<int>>* faces) {
  std::vector<Eigen::Vector3d> points;
  for (size_t v = 0; v < header.elements.size(); ++v) {
    const PlyElement& e = header.elements[v];
    const bool vertices = static_cast<int>(v) == header.vertex;
    for (long i = 0; i < e.count; ++i) {
      data->BeginItem(e);
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      std::vector<int> face;
      for (size_t k = 0; k < e.properties.size(); ++k) {
        const PlyProperty& property = e.properties[k];
        const long items = property.list ? data->ListLength(e, property) : 1;
        data->Reserve(property, items);
        for (long j = 0; j < items; ++j) {
          const double value = data->Value(e, property);
          for (int a = 0; a < 3; ++a) {
            if (vertices && static_cast<int>(k) == header.xyz[a]) p[a] = value;
          }
          if (IsFaceIndex(e, property)) face.push_back(FaceIndex(value, name));
        }
      }
      if (vertices) Add(p, name, data->line(), &points);
      if (faces && !face.empty()) faces->push_back(std::move(face));
    }
  }
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> ParsePly(const std::string& text, const std::string& name,
                                      std::vector<std::vector<int>>* faces) {
  Lines lines(text, 0, 1);
  std::string row;
  if (!lines.Next(&row) || row != "ply") throw Error("not a PLY file (no 'ply' line)", name, "", 1);
  const PlyHeader header = ReadPlyHeader(&lines, name);
  if (header.format == "ascii") {
    AsciiPlyData data(&lines, name);
    return ReadPlyItems(header, name, &data, faces);
  }
  BinaryPlyData data(text, lines.offset(), header.format == "binary_big_endian", name);
  return ReadPlyItems(header, name, &data, faces);
}

namespace {

// A PCD header: the fields with their types and counts, the point count and the data format.
struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<Scalar> types;
  std::vector<long> counts;
  long width = -1, height = 1, declared = -1;
  std::string data_format;
};

PcdHeader ReadPcdHeader(Lines* lines_in, const std::string& name) {
  Lines& lines = *lines_in;
  std::string row;
  PcdHeader header;
  std::vector<std::string>& fields = header.fields;
  std::vector<Scalar>& types = header.types;
  std::vector<long>& counts = header.counts;
  long &width = header.width, &height = header.height, &declared = header.declared;
  std::string& data_format = header.data_format;
  while (lines.Next(&row)) {
    const std::vector<std::string> w = Words(row);
    if (w.empty() || w[0][0] == '#') continue;
    const auto bad = [&](const std::string& why) { return Error(why, name, "", lines.line()); };
    const std::string key = w[0];
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") {
      fields.assign(w.begin() + 1, w.end());
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      if (w.size() - 1 != fields.size() || fields.empty())
        throw bad(key + " needs one entry per field (after FIELDS)");
      for (size_t k = 1; k < w.size(); ++k) {
        if (key == "SIZE") {
          long bytes = 0;
          if (!ParseCount(w[k], &bytes) || (bytes != 1 && bytes != 2 && bytes != 4 && bytes != 8)) {
            throw bad("SIZE entries must be 1, 2, 4 or 8");
          }
          types.resize(fields.size());
          types[k - 1].bytes = static_cast<int>(bytes);
        } else if (key == "TYPE") {
          if (w[k] != "F" && w[k] != "I" && w[k] != "U")
            throw bad("TYPE entries must be F, I or U");
          types.resize(fields.size());
          types[k - 1].kind = w[k][0];
        } else {
          long count = 0;
          if (!ParseCount(w[k], &count) || count < 1 || count > 1000000)
            throw bad("COUNT entries must be 1 or more");
          counts.push_back(count);
        }
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      long value = 0;
      if (w.size() != 2 || !ParseCount(w[1], &value)) throw bad(key + " needs one count");
      (key == "WIDTH" ? width : key == "HEIGHT" ? height : declared) = value;
    } else if (key == "DATA") {
      if (w.size() != 2) throw bad("expected 'DATA ascii' or 'DATA binary'");
      data_format = w[1];
      if (data_format != "ascii" && data_format != "binary") {
        throw bad("PCD data '" + data_format +
                  "' is not supported (ascii or binary; save it uncompressed)");
      }
      break;
    } else {
      throw bad("unknown PCD header line '" + key + "'");
    }
  }
  if (data_format.empty()) throw Error("the PCD header has no DATA line", name);
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (types.size() != fields.size() || counts.size() != fields.size()) {
    throw Error("the PCD header needs FIELDS, SIZE and TYPE for every field", name);
  }
  for (const Scalar& t : types) {
    if (t.bytes == 0 || (t.kind == 'F' && t.bytes != 4 && t.bytes != 8))
      throw Error("a PCD field has no valid SIZE/TYPE", name);
  }
  return header;
}

std::vector<Eigen::Vector3d> ParsePcd(const std::string& text, const std::string& name) {
  Lines lines(text, 0, 1);
  std::string row;
  const PcdHeader header = ReadPcdHeader(&lines, name);
  const std::vector<std::string>& fields = header.fields;
  const std::vector<Scalar>& types = header.types;
  const std::vector<long>& counts = header.counts;
  const long width = header.width, height = header.height, declared = header.declared;
  const std::string& data_format = header.data_format;
  long points_count = declared >= 0 ? declared : (width >= 0 ? width * height : -1);
  if (points_count < 0) throw Error("the PCD header gives neither POINTS nor WIDTH", name);
  if (points_count > kMaxCloudPoints)
    throw Error("more than " + std::to_string(kMaxCloudPoints) + " points", name);
  // Where x, y and z sit in a point's values (value index, counting COUNT repeats) and bytes.
  int index[3] = {-1, -1, -1};
  long values_per_point = 0, bytes_per_point = 0;
  std::vector<long> value_offset(fields.size()), byte_offset(fields.size());
  for (size_t k = 0; k < fields.size(); ++k) {
    value_offset[k] = values_per_point;
    byte_offset[k] = bytes_per_point;
    for (int a = 0; a < 3; ++a) {
      if (fields[k] == std::string(1, "xyz"[a])) index[a] = static_cast<int>(k);
    }
    values_per_point += counts[k];
    bytes_per_point += counts[k] * types[k].bytes;
  }
  if (index[0] < 0 || index[1] < 0 || index[2] < 0)
    throw Error("the PCD fields have no x, y and z", name);
  std::vector<Eigen::Vector3d> points;
  if (data_format == "ascii") {
    while (static_cast<long>(points.size()) < points_count) {
      if (!lines.Next(&row))
        throw Error("the file ends after " + std::to_string(points.size()) + " of " +
                        std::to_string(points_count) + " points (truncated?)",
                    name);
      const std::vector<std::string> w = Words(row);
      if (w.empty()) continue;
      if (static_cast<long>(w.size()) != values_per_point) {
        throw Error("expected " + std::to_string(values_per_point) + " values", name, "",
                    lines.line());
      }
      Eigen::Vector3d p;
      for (int a = 0; a < 3; ++a) {
        double value = 0;
        if (!ParseDouble(w[value_offset[index[a]]], &value))
          throw Error("not a number", name, "", lines.line());
        p[a] = value;
      }
      Add(p, name, lines.line(), &points);
    }
    return points;
  }
  const size_t at = lines.offset();
  if (at + static_cast<size_t>(points_count) * bytes_per_point > text.size()) {
    throw Error("the file ends before its " + std::to_string(points_count) +
                    " binary points do (truncated?)",
                name);
  }
  const auto* data = reinterpret_cast<const unsigned char*>(text.data()) + at;
  for (long i = 0; i < points_count; ++i) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) {
      p[a] = ReadScalar(data + i * bytes_per_point + byte_offset[index[a]], types[index[a]], false);
    }
    Add(p, name, 0, &points);
  }
  return points;
}

}  // namespace

std::vector<Eigen::Vector3d> ParsePointCloud(const std::string& contents, const std::string& name) {
  const std::string extension = Extension(name);
  std::vector<Eigen::Vector3d> points;
  if (extension == "xyz") {
    points = ParseXyz(contents, name);
  } else if (extension == "ply") {
    points = ParsePly(contents, name, nullptr);
  } else if (extension == "pcd") {
    points = ParsePcd(contents, name);
  } else {
    throw Error("unknown point-cloud format '." + extension + "' (.xyz, .ply or .pcd)", name);
  }
  if (points.empty()) throw Error("the point cloud has no points", name);
  return points;
}

std::vector<Eigen::Vector3d> ReadPointCloud(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw Error("cannot read point-cloud file", path);
  if (!S_ISREG(info.st_mode)) throw Error("point-cloud file is not a regular file", path);
  if (info.st_size > kMaxGeometryFileBytes) {
    throw Error(
        "point-cloud file is larger than " + std::to_string(kMaxGeometryFileBytes >> 20) + " MB",
        path);
  }
  std::ifstream in(path, std::ios::binary);
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw Error("cannot read point-cloud file", path);
  return ParsePointCloud(contents, path);
}

}  // namespace manipopt
