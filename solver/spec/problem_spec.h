// ProblemSpec: everything that defines a planning problem, as plain data. Built from YAML by
// LoadProblemSpec (solver/config_loader.h) or filled in from C++; Validate() checks it against
// the robot and throws manipopt::Error naming the offending key path. docs/config.md documents
// every field and its default.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/core/enum_names.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inverse_kinematics.h>  // FreeAxis, TipTarget
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/obstacle_geometry.h>
#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/kinematics/signed_distance.h>
#include <manipopt/solver/spec/method_options.h>
#include <manipopt/solver/spec/tip_path.h>

namespace manipopt {

class Archive;

struct RobotSpec {
  std::string urdf;  ///< path (relative paths in YAML are resolved against the YAML file)
  std::string base;  ///< empty: the URDF root
  std::string tip;   ///< empty: the default tip
  /// Folders searched for the URDF's package:// URIs before ROS_PACKAGE_PATH and
  /// AMENT_PREFIX_PATH (docs/own_robot.md).
  std::vector<std::string> package_paths;
  /// Positions of movable joints off the chain (a gripper's fingers), by joint name; the others
  /// are held at zero (RobotModel::held_joints).
  std::vector<std::pair<std::string, double>> fixed_joints;
  /// A MoveIt SRDF (path or package:// URI): `group` names its planning group, and positions
  /// may name its group_states. LoadProblem resolves both.
  std::string srdf;
  std::string group;           ///< empty: base and tip as given
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

struct TrajectorySpec {
  double duration = 10.0;  ///< T > 0 [s]
  /// `duration: auto`: the planner sets T from the start and (resolved) goal so that the speed
  /// limits are feasible (AutoDuration in solver/planner.h); `duration` is ignored until then.
  bool auto_duration = false;
  /// Set when the config gives `duration` as a number: the task's time, which retiming never
  /// moves (the limits are then met by the optimiser, or their requirement fails).
  bool duration_given = false;
  int support_states = 11;            ///< N + 1 ≥ 2
  int interpolated_per_interval = 8;  ///< interpolated evaluation points inside each interval
  /// GP power-spectral density Qc: n×n SPD, or empty for qc_scale·I.
  Eigen::MatrixXd qc;
  double qc_scale = 1e5;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// A start or goal state: position required, velocity given or free.
struct BoundarySpec {
  Eigen::VectorXd position;
  /// A group_state of robot.srdf's robot.group named instead of `position`; LoadProblem fills
  /// `position` from it.
  std::string position_name;
  /// Hold the position exactly (the default). Soft priors cannot hold a near-singular start
  /// against the manipulability factors at the paper's Σ_S (docs/config.md explains).
  bool fixed = true;
  /// Goal only, with an end_effector_path (`goal.position: free`, or no goal): the end position
  /// is left to the optimiser. The planner fills `position` with the initialisation's last
  /// configuration, which no prior holds.
  bool position_free = false;
  Eigen::VectorXd velocity;  ///< empty: zero (at rest)
  /// How the velocity is held: exactly (the default: a controller cannot follow a trajectory
  /// that leaves or arrives at another speed than asked), by a soft prior of
  /// velocity_covariance (opt-in), or not at all (`velocity: free`).
  enum class VelocityHold { kExact, kPrior, kFree };
  VelocityHold velocity_hold = VelocityHold::kExact;
  double covariance = 1e-3;           ///< of the position prior (σ² per joint) if not fixed
  double velocity_covariance = 1e-3;  ///< of the velocity prior (kPrior)
  /// Goal only: reach a tip position instead of a configuration (`goal.end_effector`). The
  /// planner then picks the goal configuration among inverse-kinematics solutions (docs/method.md
  /// §8) and holds the tip there with an end-effector factor.
  bool reach = false;
  Eigen::Vector3d end_effector = Eigen::Vector3d::Zero();  ///< [m], base frame
  double end_effector_covariance = 1e-8;                   ///< σ² [m²]
  /// A pose goal: the tip's orientation too (base frame), all of it or one tool axis.
  std::optional<Eigen::Quaterniond> end_effector_orientation;
  FreeAxis end_effector_free_axis = FreeAxis::kNone;
  double end_effector_orientation_covariance = 1e-6;  ///< σ² [rad²]
  /// The requirement's tolerances: position [m] (none: requirements.tip_tolerance) and angle.
  std::optional<double> end_effector_position_tolerance;
  double end_effector_orientation_tolerance = 0.01;  ///< [rad]
  /// Its keys (spec_fields.cc); the goal has end_effector keys of its own.
  void Serialize(Archive* a, bool goal);
};

struct ManipulabilitySpec {
  bool enabled = true;
  double covariance = 1e-4;  ///< Σ_S
  double c = 3e-2;           ///< see docs/config.md for the choice
  /// m_max; none (`auto`): estimate it for the robot (EstimateMaxManipulability).
  std::optional<double> m_max;
  ManipulabilityRows rows = ManipulabilityRows::kAll;
  bool interpolated = true;    ///< also on the interpolated states
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

struct StatePriorSpec {
  int index = 0;                  ///< support state 0..N
  bool mean_from_initial = true;  ///< else `position`
  Eigen::VectorXd position;
  double covariance = 1e-3;
  /// Velocity prior covariance; none: no velocity prior.
  std::optional<double> velocity_covariance;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// An end-effector position goal on one support state (the tip origin, base frame).
struct EndEffectorSpec {
  bool enabled = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Set by the planner for goal.end_effector (not the deprecated top-level key).
  bool from_goal = false;
  /// A pose target (goal.end_effector with an orientation): see BoundarySpec.
  std::optional<Eigen::Quaterniond> orientation;
  FreeAxis free_axis = FreeAxis::kNone;
  double orientation_covariance = 1e-6;      ///< σ² [rad²]
  std::optional<double> position_tolerance;  ///< none: requirements.tip_tolerance
  double orientation_tolerance = 0.01;       ///< [rad]
  int index = -1;                            ///< support state; -1 means the last
  double covariance = 1e-8;    ///< σ² [m²]: σ = 0.1 mm, stiff against the manipulability pull
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// A tip target at a given time (end_effector_waypoints): on the support or interpolated state
/// at that time.
struct TipWaypoint {
  double time = 0.0;  ///< [s] from the start
  TipTarget target;
  std::optional<double> position_tolerance;  ///< none: requirements.tip_tolerance
  double orientation_tolerance = 0.01;       ///< [rad]
  double covariance = 1e-8;                  ///< σ² [m²]
  double orientation_covariance = 1e-6;      ///< σ² [rad²]
  void Serialize(Archive* a);                ///< its keys (spec_fields.cc)
};

struct LimitsSpec {
  bool position = true;
  bool velocity = true;
  bool interpolated = true;
  double covariance = 1e-6;  ///< hinge σ²: stiff
  double margin = 0.0;       ///< μ, moved inside the position limits [rad or m]
  /// Moved inside the speed limits [rad/s or m/s]: the hinge is soft, and between evaluation
  /// points the speed may overshoot it slightly.
  double velocity_margin = 0.03;
  /// Speed limit per joint, or one value for all joints; empty: the URDF's.
  Eigen::VectorXd max_velocity;
  /// Acceleration limit per joint, or one value for all joints [rad/s² or m/s²]; empty: none
  /// (a URDF carries none).
  Eigen::VectorXd max_acceleration;
  /// Moved inside the acceleration limits: the hinge is soft.
  double acceleration_margin = 0.02;
  /// Where the optimum still overshoots a speed limit, stretch its time uniformly until it does
  /// not (the path is unchanged; the duration grows by the overshoot ratio).
  bool retime = true;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

struct InitializationSpec {
  /// kAuto: the planner where there are obstacles to plan around, else the straight line
  /// (ProblemSpec::InitializationKind).
  enum class Kind { kAuto, kStraightLine, kWaypoints, kPlanner };
  Kind kind = Kind::kAuto;
  std::vector<Eigen::VectorXd> waypoints;  ///< interior joint-space waypoints (kWaypoints)
  SamplingPlannerOptions planner;          ///< OMPL RRT-Connect (kPlanner)
  /// Reaching a tip position: how many inverse-kinematics solutions to score, and their seed.
  int ik_solutions = 20;
  unsigned ik_seed = 1;
  /// With the planner: how many of its seeds (planner.seed, planner.seed + 1, …) start a solve
  /// each, beside the straight line; the plan returned is the best (Planner::Plan's rule).
  int candidates = 3;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// Which method plans: the GP trajectory optimiser, or one of the Table I baselines (velocity
/// controllers towards the tip goal, docs/baselines.md).
struct MethodSpec {
  enum class Kind { kGpManipulability, kZhangQp, kChiaveriniDls };
  Kind kind = Kind::kGpManipulability;
  /// The baselines' gains (`baselines.zhang_qp.*`, `baselines.chiaverini_dls.*`); their loop
  /// (step, budget, tolerance) comes from output.dt and the requirements.
  ZhangQpOptions zhang_qp;
  DlsOptions chiaverini_dls;
};

/// The range of first trust-region radii a config may give (solver.initial_trust_region_radius).
constexpr double kMinInitialTrustRegionRadius = 1e-6;
constexpr double kMaxInitialTrustRegionRadius = 1e16;

struct SolverSpec {
  enum class LinearSolver { kAuto, kDenseQr, kDenseNormalCholesky, kSparseNormalCholesky };
  int max_iterations = 200;
  double function_tolerance = 3e-4;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  /// LM's first trust-region radius (Ceres' default 1e4: a nearly Gauss–Newton first step).
  double initial_trust_region_radius = 3e2;  ///< kMinInitialTrustRegionRadius … kMax…
  LinearSolver linear_solver = LinearSolver::kAuto;
  /// Accept a solve stopped by max_iterations (or another limit) before converging, e.g. for
  /// real-time replanning: the `converged` requirement is then met (a warning still says so).
  bool accept_early_stop = false;
  /// Above kCoarseToFineAbove support states, solve first on a grid 4× coarser (recursively)
  /// and start the full solve from its optimum (solver/planner.h).
  bool coarse_to_fine = true;
  /// Worker threads for the candidate solves (initialization.candidates); 0: one per core.
  int threads = 0;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// The most samples an output (trajectory.csv, the dense report) may have over the duration:
/// what output.dt, `duration: auto` and retiming are held to.
constexpr double kMaxOutputSamples = 200000;

struct OutputSpec {
  double dt = 0.02;            ///< dense sampling step of the outputs [s]
  bool viewer = true;          ///< write scene.json and viewer.html beside the other outputs
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// A static obstacle at a pose in the base frame: a box, sphere, cylinder or capsule, or a mesh
/// or point cloud read from a file (MeshObstacle, PointCloudObstacle).
struct ObstacleSpec {
  std::string name;
  Shape shape;  ///< a primitive's
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// A mesh or point-cloud obstacle: the file it was read from and the convex parts it was made
  /// into, in the obstacle's frame (kinematics/obstacle_geometry.h). Null for a primitive.
  std::string file;
  std::shared_ptr<const std::vector<ObstaclePart>> parts;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// \brief A mesh obstacle (STL, OBJ, COLLADA, PLY): the convex hulls of the file's connected
/// pieces, scaled, at `pose`. Throws manipopt::Error naming the file.
ObstacleSpec MeshObstacle(const std::string& name, const std::string& path,
                          const Eigen::Isometry3d& pose,
                          const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// \brief A point-cloud obstacle (.xyz, .ply, .pcd): the occupied voxels of `resolution` [m]
/// in the cloud's frame, at `pose`. Throws manipopt::Error naming the file.
ObstacleSpec PointCloudObstacle(const std::string& name, const std::string& path, double resolution,
                                const Eigen::Isometry3d& pose);

/// A robot collision body given in the config (overriding the URDF's): a sphere or capsule
/// fixed to a link.
struct CollisionBodySpec {
  std::string name;  ///< empty: the link's name
  std::string link;
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
  void Serialize(Archive* a);                                ///< its keys (spec_fields.cc)
};

/// The obstacle hinge factors (active when there are obstacles) and the dense check.
struct CollisionSpec {
  bool enabled = true;
  double epsilon = 0.05;       ///< ε: the clearance the hinge asks for [m]
  double self_epsilon = 0.01;  ///< ε of the self-collision pairs [m]
  double covariance = 1e-6;    ///< Σ_obs (σ² [m²]): stiff, as the limit hinges
  bool interpolated = true;    ///< also on the interpolated states
  /// Bodies replacing the URDF's collision elements; empty: the URDF's.
  std::vector<CollisionBodySpec> bodies;
  /// Chain links whose URDF collision geometry is left out on purpose (an explicit opt-out:
  /// without it, a link whose <collision> elements give no body, e.g. meshes, is an error).
  std::vector<std::string> ignore_links;
  /// Link pairs checked for self-collision (every body of one against every body of the
  /// other); the links must be moved by joints at least two apart.
  std::vector<std::pair<std::string, std::string>> self_pairs;
  /// Without `self_pairs`: kAuto checks the sampled pairs (SampleSelfCollisionPairs) when the
  /// bodies are the URDF's and there are obstacles; kOn always (hand-written bodies too, and in
  /// free space); kOff never. Given `self_pairs` are checked whatever this says.
  enum class SelfCollision { kAuto, kOn, kOff };
  SelfCollision self_collision = SelfCollision::kAuto;
  /// The dense check samples finely enough that no body point moves farther than this [m].
  double check_step = 0.005;
  /// How bodies are fitted to the URDF's collision meshes (docs/collision.md).
  FitOptions fit;
  /// What the dense check measures against the obstacles: the bodies (as the factors do), or
  /// the links' meshes themselves where the URDF gives them.
  enum class CheckGeometry { kBodies, kMeshes };
  CheckGeometry check_geometry = CheckGeometry::kBodies;
  void Serialize(Archive* a);  ///< its keys (spec_fields.cc)
};

/// Hard requirements checked after solving (exit code 1 if one fails).
struct RequirementsSpec {
  double boundary_tolerance = 1e-2;  ///< max |θ − θ_start/goal| at t = 0 and T [rad or m]
  double limit_tolerance = 1e-3;     ///< allowed excess over position/velocity limits
  double tip_tolerance = 1e-3;       ///< max tip distance to end_effector.position [m]
  double min_clearance = 0.0;        ///< least clearance the dense check must find [m]
  void Serialize(Archive* a);        ///< its keys (spec_fields.cc)
};

struct ProblemSpec {
  RobotSpec robot;
  TrajectorySpec trajectory;
  BoundarySpec start;
  BoundarySpec goal;
  ManipulabilitySpec manipulability;
  std::vector<StatePriorSpec> state_priors;
  EndEffectorSpec end_effector;
  std::vector<TipWaypoint> end_effector_waypoints;
  TipPath end_effector_path;
  LimitsSpec limits;
  std::vector<ObstacleSpec> obstacles;
  CollisionSpec collision;
  InitializationSpec initialization;
  MethodSpec planner;
  SolverSpec solver;
  OutputSpec output;
  RequirementsSpec requirements;

  /// Every key of the config, once (spec_fields.cc): what the YAML reader, the range check,
  /// the docs table and Python's defaults visit.
  void Serialize(Archive* a);

  /// \brief Checks every value against its range and every vector against the robot's joint
  /// count, the collision geometry and the feasibility below. Throws manipopt::Error whose
  /// key() is the offending key path (e.g. "start.position").
  /// \param[in] geometry the robot's, read with GeometryOptionsFor(*this) (or
  /// RobotGeometry::None when the URDF's geometry is not used).
  void Validate(const RobotModel& robot, const RobotGeometry& geometry) const;
  /// \brief The part of Validate that checks values, ranges and sizes only (what every factor
  /// and index relies on), without the geometry and feasibility checks below.
  void ValidateRanges(const RobotModel& robot) const;
  /// \brief The part of Validate that checks the collision geometry, when collision is on:
  /// every link's geometry gives bodies (or the link is opted out), and the hinges fit.
  void ValidateGeometry(const RobotModel& robot, const RobotGeometry& geometry) const;
  /// \brief The end_effector_path part of ValidateRanges.
  void ValidateTipPath() const;
  /// \brief The part of Validate that checks the problem can be solved at all: start, goal,
  /// waypoints and prior means within the joint limits (moved in by limits.margin), given
  /// start and goal velocities within the speed limits, start and goal configurations clear of
  /// obstacles and of self-collision by requirements.min_clearance. Throws manipopt::Error.
  /// `scene`: the problem's MakeCollisionScene when the caller has it (else made here).
  void ValidateFeasibility(const RobotModel& robot, const RobotGeometry& geometry,
                           const CollisionScene* scene = nullptr) const;

  /// The end-effector factor's target (end_effector.position and, for a pose, orientation).
  TipTarget EndEffectorTarget() const {
    TipTarget target;
    target.position = end_effector.position;
    target.orientation = end_effector.orientation;
    target.free_axis = end_effector.free_axis;
    return target;
  }
  /// The support state the end-effector goal is on (resolving -1).
  int EndEffectorIndex() const {
    return end_effector.index < 0 ? trajectory.support_states - 1 : end_effector.index;
  }
  /// The acceleration limit of joint j: limits.max_acceleration (one value or per joint), or
  /// +inf when none is set.
  double MaxAcceleration(int j) const {
    if (limits.max_acceleration.size() == 0) return std::numeric_limits<double>::infinity();
    return limits.max_acceleration.size() == 1 ? limits.max_acceleration[0]
                                               : limits.max_acceleration[j];
  }
  bool HasAccelerationLimits() const { return limits.max_acceleration.size() > 0; }
  /// Whether limits.retime may stretch the optimum's time: never with a given duration, timed
  /// waypoints or a tip path, whose times are the task's (the optimiser then holds speeds at
  /// their exact peaks).
  bool MayRetime() const {
    return limits.retime && !trajectory.duration_given && end_effector_waypoints.empty() &&
           !end_effector_path.enabled();
  }

  /// The speed limit of joint j: limits.max_velocity (one value or per joint) or the URDF's.
  double MaxVelocity(const RobotModel& robot, int j) const {
    if (limits.max_velocity.size() == 0) return robot.joints()[j].max_velocity;
    return limits.max_velocity.size() == 1 ? limits.max_velocity[0] : limits.max_velocity[j];
  }
  /// Things a user should know about the problem that are not errors (e.g. a joint without a
  /// speed limit); the report and `manipopt validate` print them.
  std::vector<std::string> Warnings(const RobotModel& robot) const;
  /// True when obstacle factors and the collision check apply.
  /// \brief The initialisation kAuto stands for: kPlanner with obstacles and a goal to plan to
  /// (a configuration or a tip goal, no tip path or timed tip waypoints), else kStraightLine;
  /// any other kind as given.
  InitializationSpec::Kind InitializationKind() const;
  bool CollisionActive() const {
    return collision.enabled && (!obstacles.empty() || !collision.self_pairs.empty() ||
                                 collision.self_collision == CollisionSpec::SelfCollision::kOn);
  }
  /// \brief Whether the self-collision pairs are sampled (CollisionSpec::self_collision).
  bool SamplesSelfPairs() const {
    using S = CollisionSpec::SelfCollision;
    return CollisionActive() && collision.self_pairs.empty() &&
           (collision.self_collision == S::kOn ||
            (collision.self_collision == S::kAuto && collision.bodies.empty()));
  }
  /// Qc as an n×n matrix.
  Eigen::MatrixXd QcMatrix(int num_joints) const;
};

/// The robot bodies (the config's, else the URDF's in `geometry`) and the obstacles of a
/// validated spec.
CollisionScene MakeCollisionScene(const ProblemSpec& spec, const RobotModel& robot,
                                  const RobotGeometry& geometry);

/// \brief How the spec wants the URDF's geometry read: meshes loaded and fitted only when
/// something is checked against them (collision on, no collision.bodies), collision.ignore_links
/// and collision.fit, visuals for output.viewer, package folders `extra_package_paths` (the CLI's
/// --package-path) then robot.package_paths.
GeometryOptions GeometryOptionsFor(const ProblemSpec& spec,
                                   const std::vector<std::string>& extra_package_paths = {});

/// The words the config spells these by (the reader's choices, ToString).
const EnumNames<SolverSpec::LinearSolver>& LinearSolverNames();
const EnumNames<InitializationSpec::Kind>& InitializationNames();
const EnumNames<MethodSpec::Kind>& MethodNames();  ///< gp_manipulability, zhang_qp, chiaverini_dls

inline const char* ToString(SolverSpec::LinearSolver solver) {
  return NameOf(LinearSolverNames(), solver);
}
inline const char* ToString(InitializationSpec::Kind kind) {
  return NameOf(InitializationNames(), kind);
}
inline const char* ToString(MethodSpec::Kind kind) { return NameOf(MethodNames(), kind); }

}  // namespace manipopt
