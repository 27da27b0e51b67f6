// The robot's collision bodies (spheres and capsules fixed to chain links), the obstacles of a
// scene, and the clearances between them (and between chosen body pairs) at a configuration.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/mesh.h>
#include <manipopt/kinematics/obstacle_tree.h>
#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/kinematics/signed_distance.h>

namespace manipopt {

/// The most hinges (bodies plus self-collision body pairs) one point may have: what a scene may
/// hold (the obstacle factor gives each a residual).
constexpr int kMaxCollisionHinges = 256;

/// \brief A collision body: a sphere or capsule fixed to a link of the chain.
struct RobotBody {
  RobotBody(std::string name, int link, const Eigen::Isometry3d& origin, const Shape& shape);
  std::string name;
  int link;                  ///< index into RobotModel::links()
  Eigen::Isometry3d origin;  ///< in the link frame
  BodyGeometry geometry;
  double bounding_radius;  ///< of the shape about its origin (kept: queries test it often)
};

/// \brief A static obstacle in the base frame.
struct Obstacle {
  /// \param[in] group the obstacle this is a part of (a mesh's convex piece, a point cloud's
  /// voxel), shared by its parts; −1: a whole obstacle, its own group.
  Obstacle(std::string name, const Shape& shape, const Eigen::Isometry3d& pose, int group = -1);
  std::string name;
  int group;  ///< parts of one obstacle share it (ComputeNearestClearances); −1: none
  Eigen::Isometry3d pose;
  Eigen::Isometry3d pose_inverse;  ///< base frame → obstacle frame
  Geometry geometry;
  double bounding_radius;  ///< of the shape about its origin
};

/// \brief A link's collision meshes as one FCL bounding-volume hierarchy (OBBRSS), for the dense
/// check against the robot's real geometry (collision.check_geometry: meshes).
struct RobotMesh {
  RobotMesh(std::string name, int link, std::shared_ptr<const TriangleMesh> mesh);
  std::string name;                          ///< the link's
  int link;                                  ///< index into RobotModel::links()
  std::shared_ptr<const TriangleMesh> mesh;  ///< in the link frame
  std::shared_ptr<const fcl::CollisionGeometry<double>> bvh;
  Eigen::Vector3d centre;  ///< of a sphere (link frame) around the mesh
  double radius;
};

/// \brief The robot's bodies, the obstacles and the self-collision pairs of a problem: what the
/// obstacle factors, the dense check and the sampling planner query.
struct CollisionScene {
  std::vector<RobotBody> bodies;
  /// When not empty, the dense check measures these links' clearance to the obstacles with
  /// their meshes instead of their bodies (the factors always use the bodies).
  std::vector<RobotMesh> meshes;
  std::vector<Obstacle> obstacles;
  std::vector<std::pair<int, int>> self_pairs;  ///< body index pairs checked for self-collision
  /// What making the scene left out and a plan's report should say (a sampled self-collision
  /// pair in contact at the start, say).
  std::vector<std::string> warnings;
  /// What the bodies (and meshes) are, in the user's terms: the report's checked_geometry.
  std::string checked_geometry;
  /// The broadphase over `obstacles` (MakeCollisionScene builds it; after changing `obstacles`
  /// build it again). Consumers take it through CurrentTree(), which checks it exactly.
  ObstacleTree obstacle_tree;
};

/// \brief The scene's obstacle tree if it indexes the scene's obstacles exactly
/// (ObstacleTree::Indexes, O(n)), else nullptr, so that clearances scan every obstacle and stay
/// exact. Call it once per trajectory or solve, not per query.
const ObstacleTree* CurrentTree(const CollisionScene& scene);

/// \brief A lower bound on the signed distance between the body at `pose` and the obstacle,
/// from closed-form point distances only: exact for a sphere, and for a capsule exact when its
/// nearest point is an end of its core and close when the core lies along a face. The clearance
/// functions skip the exact (GJK) query of a pair whose bound is beyond their cutoff.
double DistanceLowerBound(const RobotBody& body, const Eigen::Isometry3d& pose,
                          const Obstacle& obstacle);

/// Every collision body the URDF gives the chain's links (its primitives and the bodies fitted
/// to its meshes), named "<link>" (or "<link>/<k>" for a link's k-th body when it has several),
/// except those of the links in `ignore_links` and, unless `fixed_to_base`, those of links no
/// joint moves (their clearance cannot change; docs/collision.md).
std::vector<RobotBody> BodiesFromUrdf(const RobotModel& model, const RobotGeometry& geometry,
                                      const std::vector<std::string>& ignore_links = {},
                                      bool fixed_to_base = false);

/// Each moving link's collision meshes (those the URDF gives and RobotGeometry loaded), except
/// the links in `ignore_links`.
std::vector<RobotMesh> MeshesFromUrdf(const RobotModel& model, const RobotGeometry& geometry,
                                      const std::vector<std::string>& ignore_links = {});

/// \brief The least clearance between the meshes at the configuration in `data` and the
/// obstacles (+inf without), and which pair has it. Separated: FCL's exact mesh distance. In
/// contact: minus the depth of the mesh vertex deepest inside the obstacle (0 when no vertex
/// is inside, e.g. an edge through a thin obstacle): a collision either way.
double LeastMeshClearance(const RobotModel& model, const KinematicsData& data,
                          const std::vector<RobotMesh>& meshes,
                          const std::vector<Obstacle>& obstacles, int* mesh, int* obstacle);

/// \brief One body's clearance: the signed distance to its nearest obstacle.
struct BodyClearance {
  double distance = std::numeric_limits<double>::infinity();  ///< +inf: nothing within range
  int obstacle = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();      ///< witness on the body (world)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< ∂distance/∂(body translation)
};

/// \brief The clearance of each body at the configuration in `data` (after
/// ComputeForwardKinematics). Obstacles that cannot come within `range` of a body (its
/// bounding sphere's centre is more than range + radius from them: the broadphase) are
/// skipped; a body with none in range keeps distance +inf. With `tree` (an ObstacleTree over
/// these obstacles) and 100 obstacles or more, only those it finds within range are looked at.
/// \param[out] clearances resized to bodies.size().
void ComputeClearances(const RobotModel& model, const KinematicsData& data,
                       const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                       double range, std::vector<BodyClearance>* clearances,
                       const ObstacleTree* tree = nullptr);

/// \brief The clearances of each body to its `per_body` nearest obstacles within `range`, as
/// ComputeClearances finds the nearest one, where the parts of one obstacle (Obstacle::group)
/// count as one obstacle, at its nearest part: body b's are (*clearances)[b·per_body + k],
/// nearest first, the unused slots at distance +inf. A body between two obstacles (a shelf's
/// boards, a cage's walls) needs both: pushed away from the nearer one alone, it can be pushed
/// into the other.
/// \param[out] clearances resized to bodies.size() · per_body.
void ComputeNearestClearances(const RobotModel& model, const KinematicsData& data,
                              const std::vector<RobotBody>& bodies,
                              const std::vector<Obstacle>& obstacles, double range, int per_body,
                              std::vector<BodyClearance>* clearances,
                              const ObstacleTree* tree = nullptr);

/// \brief The least clearance over all bodies and obstacles at the configuration in `data`
/// (+inf without obstacles), and which pair has it. Pairs that cannot beat the least found so
/// far are skipped, so this costs far fewer distance queries than ComputeClearances.
double LeastClearance(const RobotModel& model, const KinematicsData& data,
                      const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                      int* body, int* obstacle, const ObstacleTree* tree = nullptr);

/// \brief Whether every body is farther than `needed` from every obstacle at the configuration
/// in `data`: the least clearance is above `needed`. It stops at the first body nearer, so a
/// state that fails (most of a sampling planner's, among clutter) costs a fraction of
/// LeastClearance. With `first_try`, the body it names is tested first and, on a failure, it is
/// set to the body that failed: neighbouring states tend to fail on the same body.
bool ClearOfObstacles(const RobotModel& model, const KinematicsData& data,
                      const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                      double needed, const ObstacleTree* tree = nullptr, int* first_try = nullptr);

/// \brief The clearance between two robot bodies (self-collision).
struct PairClearance {
  double distance = std::numeric_limits<double>::infinity();  ///< +inf: not within range
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();          ///< witness on body a (world)
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();          ///< witness on body b (world)
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< moving a along it increases distance
};

/// \brief The clearance of each body pair (indices into bodies) at the configuration in
/// `data`; pairs whose bounding spheres are farther apart than `range` keep +inf.
/// \param[out] clearances resized to pairs.size().
void ComputePairClearances(const RobotModel& model, const KinematicsData& data,
                           const std::vector<RobotBody>& bodies,
                           const std::vector<std::pair<int, int>>& pairs, double range,
                           std::vector<PairClearance>* clearances);

/// \brief Whether no body pair (indices into bodies) touches at the configuration in `data`
/// (every distance above 0), stopping at the first that does.
bool PairsApart(const RobotModel& model, const KinematicsData& data,
                const std::vector<RobotBody>& bodies,
                const std::vector<std::pair<int, int>>& pairs);

/// The world pose of a body at the configuration in `data`.
Eigen::Isometry3d BodyPose(const RobotModel& model, const KinematicsData& data,
                           const RobotBody& body);

}  // namespace manipopt
