// Mesh files through assimp, enclosed volumes, convex hulls and their signed distance.
#include <manipopt/kinematics/mesh.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <unistd.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/core/random.h>

#include "test_support.h"

namespace manipopt {
namespace {

using Eigen::Vector3d;
using ::testing::HasSubstr;

std::string Temp(const std::string& name) { return test::ScratchPath(name); }

// The 12 triangles of an axis-aligned box [lo, hi], facing outwards.
std::vector<std::array<Vector3d, 3>> BoxTriangles(const Vector3d& lo, const Vector3d& hi) {
  std::vector<Vector3d> v;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        v.emplace_back(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z());
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
  std::vector<std::array<Vector3d, 3>> t;
  for (const auto& f : faces) {
    t.push_back({v[f[0]], v[f[1]], v[f[2]]});
    t.push_back({v[f[0]], v[f[2]], v[f[3]]});
  }
  return t;
}

void WriteAsciiStl(const std::string& path, const std::vector<std::array<Vector3d, 3>>& tris) {
  std::ofstream out(path);
  out << "solid test\n";
  for (const auto& t : tris) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (const Vector3d& p : t) out << "vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid test\n";
}

void WriteBinaryStl(const std::string& path, const std::vector<std::array<Vector3d, 3>>& tris) {
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const uint32_t count = static_cast<uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : tris) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) values[3 + 3 * k + a] = static_cast<float>(t[k][a]);
    out.write(reinterpret_cast<const char*>(values), sizeof(values));
    const uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

TEST(MeshTest, ReadsAsciiAndBinaryStlAndObjWithTheSameGeometry) {
  const auto tris = BoxTriangles(Vector3d(-0.1, -0.2, 0.0), Vector3d(0.3, 0.2, 0.5));
  WriteAsciiStl(Temp("box_ascii.stl"), tris);
  WriteBinaryStl(Temp("box_binary.stl"), tris);
  {
    std::ofstream obj(Temp("box.obj"));
    for (const auto& t : tris)
      for (const Vector3d& p : t) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (size_t i = 0; i < tris.size(); ++i)
      obj << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
  }
  for (const char* name : {"box_ascii.stl", "box_binary.stl", "box.obj"}) {
    const TriangleMesh mesh = ReadMesh(Temp(name));
    EXPECT_EQ(mesh.vertices.size(), 8u) << name;  // equal positions merged
    EXPECT_EQ(mesh.triangles.size(), 12u) << name;
    EXPECT_NEAR(EnclosedVolume(mesh), 0.4 * 0.4 * 0.5, 1e-6) << name;
  }
}

TEST(MeshTest, TransformedAppliesScaleThenPoseAndKeepsTrianglesOutward) {
  WriteAsciiStl(Temp("unit.stl"), BoxTriangles(Vector3d::Zero(), Vector3d::Ones()));
  const TriangleMesh mesh = ReadMesh(Temp("unit.stl"));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Vector3d(1, 2, 3);
  pose.linear() = Eigen::AngleAxisd(0.7, Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh moved = mesh.Transformed(pose, Vector3d(2, 1, -0.5));
  EXPECT_NEAR(EnclosedVolume(moved), 1.0, 1e-9);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vector3d expected = pose * Vector3d(mesh.vertices[v].cwiseProduct(Vector3d(2, 1, -0.5)));
    EXPECT_LT((moved.vertices[v] - expected).norm(), 1e-12);
  }
}

TEST(MeshTest, BadFilesAreOneLineErrorsNamingTheFile) {
  auto expect_error = [](const std::string& path, const std::string& part) {
    try {
      ReadMesh(path, "mesh");
      ADD_FAILURE() << path << " was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_THAT(e.message(), HasSubstr(part)) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  };
  expect_error(Temp("missing.stl"), "cannot read");
  std::ofstream(Temp("empty.stl")).close();
  expect_error(Temp("empty.stl"), "mesh file");
  std::ofstream(Temp("garbage.stl")) << "this is not a mesh\n\x01\x02";
  expect_error(Temp("garbage.stl"), "mesh file");
  std::ofstream(Temp("nan.stl")) << "solid x\nfacet normal 0 0 0\nouter loop\nvertex nan 0 0\n"
                                    "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid x\n";
  expect_error(Temp("nan.stl"), "mesh file");
  expect_error(::testing::TempDir(), "not a regular file");
  // A 600 MB (sparse) file is refused before it is read.
  std::ofstream(Temp("huge.stl")).close();
  ASSERT_EQ(truncate(Temp("huge.stl").c_str(), 600L << 20), 0);
  expect_error(Temp("huge.stl"), "larger than 512 MB");
  std::remove(Temp("huge.stl").c_str());
}

TEST(ConvexHullTest, HullOfABoxAndPointsInsideIsTheBoxAndItsDistanceTheBoxs) {
  std::mt19937 rng(3);
  UniformReal u(-1.0, 1.0);
  std::vector<Vector3d> points;
  const Vector3d half(0.3, 0.2, 0.1);
  for (int x = -1; x <= 1; x += 2)
    for (int y = -1; y <= 1; y += 2)
      for (int z = -1; z <= 1; z += 2) points.push_back(half.cwiseProduct(Vector3d(x, y, z)));
  for (int i = 0; i < 200; ++i)
    points.push_back(0.99 * half.cwiseProduct(Vector3d(u(rng), u(rng), u(rng))));
  const ConvexPolytope hull = ConvexHull(points);
  EXPECT_EQ(hull.vertices.size(), 8u);
  EXPECT_NEAR(hull.volume, 8 * half.prod(), 1e-12);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d p(u(rng), u(rng), u(rng));
    const Vector3d q = p.cwiseAbs() - half;
    const double box = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    Vector3d gradient;
    EXPECT_NEAR(hull.SignedDistance(p, &gradient), box, 1e-12) << p.transpose();
    EXPECT_NEAR(gradient.norm(), 1.0, 1e-12);
    // The gradient against central differences (away from the box's ridges).
    const double h = 1e-7;
    Vector3d numeric, unused;
    for (int k = 0; k < 3; ++k) {
      Vector3d a = p, b = p;
      a[k] += h, b[k] -= h;
      numeric[k] = (hull.SignedDistance(a, &unused) - hull.SignedDistance(b, &unused)) / (2 * h);
    }
    const Vector3d sorted = (q.array() - q.maxCoeff()).abs();
    int near_ridge = 0;
    for (int k = 0; k < 3; ++k) near_ridge += sorted[k] < 1e-5;
    if (near_ridge == 1) {
      EXPECT_LT((numeric - gradient).norm(), 1e-5) << p.transpose();
    }
  }
}

TEST(ConvexHullTest, FlatAndTooFewPointsAreHandled) {
  // Coplanar points still get a (zero-thickness) hull; fewer than four distinct points do not.
  std::vector<Vector3d> flat;
  for (int i = 0; i < 10; ++i) flat.emplace_back(std::cos(i), std::sin(i), 0.0);
  const ConvexPolytope hull = ConvexHull(flat);
  EXPECT_NEAR(hull.volume, 0.0, 1e-6);
  Vector3d g;
  EXPECT_NEAR(hull.SignedDistance(Vector3d(0, 0, 0.5), &g), 0.5, 1e-6);
  EXPECT_THROW(
      ConvexHull({Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitX(), Vector3d::UnitY()}),
      Error);
  EXPECT_THROW(
      ConvexHull({Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY(), Vector3d(NAN, 0, 0)}),
      Error);
}

TEST(ConnectedPiecesTest, SeparateShellsAreSeparatePieces) {
  TriangleMesh mesh;
  for (const auto& box : {BoxTriangles(Vector3d::Zero(), Vector3d::Ones()),
                          BoxTriangles(Vector3d(3, 0, 0), Vector3d(4, 1, 1))}) {
    for (const auto& t : box) {
      std::array<int, 3> indices{};
      for (int k = 0; k < 3; ++k) {
        int found = -1;
        for (size_t v = 0; v < mesh.vertices.size(); ++v) {
          if (mesh.vertices[v] == t[k]) found = static_cast<int>(v);
        }
        if (found < 0) {
          found = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back(t[k]);
        }
        indices[k] = found;
      }
      mesh.triangles.push_back(indices);
    }
  }
  const auto pieces = ConnectedPieces(mesh);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_EQ(pieces[0].size(), 8u);
  EXPECT_EQ(pieces[1].size(), 8u);
  EXPECT_NEAR(EnclosedVolume(mesh), 2.0, 1e-12);
}

}  // namespace
}  // namespace manipopt
