// Mesh files through assimp, convex hulls through Qhull.
#include <manipopt/kinematics/mesh.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <numeric>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <manipopt/core/error.h>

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
  Assimp::Importer importer;
  // ROS convention: a COLLADA file's z is up whatever its <up_axis> says.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only triangles are wanted: drop points and lines, and read no normals, UVs or materials.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_SortByPType | aiProcess_PreTransformVertices);
  if (!scene) {
    std::string why = importer.GetErrorString();
    std::replace(why.begin(), why.end(), '\n', ' ');
    throw Error("cannot read " + what + " file: " + (why.empty() ? "unknown format" : why), path);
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
      if (!x.allFinite()) throw Error(what + " file has a non-finite vertex coordinate", path);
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
  if (mesh.triangles.empty()) throw Error(what + " file has no triangles", path);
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
  if (!RunQhull(distinct, false, &hull)) {
    hull = ConvexPolytope();
    if (!RunQhull(distinct, true, &hull)) throw Error("the points' convex hull failed (Qhull)");
  }
  // Planes through the hull's own (unjoggled) vertices, normals kept from Qhull.
  for (size_t k = 0; k < hull.triangles.size(); ++k) {
    double offset = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : hull.vertices)
      offset = std::max(offset, hull.normals[k].dot(v));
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
