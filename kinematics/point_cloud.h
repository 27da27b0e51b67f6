// Point-cloud files: `.xyz` text, `.ply` (ASCII and binary) and `.pcd` (ASCII and binary), the
// formats depth cameras and PCL write. Only the points' x, y, z are read.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace manipopt {

/// The largest mesh or point-cloud file manipopt reads [bytes]: bigger files are refused
/// before reading (a robot link's mesh is a few MB, a 100 000-point cloud a few).
constexpr long kMaxGeometryFileBytes = 512L << 20;

/// The most points a cloud file may hold.
constexpr long kMaxCloudPoints = 20000000;

/// \brief The points of a `.xyz` ("x y z" per line; blank lines and '#' comments skipped),
/// `.ply` or `.pcd` file, chosen by the extension. Throws manipopt::Error naming the file (and
/// the line, for text) for a missing, too large, empty, truncated or malformed file, a header
/// it cannot read (e.g. PCD's binary_compressed) and any non-finite coordinate.
std::vector<Eigen::Vector3d> ReadPointCloud(const std::string& path);

/// The same from the file's contents (for tests and fuzzing); `name` gives the format by its
/// extension and names the source in errors.
std::vector<Eigen::Vector3d> ParsePointCloud(const std::string& contents, const std::string& name);

/// \brief A PLY file's vertices (as ParsePointCloud reads them) and, into `faces` when given,
/// its faces' vertex index lists (not yet checked against the vertex count).
std::vector<Eigen::Vector3d> ParsePly(const std::string& contents, const std::string& name,
                                      std::vector<std::vector<int>>* faces);

}  // namespace manipopt
