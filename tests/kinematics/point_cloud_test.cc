// The .xyz, .ply and .pcd readers: every variant gives the same points, and bad files are
// one-line errors naming the file.
#include <manipopt/kinematics/point_cloud.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <manipopt/core/error.h>

#include "test_support.h"

namespace manipopt {
namespace {

using Eigen::Vector3d;
using ::testing::HasSubstr;

const std::vector<Vector3d> kPoints = {{0.5, -0.25, 1.0}, {1.5, 2.0, -3.0}, {-0.125, 0.0, 4.5}};

template <typename T>
void Put(std::string* out, T value, bool big_endian = false) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian) std::reverse(bytes, bytes + sizeof(T));
  out->append(bytes, sizeof(T));
}

std::string BinaryPly(bool big_endian) {
  std::string text = std::string("ply\nformat ") +
                     (big_endian ? "binary_big_endian" : "binary_little_endian") +
                     " 1.0\ncomment from a scanner\nelement vertex 3\nproperty double x\n"
                     "property float y\nproperty float z\nproperty uchar red\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n";
  for (const Vector3d& p : kPoints) {
    Put(&text, p.x(), big_endian);
    Put(&text, static_cast<float>(p.y()), big_endian);
    Put(&text, static_cast<float>(p.z()), big_endian);
    Put<uint8_t>(&text, 200);
  }
  Put<uint8_t>(&text, 3);
  for (int32_t i : {0, 1, 2}) Put(&text, i, big_endian);
  return text;
}

std::string BinaryPcd() {
  std::string text =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
      "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA binary\n";
  for (const Vector3d& p : kPoints) {
    for (int a = 0; a < 3; ++a) Put(&text, static_cast<float>(p[a]));
    Put<uint32_t>(&text, 0xFFFFFF);
  }
  return text;
}

TEST(PointCloudTest, EveryFormatGivesTheSamePoints) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"cloud.xyz", "# x y z\n0.5 -0.25 1\n\n1.5, 2, -3\n-0.125 0 4.5 # last\n"},
      {"cloud.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nproperty uchar intensity\nend_header\n0.5 -0.25 1 7\n1.5 2 -3 7\n"
       "-0.125 0 4.5 7\n"},
      {"little.ply", BinaryPly(false)},
      {"big.PLY", BinaryPly(true)},
      {"cloud.pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
       "POINTS 3\nDATA ascii\n0.5 -0.25 1\n1.5 2 -3\n-0.125 0 4.5\n"},
      {"binary.pcd", BinaryPcd()},
  };
  for (const auto& [name, contents] : files) {
    const std::string path = test::ScratchPath(name);
    std::ofstream(path, std::ios::binary) << contents;
    const std::vector<Vector3d> points = ReadPointCloud(path);
    ASSERT_EQ(points.size(), kPoints.size()) << name;
    for (size_t i = 0; i < points.size(); ++i) {
      EXPECT_LT((points[i] - kPoints[i]).norm(), 1e-12) << name << " point " << i;
    }
  }
}

TEST(PointCloudTest, BadFilesAreOneLineErrors) {
  const std::string truncated_ply = BinaryPly(false).substr(0, BinaryPly(false).size() - 20);
  const std::string truncated_pcd = BinaryPcd().substr(0, BinaryPcd().size() - 5);
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"empty.xyz", "", "no points"},
      {"comments.xyz", "# nothing\n\n", "no points"},
      {"two.xyz", "1 2\n", "three numbers"},
      {"nan.xyz", "1 2 3\nnan 0 0\n", "non-finite"},
      {"inf.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA ascii\ninf 0 0\n",
       "non-finite"},
      {"truncated.ply", truncated_ply, "truncated"},
      {"truncated.pcd", truncated_pcd, "truncated"},
      {"header.ply",
       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n2\n",
       "x, y and z"},
      {"noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "end_header"},
      {"magic.ply", "plx\n", "not a PLY"},
      {"format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n", "format"},
      {"short.ply",
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nend_header\n1 2 3\n",
       "truncated"},
      {"compressed.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\nDATA binary_compressed\n",
       "not supported"},
      {"nodata.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 1\n", "DATA"},
      {"huge_count.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n",
       "more than"},
      {"cloud.las", "1 2 3\n", "unknown point-cloud format"},
  };
  for (const auto& [name, contents, part] : cases) {
    const std::string path = test::ScratchPath(name);
    std::ofstream(path, std::ios::binary) << contents;
    try {
      ReadPointCloud(path);
      ADD_FAILURE() << name << " was read";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), path) << name;
      EXPECT_THAT(e.what(), HasSubstr(part)) << name;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ReadPointCloud(test::ScratchPath("missing.xyz")), Error);
  EXPECT_THROW(ReadPointCloud(::testing::TempDir()), Error);
}

}  // namespace
}  // namespace manipopt
