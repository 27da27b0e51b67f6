// The code paths the fuzzers drive, shared with the regression test that replays the corpus
// and every input a fuzzer ever crashed on. Each returns normally for any input: invalid input
// must end in manipopt::Error, which is caught here; anything else escapes and fails.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/body_fit.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/obstacle_geometry.h>
#include <manipopt/kinematics/point_cloud.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt::fuzz {

/// A config as YAML text; relative URDF paths resolve against `robots_dir`. A config that
/// loads also has its collision scene built and every body's clearance computed at the start
/// configuration (FCL and the closed forms on whatever shapes and poses the input gives).
inline void LoadConfig(const uint8_t* data, size_t size, const std::string& robots_dir) {
  try {
    const LoadedProblem loaded = LoadProblemFromString(
        std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml", robots_dir);
    if (!loaded.spec.CollisionActive()) return;
    const CollisionScene scene = MakeCollisionScene(loaded.spec, *loaded.robot, *loaded.geometry);
    KinematicsData kinematics(*loaded.robot);
    ComputeForwardKinematics(*loaded.robot, loaded.spec.start.position, &kinematics);
    std::vector<BodyClearance> clearances;
    ComputeClearances(*loaded.robot, kinematics, scene.bodies, scene.obstacles, INFINITY,
                      &clearances, &scene.obstacle_tree);
  } catch (const Error&) {
  }
}

/// A URDF as XML text, with the default and with explicit base and tip links, and the geometry
/// of a chain that loads, with its visual elements (as the viewer loads them).
inline void LoadUrdf(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  GeometryOptions visuals;
  visuals.load_visuals = true;
  for (const char* tip : {"", "tool0", "b"}) {
    try {
      const RobotModel model = RobotModel::FromUrdfString(xml, "", tip, "fuzz.urdf");
      RobotGeometry::FromUrdfString(model, xml, "fuzz.urdf", visuals);
    } catch (const Error&) {
    }
  }
}

/// A geometry file: the first byte picks the format (a point cloud: .xyz, .ply, .pcd; a mesh
/// through assimp: .stl, .obj, .ply, .dae), the rest is its contents. What reads is then made
/// into obstacle parts (voxels, convex pieces) and, for some small meshes, fitted with bodies.
inline void LoadGeometryFile(const uint8_t* data, size_t size) {
  if (size == 0) return;
  static const char* const kNames[] = {"fuzz.xyz", "fuzz.ply", "fuzz.pcd", "fuzz.stl",
                                       "fuzz.obj", "fuzz.ply", "fuzz.dae"};
  const int format = data[0] % 7;
  const std::string contents(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (format == 0) {
      // A path file is text rows of numbers too (end_effector_path.file).
      try {
        ParseTipPathRows(contents, "fuzz.csv", "end_effector_path.file");
      } catch (const Error&) {
      }
    }
    if (format < 3) {
      const std::vector<Eigen::Vector3d> points = ParsePointCloud(contents, kNames[format]);
      VoxelObstacleParts(points, 0.05);
      return;
    }
    const TriangleMesh mesh = ParseMesh(contents, kNames[format]);
    MeshObstacleParts(mesh);
    // Fitting costs ~50 ms here (its volume grid): one mesh input in four, by the first byte.
    if (mesh.triangles.size() <= 500 && data[0] / 7 % 4 == 0) FitBodies(mesh, FitOptions());
  } catch (const Error&) {
  }
}

}  // namespace manipopt::fuzz
