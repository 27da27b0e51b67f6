// A robot description with meshes, as users bring them: found through each package mechanism,
// its fitted bodies checked against its meshes from `inspect --json` alone (as an independent
// program would), and plans among primitive, mesh and point-cloud obstacles.
#include <filesystem>
#include <fstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include <manipopt/kinematics/mesh.h>

#include "cli/cli_support.h"

namespace manipopt {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kRobots = std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots";
const std::string kUrdf = kRobots + "/example_arm_description/urdf/example_arm.urdf";
const std::string kMeshes = kRobots + "/example_arm_description/meshes/";

CliRun WithEnv(const std::string& env, const std::string& arguments) {
  return RunBinary("env -u ROS_PACKAGE_PATH -u AMENT_PREFIX_PATH " + env + " " + MANIPOPT_CLI,
                   arguments);
}

Eigen::Vector3d Vector(const YAML::Node& node) {
  return Eigen::Vector3d(node[0].as<double>(), node[1].as<double>(), node[2].as<double>());
}

// The largest distance of a vertex of each link's mesh outside the union of that link's
// bodies, read from the JSON: capsule cores along their local z, centred at `position`.
double WorstUncoveredVertex(const YAML::Node& inspection) {
  const std::map<std::string, std::string> mesh_of = {{"base_link", "base.stl"},
                                                      {"shoulder_link", "shoulder.stl"},
                                                      {"upper_arm_link", "upper_arm.stl"},
                                                      {"forearm_link", "forearm.obj"},
                                                      {"wrist_link", "wrist.stl"}};
  double worst = -INFINITY;
  for (const auto& [link, file] : mesh_of) {
    const TriangleMesh mesh = ReadMesh(kMeshes + file);  // the URDF's origins are identity
    int bodies = 0;
    for (const Eigen::Vector3d& v : mesh.vertices) {
      double least = INFINITY;
      for (const YAML::Node& body : inspection["collision_bodies"]) {
        if (body["link"].as<std::string>() != link) continue;
        ++bodies;
        const YAML::Node q = body["quaternion_xyzw"];
        const Eigen::Quaterniond rotation(q[3].as<double>(), q[0].as<double>(), q[1].as<double>(),
                                          q[2].as<double>());
        const Eigen::Vector3d local = rotation.inverse() * (v - Vector(body["position"]));
        const double half = 0.5 * body["length"].as<double>();
        const Eigen::Vector3d core(0, 0, std::clamp(local.z(), -half, half));
        least = std::min(least, (local - core).norm() - body["radius"].as<double>());
      }
      EXPECT_GT(bodies, 0) << link;
      worst = std::max(worst, least);
    }
  }
  return worst;
}

TEST(RobotDescriptionCliTest, PackagesAreFoundEachWayAndTheBodiesCoverTheMeshes) {
  const std::string inspect = "inspect --robot " + kUrdf + " --q 0,0.3,0.5,0 --collision --json";
  // An AMENT_PREFIX_PATH prefix has the package under share/.
  const fs::path prefix = TempPath("prefix");
  fs::remove_all(prefix);
  fs::create_directories(prefix / "share");
  fs::create_directory_symlink(kRobots + "/example_arm_description",
                               prefix / "share/example_arm_description");
  for (const std::string& env : {"ROS_PACKAGE_PATH=/nonexistent:" + kRobots,
                                 "ROS_PACKAGE_PATH=" + kRobots + "/example_arm_description",
                                 "AMENT_PREFIX_PATH=" + prefix.string(), std::string("")}) {
    const CliRun run = WithEnv(env, inspect + (env.empty() ? " --package-path " + kRobots : ""));
    ASSERT_EQ(run.exit_code, 0) << env << ": " << run.err;
    EXPECT_EQ(run.err, "");
    const YAML::Node json = YAML::Load(run.out);
    EXPECT_LE(WorstUncoveredVertex(json), 1e-6) << env;
    ASSERT_EQ(json["collision_meshes"].size(), 5u);
    for (const YAML::Node& link : json["collision_meshes"]) {
      EXPECT_LE(link["max_vertex_outside"].as<double>(), 1e-9);
      EXPECT_LT(link["volume_ratio"].as<double>(), 2.6) << link["link"].as<std::string>();
      EXPECT_GE(link["volume_ratio"].as<double>(), 1.0);
    }
  }
  // Not found: one line naming the URI and where it looked.
  const CliRun missing = WithEnv("ROS_PACKAGE_PATH=/nonexistent", inspect);
  ExpectUsageError(missing, "package://example_arm_description/meshes/base.stl");
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent"));
  // The table names the meshes and the fit.
  const CliRun table = WithEnv(
      "", "inspect --robot " + kUrdf + " --q 0,0,0,0 --collision --package-path " + kRobots);
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("collision meshes and the bodies fitted to them"));
  EXPECT_THAT(table.out, HasSubstr("package://example_arm_description/meshes/upper_arm.stl"));
}

void WriteCrateFiles(const std::string& stl, const std::string& xyz, const std::string& ply) {
  // The crate of the example scenario (0.3 × 0.4 × 0.3 m, centred): a binary STL box and its
  // surface sampled every 1 cm.
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.emplace_back(k & 1 ? 0.15 : -0.15, k & 2 ? 0.2 : -0.2, k & 4 ? 0.15 : -0.15);
  }
  const ConvexPolytope hull = ConvexHull(corners);
  std::ofstream out(stl, std::ios::binary);
  out << std::string(80, ' ');
  const uint32_t count = static_cast<uint32_t>(hull.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : hull.triangles) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a)
        values[3 + 3 * k + a] = static_cast<float>(hull.vertices[t[k]][a]);
    out.write(reinterpret_cast<const char*>(values), sizeof(values));
    out.write("\0\0", 2);
  }
  std::vector<Eigen::Vector3d> surface;
  for (double x = -0.15; x <= 0.15 + 1e-9; x += 0.01)
    for (double y = -0.2; y <= 0.2 + 1e-9; y += 0.01)
      for (double z = -0.15; z <= 0.15 + 1e-9; z += 0.01) {
        const bool on_face = std::abs(std::abs(x) - 0.15) < 1e-9 ||
                             std::abs(std::abs(y) - 0.2) < 1e-9 ||
                             std::abs(std::abs(z) - 0.15) < 1e-9;
        if (on_face) surface.emplace_back(x, y, z);
      }
  std::ofstream text(xyz);
  for (const Eigen::Vector3d& p : surface) text << p.x() << " " << p.y() << " " << p.z() << "\n";
  std::ofstream binary(ply, std::ios::binary);
  binary << "ply\nformat binary_little_endian 1.0\nelement vertex " << surface.size()
         << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const Eigen::Vector3d& p : surface) {
    const float v[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z())};
    binary.write(reinterpret_cast<const char*>(v), sizeof(v));
  }
}

TEST(RobotDescriptionCliTest, PlansAmongPrimitiveMeshAndPointCloudObstaclesAreCollisionFree) {
  const std::string stl = TempPath("crate.stl"), xyz = TempPath("crate.xyz"),
                    ply = TempPath("crate.ply");
  WriteCrateFiles(stl, xyz, ply);
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/example_arm_around_box.yaml";
  const std::string crate = "obstacles.0=";
  for (const std::string& obstacle :
       {std::string(""),
        "--set '" + crate + "{name: crate, shape: mesh, file: " + stl +
            ", position: [0.55, 0, 0.15]}'",
        "--set '" + crate + "{name: crate, shape: point_cloud, file: " + xyz +
            ", resolution: 0.02, position: [0.55, 0, 0.15]}'",
        "--set '" + crate + "{name: crate, shape: point_cloud, file: " + ply +
            ", resolution: 0.02, position: [0.55, 0, 0.15]}'"}) {
    const std::string out = TempPath("out");
    const CliRun run = WithEnv("", "solve " + scenario + " --out " + out + " --json " + obstacle);
    EXPECT_EQ(run.exit_code, 0) << obstacle << ": " << run.err;
    const YAML::Node report = YAML::Load(run.out);
    EXPECT_GE(report["min_clearance"]["optimized"].as<double>(), 0.0) << obstacle;
  }
}

TEST(RobotDescriptionCliTest, TheDenseCheckCanMeasureTheMeshesThemselves) {
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/example_arm_around_box.yaml";
  const CliRun bodies = WithEnv("", "solve " + scenario + " --out " + TempPath("b") + " --json");
  const CliRun meshes = WithEnv("", "solve " + scenario + " --out " + TempPath("m") +
                                        " --json --set collision.check_geometry=meshes");
  ASSERT_EQ(bodies.exit_code, 0) << bodies.err;
  ASSERT_EQ(meshes.exit_code, 0) << meshes.err;
  const YAML::Node by_bodies = YAML::Load(bodies.out)["min_clearance"];
  const YAML::Node by_meshes = YAML::Load(meshes.out)["min_clearance"];
  EXPECT_THAT(by_bodies["geometry"].as<std::string>(), HasSubstr("bodies fitted"));
  EXPECT_THAT(by_meshes["geometry"].as<std::string>(), HasSubstr("collision meshes"));
  // The same plan; its meshes lie inside the bodies, so they are at least as clear.
  EXPECT_GE(by_meshes["optimized"].as<double>(), by_bodies["optimized"].as<double>() - 1e-9);
  EXPECT_THAT(by_meshes["where"].as<std::string>(), HasSubstr("(mesh)"));
  ExpectUsageError(WithEnv("", "validate " + scenario + " --set collision.check_geometry=hulls"),
                   "collision.check_geometry");
}

TEST(RobotDescriptionCliTest, BadObstacleFilesAreOneLineErrorsNamingTheKey) {
  const std::string scenario =
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/example_arm_around_box.yaml";
  const std::string empty = TempPath("empty.ply"), bad = TempPath("bad.stl");
  std::ofstream(empty).close();
  std::ofstream(bad) << "solid nothing here\n";
  for (const std::string& obstacle :
       {"{name: c, shape: point_cloud, file: " + empty + ", resolution: 0.02}",
        std::string("{name: c, shape: point_cloud, file: /nonexistent.xyz, resolution: 0.02}"),
        "{name: c, shape: mesh, file: " + bad + "}",
        std::string("{name: c, shape: mesh, file: /nonexistent.stl}")}) {
    const CliRun run =
        WithEnv("", "validate " + scenario + " --set 'obstacles.0=" + obstacle + "'");
    ExpectUsageError(run, "obstacles.0.file");
  }
  ExpectUsageError(
      WithEnv("", "validate " + scenario +
                      " --set 'obstacles.0={name: c, shape: point_cloud, file: " + empty + "}'"),
      "obstacles.0.resolution");
  ExpectUsageError(
      WithEnv("", "validate " + scenario +
                      " --set 'obstacles.0={name: c, shape: box, size: [1, 1, 1], file: x.stl}'"),
      "obstacles.0.file");
}

}  // namespace
}  // namespace manipopt
