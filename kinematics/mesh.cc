// Mesh files through assimp, convex hulls through Qhull.
#include <manipopt/kinematics/mesh.h>

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <manipopt/core/error.h>
#include <manipopt/kinematics/point_cloud.h>

namespace manipopt {

TriangleMesh TriangleMesh::Transformed(const Eigen::Isometry3d& transform,
                                       const Eigen::Vector3d& scale) const {
  TriangleMesh out = *this;
  for (Eigen::Vector3d& v : out.vertices) v = transform * Eigen::Vector3d(v.cwiseProduct(scale));
  // A mirroring scale turns the triangles inside out: keep them facing outwards.
  if (scale.prod() < 0.0) {
    for (std::array<int, 3>& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

namespace {

// Regular file of at most kMaxGeometryFileBytes, else Error.
void RequireReadableFile(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) throw Error("cannot read " + what + " file", path);
  if (!S_ISREG(info.st_mode)) throw Error(what + " file is not a regular file", path);
  if (info.st_size > kMaxGeometryFileBytes) {
    throw Error(what + " file is larger than " + std::to_string(kMaxGeometryFileBytes >> 20) +
                    " MB (" + std::to_string(info.st_size >> 20) + " MB)",
                path);
  }
}

// Key of a vertex position, for merging equal vertices across the file's meshes.
using PositionKey = std::array<double, 3>;

}  // namespace

TriangleMesh ReadMesh(const std::string& path, const std::string& what) {
  RequireReadableFile(path, what);
  std::ifstream in(path, std::ios::binary);
  const std::string contents((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  if (in.bad()) throw Error("cannot read " + what + " file", path);
  return ParseMesh(contents, path, what);
}

namespace {

// Lower-case extension of a file name, "" if none.
std::string ExtensionOf(const std::string& name) {
  const size_t dot = name.find_last_of('.'), slash = name.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = name.substr(dot + 1);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

// Builds a mesh from triangle corners, merging corners at the same position.
class MeshBuilder {
 public:
  MeshBuilder(const std::string& name, const std::string& what) : name_(name), what_(what) {}
  void Add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    std::array<int, 3> t{};
    const Eigen::Vector3d* corners[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) t[k] = Index(*corners[k]);
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh_.triangles.push_back(t);
  }
  int Index(const Eigen::Vector3d& x) {
    if (!x.allFinite()) throw Error(what_ + " file has a non-finite vertex coordinate", name_);
    const auto [at, added] = index_of_.emplace(PositionKey{x.x(), x.y(), x.z()},
                                               static_cast<int>(mesh_.vertices.size()));
    if (added) mesh_.vertices.push_back(x);
    return at->second;
  }
  TriangleMesh Take() {
    if (mesh_.triangles.empty()) throw Error(what_ + " file has no triangles", name_);
    return std::move(mesh_);
  }

 private:
  std::string name_, what_;
  TriangleMesh mesh_;
  std::map<PositionKey, int> index_of_;
};

// STL, read here rather than by assimp (whose readers hang or leak on some malformed files):
// binary when its size is exactly 84 + 50 bytes per the triangle count in its header, else
// ASCII ("solid …", "vertex x y z" lines, three per facet).
TriangleMesh ParseStl(const std::string& contents, const std::string& name,
                      const std::string& what) {
  MeshBuilder builder(name, what);
  if (contents.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, contents.data() + 80, 4);
    if (84 + 50 * static_cast<uint64_t>(count) == contents.size()) {
      for (uint32_t f = 0; f < count; ++f) {
        Eigen::Vector3d corner[3];
        for (int k = 0; k < 3; ++k) {
          float xyz[3];
          std::memcpy(xyz, contents.data() + 84 + 50 * static_cast<size_t>(f) + 12 + 12 * k, 12);
          corner[k] = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
        }
        builder.Add(corner[0], corner[1], corner[2]);
      }
      return builder.Take();
    }
  }
  std::istringstream in(contents);
  std::string word;
  if (!(in >> word) || word != "solid") {
    throw Error(what +
                    " file is neither binary STL (its size does not match its triangle "
                    "count) nor ASCII STL (no 'solid')",
                name);
  }
  std::vector<Eigen::Vector3d> corners;
  while (in >> word) {
    if (word != "vertex") continue;
    std::string x, y, z;
    in >> x >> y >> z;
    char* end = nullptr;
    Eigen::Vector3d p;
    const std::string* text[3] = {&x, &y, &z};
    for (int a = 0; a < 3; ++a) {
      p[a] = std::strtod(text[a]->c_str(), &end);
      if (text[a]->empty() || *end != '\0') {
        throw Error(what + " file has a vertex line without three numbers", name);
      }
    }
    corners.push_back(p);
    if (corners.size() == 3) {
      builder.Add(corners[0], corners[1], corners[2]);
      corners.clear();
    }
  }
  return builder.Take();
}

// PLY meshes through the project's PLY reader (point_cloud.h): faces fanned into triangles.
TriangleMesh ParsePlyMesh(const std::string& contents, const std::string& name,
                          const std::string& what) {
  std::vector<std::vector<int>> faces;
  const std::vector<Eigen::Vector3d> vertices = ParsePly(contents, name, &faces);
  MeshBuilder builder(name, what);
  for (const std::vector<int>& face : faces) {
    for (int v : face) {
      if (v >= static_cast<int>(vertices.size())) {
        throw Error(what + " file has a face with vertex " + std::to_string(v) + " of " +
                        std::to_string(vertices.size()),
                    name);
      }
    }
    for (size_t k = 2; k < face.size(); ++k) {
      builder.Add(vertices[face[0]], vertices[face[k - 1]], vertices[face[k]]);
    }
  }
  return builder.Take();
}

}  // namespace

TriangleMesh ParseMesh(const std::string& contents, const std::string& name,
                       const std::string& what) {
  if (contents.empty()) throw Error(what + " file is empty", name);
  const std::string extension = ExtensionOf(name);
  if (extension == "stl") return ParseStl(contents, name, what);
  if (extension == "ply") return ParsePlyMesh(contents, name, what);
  Assimp::Importer importer;
  // ROS convention: a COLLADA file's z is up whatever its <up_axis> says.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only triangles are wanted: drop points and lines.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // The format from the name's extension (assimp's hint), as a file on disk would be read.
  const std::string& hint = extension;
  const aiScene* scene =
      importer.ReadFileFromMemory(contents.data(), contents.size(),
                                  aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                      aiProcess_SortByPType | aiProcess_PreTransformVertices,
                                  hint.c_str());
  if (!scene) {
    std::string why = importer.GetErrorString();
    std::replace_if(
        why.begin(), why.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    throw Error("cannot read " + what + " file: " + (why.empty() ? "unknown format" : why), name);
  }
  TriangleMesh mesh;
  std::map<PositionKey, int> index_of;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    if (!part || !(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    std::vector<int> index(part->mNumVertices);
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3d x(p.x, p.y, p.z);
      if (!x.allFinite()) throw Error(what + " file has a non-finite vertex coordinate", name);
      const auto [at, added] = index_of.emplace(PositionKey{x.x(), x.y(), x.z()},
                                                static_cast<int>(mesh.vertices.size()));
      if (added) mesh.vertices.push_back(x);
      index[v] = at->second;
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::array<int, 3> t{};
      bool valid = true;
      for (int k = 0; k < 3; ++k) {
        valid = valid && face.mIndices[k] < part->mNumVertices;
        if (valid) t[k] = index[face.mIndices[k]];
      }
      if (valid && t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) mesh.triangles.push_back(t);
    }
  }
  if (mesh.triangles.empty()) throw Error(what + " file has no triangles", name);
  return mesh;
}

namespace {

// Union-find root of v, halving paths.
int Root(std::vector<int>* parent, int v) {
  while ((*parent)[v] != v) v = (*parent)[v] = (*parent)[(*parent)[v]];
  return v;
}

// The root of each vertex's connected piece (vertices joined by triangles).
std::vector<int> PieceRoots(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (int k = 1; k < 3; ++k) {
      const int a = Root(&parent, t[0]), b = Root(&parent, t[k]);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  for (size_t v = 0; v < parent.size(); ++v) Root(&parent, static_cast<int>(v));
  return parent;
}

}  // namespace

double EnclosedVolume(const TriangleMesh& mesh) {
  // Per piece, so that pieces wound the other way round do not cancel.
  const std::vector<int> root = PieceRoots(mesh);
  std::map<int, double> six_volume;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& origin = mesh.vertices[root[t[0]]];
    six_volume[root[t[0]]] +=
        (mesh.vertices[t[0]] - origin)
            .dot((mesh.vertices[t[1]] - origin).cross(mesh.vertices[t[2]] - origin));
  }
  double volume = 0.0;
  for (const auto& [piece, six] : six_volume) volume += std::abs(six) / 6.0;
  return volume;
}

namespace {

// The point of triangle (a, b, c) nearest p (by the regions of the triangle's Voronoi diagram).
Eigen::Vector3d NearestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0)) return a;  // degenerate triangle
  return a + ab * (vb / sum) + ac * (vc / sum);
}

}  // namespace

double ConvexPolytope::SignedDistance(const Eigen::Vector3d& point,
                                      Eigen::Vector3d* gradient) const {
  double most = -std::numeric_limits<double>::infinity();
  int face = 0;
  for (size_t k = 0; k < normals.size(); ++k) {
    const double s = normals[k].dot(point) - offsets[k];
    if (s > most) most = s, face = static_cast<int>(k);
  }
  if (most <= 0.0) {  // inside: the nearest face plane is the nearest surface
    *gradient = normals[face];
    return most;
  }
  double least = std::numeric_limits<double>::infinity();
  Eigen::Vector3d nearest = point;
  for (const std::array<int, 3>& t : triangles) {
    const Eigen::Vector3d q =
        NearestOnTriangle(point, vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    const double d = (point - q).squaredNorm();
    if (d < least) least = d, nearest = q;
  }
  const double distance = std::sqrt(least);
  *gradient = distance > 0.0 ? Eigen::Vector3d((point - nearest) / distance) : normals[face];
  return distance;
}

namespace {

// Qhull writes errors and traces to a FILE: send them nowhere (errors come back as codes).
FILE* QhullErrorSink() {
  static FILE* sink = std::fopen("/dev/null", "w");
  return sink;
}

// One Qhull run ("Qt": triangulated facets; "QJ" joggles flat inputs into a thin hull).
bool RunQhull(const std::vector<Eigen::Vector3d>& points, bool joggle, ConvexPolytope* hull) {
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points)
    coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  qhT context;
  qhT* qh = &context;
  qh_zero(qh, QhullErrorSink());
  char options[16];
  std::snprintf(options, sizeof(options), "qhull Qt%s", joggle ? " QJ" : "");
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(), False,
                                options, nullptr, QhullErrorSink());
  bool ok = code == 0;
  if (ok) {
    std::map<int, int> hull_index;  // input point id → hull vertex
    facetT* facet;
    FORALLfacets {
      std::array<int, 3> t{};
      int k = 0;
      vertexT* vertex;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k == 3) break;
        const int id = qh_pointid(qh, vertex->point);
        const auto [at, added] = hull_index.emplace(id, static_cast<int>(hull->vertices.size()));
        if (added) hull->vertices.push_back(points[id]);
        t[k++] = at->second;
      }
      if (k != 3) continue;
      if (!facet->toporient) std::swap(t[1], t[2]);
      const Eigen::Vector3d normal(facet->normal[0], facet->normal[1], facet->normal[2]);
      hull->triangles.push_back(t);
      hull->normals.push_back(normal);
      hull->offsets.push_back(-facet->offset);
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  return ok && !hull->triangles.empty();
}

}  // namespace

ConvexPolytope ConvexHull(const std::vector<Eigen::Vector3d>& points) {
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) throw Error("a convex hull's point is not finite");
  }
  std::vector<Eigen::Vector3d> distinct = points;
  std::sort(distinct.begin(), distinct.end(),
            [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
              return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
            });
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 4) throw Error("a convex hull needs at least 4 distinct points");
  ConvexPolytope hull;
  bool joggled = false;
  if (!RunQhull(distinct, false, &hull)) {
    hull = ConvexPolytope();
    joggled = true;
    if (!RunQhull(distinct, true, &hull)) throw Error("the points' convex hull failed (Qhull)");
  }
  // Planes through the faces' own vertices; after joggling (a flat set), planes that bound every
  // unjoggled vertex, normals kept from Qhull.
  for (size_t k = 0; k < hull.triangles.size(); ++k) {
    double offset = -std::numeric_limits<double>::infinity();
    if (joggled) {
      for (const Eigen::Vector3d& v : hull.vertices) {
        offset = std::max(offset, hull.normals[k].dot(v));
      }
    } else {
      for (int v : hull.triangles[k]) {
        offset = std::max(offset, hull.normals[k].dot(hull.vertices[v]));
      }
    }
    hull.offsets[k] = offset;
  }
  TriangleMesh as_mesh{hull.vertices, hull.triangles};
  hull.volume = EnclosedVolume(as_mesh);
  return hull;
}

std::vector<std::vector<Eigen::Vector3d>> ConnectedPieces(const TriangleMesh& mesh) {
  const std::vector<int> root = PieceRoots(mesh);
  std::map<int, int> piece_of_root;
  std::vector<std::vector<Eigen::Vector3d>> pieces;
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const std::array<int, 3>& t : mesh.triangles) {
    const auto [at, added] = piece_of_root.emplace(root[t[0]], static_cast<int>(pieces.size()));
    if (added) pieces.emplace_back();
    for (int v : t) {
      if (!used[v]) used[v] = true, pieces[at->second].push_back(mesh.vertices[v]);
    }
  }
  return pieces;
}

}  // namespace manipopt
