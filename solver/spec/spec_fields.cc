// The config's fields, written once: every key of a scenario YAML with its member, range and
// meaning, in the order of docs/config.md's key table. Keys whose forms no leaf type expresses
// (a shape and its sizes, an orientation as a quaternion or roll-pitch-yaw) are declared with
// Key and read by their section's Read hook, here beside them.
#include <cmath>
#include <string>

#include <manipopt/core/error.h>
#include <manipopt/solver/spec/archive.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {
namespace {

// Bounds that keep every derived quantity (Δ^{-3/2}, Qc⁻¹, 1/σ) finite in double precision.
Field Covariance(const char* name) { return Field(name).Range(1e-15, 1e15); }
Field Positive(const char* name) { return Field(name).Above(0.0); }
Field NonNegative(const char* name) {
  return Field(name).Range(0.0, std::numeric_limits<double>::infinity());
}
Field Angle(const char* name) {
  return Field(name).Above(0.0, 3.14159).Message("must be a number in (0, π) [rad]");
}
// Joint positions beyond this are no configuration (rad or m), speeds beyond it no motion.
Field JointPositions(const char* name) {
  return Field(name).PerJoint().Range(-1e4, 1e4).Message(
      "values must be at most 10000 in magnitude");
}
Field JointSpeeds(const char* name) {
  return Field(name).PerJoint().Range(-1e6, 1e6).Message(
      "values must be at most 1e+06 in magnitude");
}

const std::vector<std::pair<FreeAxis, const char*>> kFreeAxes = {
    {FreeAxis::kX, "x"}, {FreeAxis::kY, "y"}, {FreeAxis::kZ, "z"}};

// R = Rz(yaw)·Ry(pitch)·Rx(roll): URDF's and ROS's fixed-axis roll, pitch, yaw.
Eigen::Quaterniond FromRpy(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
}

// A tip target's position and orientation (a unit quaternion [qx, qy, qz, qw] or rpy), and
// whether its free axis has an orientation to keep.
void ReadTip(const ConfigNode& node, TipTarget* target) {
  if (!node.Has("position")) node.Fail("position", "is required");
  target->position = node["position"].Vector(3, "needs 3 values (x, y, z)");
  if (node.Has("orientation") && node.Has("rpy")) {
    node["rpy"].Fail("give orientation or rpy, not both");
  }
  if (node.Has("orientation")) {
    const Eigen::VectorXd q = node["orientation"].Vector(4, "needs 4 values (qx, qy, qz, qw)");
    // Rounded quaternions as people type them are fine; anything further from unit is a typo.
    if (std::abs(q.norm() - 1.0) > 1e-2) {
      node["orientation"].Fail("must be a unit quaternion [qx, qy, qz, qw]");
    }
    target->orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  }
  if (node.Has("rpy"))
    target->orientation = FromRpy(node["rpy"].Vector(3, "needs 3 values (roll, pitch, yaw) [rad]"));
  if (node.Has("free_axis") && !target->orientation) {
    node["free_axis"].Fail("needs an orientation (or rpy) whose axis it keeps");
  }
}

// A pose from `position` [x, y, z] and `rpy` or `quaternion` [x, y, z, w]; identity by default.
void ReadPose(const ConfigNode& node, Eigen::Isometry3d* pose) {
  *pose = Eigen::Isometry3d::Identity();
  if (node.Has("position"))
    pose->translation() = node["position"].Vector(3, "needs 3 values (x, y, z)");
  if (node.Has("rpy") && node.Has("quaternion")) {
    node["quaternion"].Fail("give rpy or quaternion, not both");
  }
  if (node.Has("rpy")) {
    const Eigen::VectorXd rpy = node["rpy"].Vector(3, "needs 3 angles (roll, pitch, yaw) [rad]");
    pose->linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
  }
  if (node.Has("quaternion")) {
    const Eigen::VectorXd q = node["quaternion"].Vector(4, "needs 4 values (x, y, z, w)");
    if (!(q.norm() > 1e-9)) node["quaternion"].Fail("must not be zero");
    pose->linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix();
  }
}

// `shape` and the sizes its kind takes (SizesOf); the others are refused. Ranges: Validate.
void ReadShape(const ConfigNode& node, Shape* shape) {
  if (!node.Has("shape")) node.Fail("shape", "is required (sphere, box, cylinder or capsule)");
  if (!ParseShapeKind(node["shape"].Text(), &shape->kind)) {
    node["shape"].Fail("must be sphere, box, cylinder or capsule");
  }
  const ShapeSizes sizes = SizesOf(shape->kind);
  const std::string kind = ToString(shape->kind);
  for (const auto& [name, taken] : {std::pair<const char*, bool>{"size", sizes.size},
                                    {"radius", sizes.radius},
                                    {"length", sizes.length}}) {
    if (taken && !node.Has(name)) node.Fail(name, "is required for a " + kind);
    if (!taken && node.Has(name)) node[name].Fail("does not apply to a " + kind);
  }
  if (sizes.size) shape->size = node["size"].Vector(3, "needs 3 side lengths (x, y, z)");
  if (sizes.radius) shape->radius = node["radius"].Number();
  if (sizes.length) shape->length = node["length"].Number();
}

// `shape: mesh` (file, scale) or `shape: point_cloud` (file, resolution), read now: an error
// in the file is an error of this key.
void ReadFileObstacle(const ConfigNode& node, ObstacleSpec* obstacle) {
  const std::string kind = node["shape"].Text();
  const bool mesh = kind == "mesh";
  for (const char* name : {"radius", "length", "size"}) {
    if (node.Has(name)) node[name].Fail("does not apply to a " + kind);
  }
  if (mesh && node.Has("resolution")) node["resolution"].Fail("applies to a point_cloud only");
  if (!mesh && node.Has("scale")) node["scale"].Fail("applies to a mesh only");
  if (!node.Has("file")) node.Fail("file", "is required for a " + kind);
  const std::string path = node["file"].Path();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  double resolution = 0.0;
  if (mesh && node.Has("scale")) {
    const Eigen::VectorXd s = node["scale"].Vector();
    if (s.size() == 1) {
      scale.setConstant(s[0]);
    } else if (s.size() == 3) {
      scale = s;
    } else {
      node["scale"].Fail("must be one number or three [x, y, z]");
    }
    if (!(scale.cwiseAbs().minCoeff() >= 1e-6 && scale.cwiseAbs().maxCoeff() <= 1e6)) {
      node["scale"].Fail("must be 1e-6 to 1e6 in size");
    }
  }
  if (!mesh) {
    if (!node.Has("resolution")) node.Fail("resolution", "is required for a point_cloud [m]");
    resolution = node["resolution"].Number();
    if (!(resolution >= 1e-3 && resolution <= 1.0)) {
      node["resolution"].Fail("must be from 0.001 to 1 [m]");
    }
  }
  try {
    *obstacle = mesh ? MeshObstacle(obstacle->name, path, obstacle->pose, scale)
                     : PointCloudObstacle(obstacle->name, path, resolution, obstacle->pose);
  } catch (const Error& e) {
    node["file"].Fail(e.what());
  }
}

// end_effector_path's points, inline or from a file, into `path`.
void ReadTipPathPoints(const ConfigNode& node, TipPath* path) {
  if (node.Has("points") && node.Has("file")) node["file"].Fail("give points or file, not both");
  if (!node.Has("points") && !node.Has("file")) node.Fail("points", "is required (or file)");
  std::vector<TipPathRow> rows;
  if (node.Has("points")) {
    const ConfigNode points = node["points"];
    if (!points.IsList()) points.Fail("must be a list of [t, x, y, z] rows");
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::VectorXd v = points[k].Vector();
      rows.push_back({0, std::vector<double>(v.data(), v.data() + v.size())});
    }
  } else {
    path->file = node["file"].Path();
    try {
      rows = ReadTipPathFile(path->file, node["file"].key());
    } catch (const Error& e) {
      const std::string line = e.line() > 0 ? ":" + std::to_string(e.line()) : "";
      node["file"].Fail(e.file() + line + ": " + e.message());
    }
  }
  const ConfigNode source = node.Has("file") ? node["file"] : node["points"];
  if (rows.size() < 2) source.Fail("needs at least two points (t, x, y, z)");
  const size_t width = rows.front().values.size();
  for (size_t k = 0; k < rows.size(); ++k) {
    const std::vector<double>& v = rows[k].values;
    auto fail = [&](const std::string& message) {
      if (path->file.empty()) node["points"][k].Fail(message);
      source.Fail(path->file + ":" + std::to_string(rows[k].line) + ": " + message);
    };
    if (v.size() != 4 && v.size() != 8) fail("a point is t, x, y, z or t, x, y, z, qx, qy, qz, qw");
    if (v.size() != width) fail("every point needs the same columns as the first");
    path->times.push_back(v[0]);
    path->positions.emplace_back(v[1], v[2], v[3]);
    if (v.size() == 8) {
      const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
      // Rounded quaternions as people type them are fine; anything further from unit is a typo.
      if (std::abs(q.norm() - 1.0) > 1e-2) fail("the orientation must be a unit quaternion");
      path->orientations.push_back(q.normalized());
    }
    if (k > 0 && !(v[0] > path->times[k - 1])) fail("times must increase strictly");
    path->file_lines.push_back(rows[k].line);
  }
}

void SerializeTipPath(Archive* a, TipPath* p) {
  a->Key(Field("points")
             .Default("required (or `file`)")
             .Doc("rows [t, x, y, z] or [t, x, y, z, qx, qy, qz, qw]: time [s] from the start, "
                  "strictly increasing, in [0, duration]; position in the base frame [m]; optional "
                  "unit quaternion"));
  a->Key(Field("file").Default("none").Doc(
      "the same rows from a CSV or whitespace-separated file (relative to this file; a header line "
      "of names, blank lines and `#` comments are skipped)"));
  a->Key(Field("interpolation")
             .Default("`linear`")
             .Doc("between points the target moves at constant velocity (orientation by slerp)"));
  a->Choice(Field("free_axis")
                .Default("none")
                .Doc("`x`, `y` or `z`: with orientations, hold only that tool axis (as for "
                     "goal.end_effector)"),
            &p->free_axis, kFreeAxes);
  a->Section(Field("tolerance").Doc("what `path_tracked` allows"), [p](Archive* t) {
    t->Visit(Positive("position").Default("`requirements.tip_tolerance`").Doc("[m]"),
             &p->position_tolerance);
    t->Visit(Angle("orientation").Doc("[rad]"), &p->orientation_tolerance);
  });
  a->Visit(Covariance("covariance").Doc("σ² [m²] of each point's position residual"),
           &p->covariance);
  a->Visit(Covariance("orientation_covariance").Doc("σ² [rad²] of its rotation residual"),
           &p->orientation_covariance);
  a->Read([p](const ConfigNode& node) {
    ReadTipPathPoints(node, p);
    if (node.Has("interpolation") && node["interpolation"].Text() != "linear") {
      node["interpolation"].Fail("must be linear (the only interpolation so far)");
    }
    if (node.Has("free_axis") && !p->has_orientation()) {
      node["free_axis"].Fail("needs orientations on the points (qx, qy, qz, qw)");
    }
    if (node.Has("orientation_covariance") && !p->has_orientation()) {
      node["orientation_covariance"].Fail("needs orientations on the points");
    }
  });
}

// What the given keys say about holding the position and velocity, and the keys that only
// apply together.
void ReadHolds(const ConfigNode& node, bool goal, BoundarySpec* b) {
  if (goal && !b->reach) {
    for (const char* name : {"end_effector_covariance", "end_effector_orientation_covariance"}) {
      if (node.Has(name)) node[name].Fail("applies only with goal.end_effector");
    }
  }
  if (b->reach && node.Has("end_effector_orientation_covariance") && !b->end_effector_orientation) {
    node["end_effector_orientation_covariance"].Fail(
        "applies only to a goal.end_effector with an orientation");
  }
  if (!node.Has("position") && !b->reach) {
    node.Fail("position", goal ? "is required (or goal.end_effector)" : "is required");
  }
  if (b->position_free && !node.Has("fixed"))
    b->fixed = false;  // ValidateGoal requires an end_effector_path for it
  // The velocity is held exactly unless `velocity: free`, or a b->velocity_covariance (or
  // velocity_fixed: false) asks for a soft prior.
  const bool free = node.Has("velocity") && node["velocity"].Is("free");
  bool prior = node.Has("velocity_covariance");
  if (!prior) b->velocity_covariance = b->covariance;
  if (node.Has("velocity_fixed")) {
    const bool held = node["velocity_fixed"].Bool();
    if (held && (free || prior)) {
      node["velocity_fixed"].Fail(free ? "contradicts velocity: free"
                                       : "contradicts b->velocity_covariance (a soft prior)");
    }
    prior = prior || !held;
  }
  if (free && prior) node["velocity"].Fail("free contradicts a velocity prior");
  b->velocity_hold = free    ? BoundarySpec::VelocityHold::kFree
                     : prior ? BoundarySpec::VelocityHold::kPrior
                             : BoundarySpec::VelocityHold::kExact;
}

// What one section's keys mean for another's: a goal is required unless a tip path says where
// the arm goes, whose last time is then the duration and whose end leaves the velocity free.
void ReadAcrossSections(const ConfigNode& root, ProblemSpec* spec) {
  if (root.Has("description")) root["description"].Text();
  const bool path = root.Has("end_effector_path");
  if (!root.Has("goal")) {
    if (!path) root.Fail("goal", "is required");
    spec->goal.position_free = true;
    spec->goal.fixed = false;
  }
  if (!path) return;
  TrajectorySpec& trajectory = spec->trajectory;
  if (!trajectory.duration_given && !trajectory.auto_duration) {
    trajectory.duration = spec->end_effector_path.times.back();
  }
  // A path that moves at its end sets the velocity there, unless the config holds it (at the
  // start, the planner holds the velocity the path needs: PathVelocity).
  bool velocity_given = false;
  if (root.Has("goal")) {
    for (const char* key : {"velocity", "velocity_covariance", "velocity_fixed"}) {
      velocity_given = velocity_given || root["goal"].Has(key);
    }
  }
  const bool path_at_end = spec->end_effector_path.times.back() >= trajectory.duration - 1e-9;
  if ((path_at_end || spec->goal.position_free) && !velocity_given) {
    spec->goal.velocity_hold = BoundarySpec::VelocityHold::kFree;
  }
}

void SerializeFit(Archive* a, FitOptions* fit) {
  a->Visit(Field("max_bodies").Range(1, 8).Doc("bodies per link, 1 … 8"), &fit->max_bodies);
  a->Visit(Field("volume_ratio")
               .Range(1.0, 100.0)
               .Doc("stop splitting a link's bodies once their volume is within this multiple of "
                    "the mesh's, 1 … 100"),
           &fit->volume_ratio);
  a->Visit(Field("padding").Range(0.0, 0.1).Doc("added to every fitted radius [m], 0 … 0.1"),
           &fit->padding);
}

void SerializePlannerOptions(Archive* a, SamplingPlannerOptions* o) {
  a->Visit(Field("seed")
               .Range(0, 1e9)
               .Message("must be an integer >= 0")
               .Doc("seeds every random generator of the planner and simplifier: the same seed "
                    "gives the same path"),
           &o->seed);
  a->Visit(Field("max_iterations")
               .Range(1, 1e7)
               .Doc("RRT-Connect iterations before giving up (a count, not a time, so that the "
                    "result does not depend on the machine)"),
           &o->max_iterations);
  a->Visit(Field("clearance")
               .Range(0.0, 1.0)
               .Doc("a configuration is valid when every body is farther than this from every "
                    "obstacle and no self-collision pair touches [m]. A start or goal nearer than "
                    "this (a grasp beside its object) may still be left and reached: within 0.5 "
                    "rad (joint space) of it the clearance asked for ramps up from half its own. "
                    "RRT-Connect searches at this clearance for half of `max_iterations`; when it "
                    "finds no path there, it searches for `max_iterations` more at half the "
                    "clearance (the `initial_path_found` detail says so)"),
           &o->clearance);
  a->Visit(Field("resolution")
               .Range(1e-4, 1.0)
               .Doc("joint-space step (L2, rad) between the states checked along an edge; with the "
                    "clearance it bounds what an edge can cut (0.01 rad moves a point 1.3 m out by "
                    "1.3 cm)"),
           &o->resolution);
}

void SerializeZhangQp(Archive* a, ZhangQpOptions* o) {
  a->Visit(Field("kappa").Range(0.0, 1e6).Doc("the Zhang QP gain κ ≥ 0"), &o->kappa);
  a->Visit(Field("beta").Range(1e-6, 1e3).Doc("the Zhang QP gain β [1/s]"), &o->beta);
  a->Visit(Field("mu").Range(1e-6, 1e3).Doc("the Zhang QP gain μ [1/s]"), &o->mu);
  // Its upper bound with a path (1/output.dt) is ValidateBaselines'.
  a->Visit(
      Field("tracking_gain")
          .Range(0.0, 1e3)
          .Doc("tracking an `end_effector_path`: the gain on the tip error added to the path's "
               "velocity [1/s], 0 … 1/output.dt (the error then shrinks monotonically)"),
      &o->tracking_gain);
}

void SerializeDls(Archive* a, DlsOptions* o) {
  a->Visit(Field("gain").Range(1e-6, 1e3).Doc("the DLS gain K_p [1/s]"), &o->gain);
  a->Visit(Field("beta").Range(0.0, 10.0).Doc("the DLS gain β"), &o->beta);
  a->Visit(Field("epsilon").Range(1e-9, 10.0).Doc("the DLS singular-value threshold ε"),
           &o->epsilon);
  a->Visit(Field("lambda_max").Range(0.0, 10.0).Doc("the DLS largest damping λ_max"),
           &o->lambda_max);
}

}  // namespace

void RobotSpec::Serialize(Archive* a) {
  a->Visit(Field("urdf")
               .Required()
               .FilePath()
               .Default("required")
               .Doc("URDF file (relative to this file, or `package://PKG/…`)"),
           &urdf);
  a->Visit(Field("base").Default("URDF root").Doc("base link of the chain"), &base);
  a->Visit(Field("tip").Default("default tip (docs/kinematics.md)").Doc("tip link of the chain"),
           &tip);
  a->Visit(Field("package_paths")
               .FilePath()
               .Expect("a list of folders")
               .Doc("folders searched for the URDF's `package://PKG/…` meshes, before "
                    "`ROS_PACKAGE_PATH` and `AMENT_PREFIX_PATH` (relative to this file; "
                    "docs/own_robot.md). The CLI's `--package-path` adds to them"),
           &package_paths);
  a->Visit(Field("srdf").FilePath().Default("none").Doc(
               "a MoveIt SRDF (relative to this file, or `package://…`): with `group`, its "
               "planning group is the chain, and `start.position` / `goal.position` may name "
               "its `group_state`s (docs/own_robot.md, \"From a MoveIt config\")"),
           &srdf);
  a->Visit(Field("group").Default("none").Doc(
               "the SRDF's planning group: its `<chain>` (or its joints, when they form one "
               "serial chain) gives `base` and `tip`, which are then not given"),
           &group);
  a->Key(Field("fixed_joints")
             .Default("{}")
             .Doc("positions of movable joints off the chain (a gripper's fingers), `{joint: "
                  "position}` in rad or m, within the joint's limits. The links beyond such joints "
                  "move with the chain link they hang from, held there; joints not given are held "
                  "at zero (or the limit nearest it); a joint that mimics another follows it. "
                  "report.json lists them as `held_joints`"));
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("fixed_joints")) return;
    const ConfigNode held = node["fixed_joints"];
    if (!held.IsMap()) held.Fail("must be a mapping of joint names to positions");
    for (const std::string& name : held.Keys()) {
      fixed_joints.emplace_back(name, held[name].Number());
    }
  });
}

void TrajectorySpec::Serialize(Archive* a) {
  a->Visit(
      Field("duration")
          .Range(1e-3, 1e6)
          .Expect("a number [s] or auto")
          .Keyword("auto", &auto_duration)
          .Given(&duration_given)
          .Doc(
              R"md(T [s], 1e-3 … 1e6; or `auto`: T = max(1 s, max_j \|θ_goal,j − θ_start,j\| / (0.25·v_max,j)), rounded up to a whole output step, from the goal configuration (with `goal.end_effector`, the chosen IK solution); with the planner's path, joint j's distance is the path's length times joint j's largest share of a segment. The quarter leaves room for the rest-to-rest profile (peak ≈ 1.5× average) and the manipulability detour; more than 200000 output samples is an error). A number is the task's time: retiming never moves it (`limits.retime`); without the key, T is 10 s and may be retimed)md"),
      &duration);
  a->Visit(Field("support_states")
               .Range(2, 10000)
               .Doc("N+1 support states (2 … 10000), equally spaced in time"),
           &support_states);
  a->Visit(Field("interpolated_per_interval")
               .Range(0, 1000)
               .Doc("interpolated evaluation points inside each interval (0 … 1000; at most 100000 "
                    "evaluation points in all); they carry the manipulability and limit factors"),
           &interpolated_per_interval);
  // A number (qc_scale·I), a diagonal or a matrix; its ranges are ValidateQc's.
  a->Key(Field("qc").Default("1e5").Doc(
      "GP power-spectral density Qc: a number (·I), a list of n (diagonal) or an n×n SPD matrix. "
      "Larger is a weaker smoothness prior. Scale 1e-12 … 1e12. The default is the paper's; "
      "against a strong manipulability factor (small Σ_S) it is nearly inert, and the Fig. 3 "
      "scenario uses 1e-3 so that smoothness and manipulability trade off (docs/results.md)"));
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("qc")) return;
    const ConfigNode qc_node = node["qc"];
    if (qc_node.IsScalar()) {
      qc_scale = qc_node.Number();
    } else if (qc_node.IsList() && qc_node.size() > 0 && qc_node[0].IsList()) {
      qc = qc_node.Matrix();
    } else {
      qc = qc_node.Vector().asDiagonal();
    }
  });
}

void BoundarySpec::Serialize(Archive* a, bool goal) {
  if (goal) {
    a->Visit(JointPositions("position")
                 .Keyword("free", &position_free)
                 .Named(&position_name)
                 .Default("required")
                 .Doc("θ(T), n values, or the name of a `group_state` of `robot.group` in "
                      "`robot.srdf`; or `free` with an `end_effector_path`: the end state is "
                      "left to the optimiser (no goal at all means the same). A free goal's "
                      "velocity is free too unless given"),
             &position);
  } else {
    a->Visit(JointPositions("position")
                 .Required()
                 .Named(&position_name)
                 .Default("required")
                 .Doc("θ(0), n values, or the name of a `group_state` of `robot.group` in "
                      "`robot.srdf`"),
             &position);
  }
  a->Visit(
      Field("fixed").Doc(
          "hold the position exactly (see below); `false` uses a Gaussian prior with `covariance`"),
      &fixed);
  a->Visit(JointSpeeds("velocity")
               .Keyword("free")
               .Default("zeros")
               .Doc("θ̇(0): n values (held exactly by default: at rest unless given), or `free` to "
                    "leave it to the optimiser. A given velocity above a joint's speed limit is "
                    "refused before solving"),
           &velocity);
  a->Visit(Covariance("covariance").Doc("position prior variance when `fixed: false`"),
           &covariance);
  a->Visit(Covariance("velocity_covariance")
               .Default("none")
               .Doc("giving it turns the held velocity into a soft Gaussian prior of this variance "
                    "(an opt-in: `start_kept` then does not check the velocity)"),
           &velocity_covariance);
  a->Key(Field("velocity_fixed")
             .Default("true")
             .Doc("hold the velocity exactly at `velocity`; `false` is a soft prior (of "
                  "`velocity_covariance`, default `covariance`); contradicts `velocity: free` and "
                  "`velocity_covariance` when true"));
  if (goal) {
    a->Section(
        Field("end_effector")
            .Shorthand("position")
            .Given(&reach)
            .Default("none")
            .Doc(
                "reach a tip position [x, y, z] (base frame, m), or a pose (the map below), "
                "instead of a configuration; `goal.position` is then not given. The goal "
                "configuration is the inverse-kinematics solution (of "
                "`initialization.ik_solutions`) whose straight line from the start has the highest "
                "minimum manipulability over the support and interpolated states (at least 8 per "
                "interval); it becomes a soft prior (`goal.covariance`), an end-effector factor "
                "holds the tip, and the final velocity is held at zero (unless `velocity: free` or "
                "a `velocity_covariance`). When the other factors pull the tip more than half "
                "`requirements.tip_tolerance` off the target, the end-effector factor is stiffened "
                "×100 and the solve resumed, until it holds (docs/method.md §8); a pose's rotation "
                "likewise, to half its orientation tolerance. With obstacles, IK solutions nearer "
                "than `requirements.min_clearance` to them (or in self-collision) are dropped "
                "first, and those within `initialization.planner.clearance` ranked after the rest. "
                "With `initialization.method: planner` each candidate plans to a ranked solution "
                "in turn (`initialization.candidates`). A target no IK start reaches, or whose "
                "every solution collides, is an error (exit 2)"),
        [this](Archive* e) {
          e->Key(Field("position")
                     .Default("required")
                     .Doc("with the map form of `goal.end_effector` (a pose goal): the tip "
                          "position [x, y, z] [m]"));
          e->Key(Field("orientation")
                     .Default("none")
                     .Doc("the tip orientation as a unit quaternion [qx, qy, qz, qw] (ROS order), "
                          "base frame; the goal is then a pose: an SE(3) factor holds position and "
                          "rotation (the log of the rotation error, docs/method.md §7), and the IK "
                          "solutions are poses"));
          e->Key(Field("rpy").Default("none").Doc(
              "the orientation as fixed-axis roll, pitch, yaw [rad] (URDF's convention, R = "
              "Rz(yaw)·Ry(pitch)·Rx(roll)) instead of a quaternion"));
          e->Choice(Field("free_axis")
                        .Default("none")
                        .Doc("`x`, `y` or `z`: only that tool axis is held to the orientation's, "
                             "any rotation about it is free (a drill, a suction cup)"),
                    &end_effector_free_axis, kFreeAxes);
          e->Section(
              Field("tolerance").Doc("what `end_effector_reached` allows"), [this](Archive* t) {
                t->Visit(Positive("position")
                             .Default("`requirements.tip_tolerance`")
                             .Doc("the tip's largest distance from the position [m]"),
                         &end_effector_position_tolerance);
                t->Visit(Angle("orientation")
                             .Doc("the largest rotation angle from the orientation [rad] (with a "
                                  "free axis: the angle between the tool axis and the goal's)"),
                         &end_effector_orientation_tolerance);
              });
          e->Read([this](const ConfigNode& node) {
            TipTarget target;
            ReadTip(node, &target);
            end_effector = target.position;
            end_effector_orientation = target.orientation;
          });
        });
    a->Visit(Covariance("end_effector_covariance")
                 .Doc("σ² [m²] of that end-effector factor (σ = 0.1 mm)"),
             &end_effector_covariance);
    a->Visit(Covariance("end_effector_orientation_covariance")
                 .Doc("σ² [rad²] of a pose goal's rotation residual (σ = 1 mrad)"),
             &end_effector_orientation_covariance);
  }
  a->Read([this, goal](const ConfigNode& node) { ReadHolds(node, goal, this); });
}

void ManipulabilitySpec::Serialize(Archive* a) {
  a->Visit(Field("enabled").Doc("add the factor"), &enabled);
  a->Visit(Covariance("covariance").Doc("Σ_S > 0; smaller weights manipulability more"),
           &covariance);
  a->Visit(Field("c").Range(1e-12, 1e6).Doc("c > 0; caps the log's growth as m → 0 (see below)"),
           &c);
  a->Visit(Field("m_max")
               .Range(1e-12, 1e6)
               .Keyword("auto")
               .Doc("a number > 0, or `auto`: estimated for the robot (below)"),
           &m_max);
  a->Choice(Field("rows").Doc("`all` (the paper's), `translational` or `rotational` rows of J"),
            &rows, ManipulabilityRowNames());
  a->Visit(Field("interpolated").Doc("also on the interpolated states"), &interpolated);
}

void StatePriorSpec::Serialize(Archive* a) {
  // Its range (a support state index) is ValidateStatePriors'.
  a->Visit(Field("index").Required().Default("required").Doc("support state 0 … N"), &index);
  a->Visit(Field("mean")
               .PerJoint()
               .Keyword("initial")
               .Default("`initial`")
               .Doc("n values, or `initial`: the initial trajectory's position there"),
           &position);
  a->Visit(Covariance("covariance").Doc("position prior variance"), &covariance);
  a->Visit(Covariance("velocity_covariance")
               .Default("none")
               .Doc("adds a prior on the initial trajectory's velocity there"),
           &velocity_covariance);
  a->Read([this](const ConfigNode& node) {
    mean_from_initial = !node.Has("mean") || node["mean"].Is("initial");
  });
}

void TipWaypoint::Serialize(Archive* a) {
  // Its range (within the duration) is ValidateWaypoints'.
  a->Visit(Field("time").Required().Default("required").Doc("[s] from the start, in [0, duration]"),
           &time);
  a->Key(Field("position").Default("required").Doc("[x, y, z] in the base frame [m]"));
  a->Key(Field("orientation")
             .Default("none")
             .Doc("a unit quaternion [qx, qy, qz, qw], as `goal.end_effector.orientation`"));
  a->Key(Field("rpy").Default("none").Doc("roll, pitch, yaw [rad] instead"));
  a->Choice(Field("free_axis").Default("none").Doc("`x`, `y` or `z`, as for goal.end_effector"),
            &target.free_axis, kFreeAxes);
  a->Section(Field("tolerance").Doc("what `waypoints_reached` allows"), [this](Archive* t) {
    t->Visit(Positive("position").Default("`requirements.tip_tolerance`").Doc("[m]"),
             &position_tolerance);
    t->Visit(Angle("orientation").Doc("[rad]"), &orientation_tolerance);
  });
  a->Visit(Covariance("covariance").Doc("σ² [m²] of its position residual"), &covariance);
  a->Visit(Covariance("orientation_covariance").Doc("σ² [rad²] of its rotation"),
           &orientation_covariance);
  a->Read([this](const ConfigNode& node) { ReadTip(node, &target); });
}

void EndEffectorSpec::Serialize(Archive* a) {
  a->Key(Field("position").Default("required").Doc("[x, y, z] in the base frame [m]"));
  // Its range (a support state index, or -1) is ValidateEndEffector's.
  a->Visit(
      Field("index").Doc("support state (−1: the last); its position must not be `fixed` (set "
                         "`goal.fixed: false`, the goal configuration then acts as a soft prior)"),
      &index);
  a->Visit(
      Covariance("covariance").Doc("σ² [m²] (σ = 0.1 mm: stiff against the manipulability pull)"),
      &covariance);
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("position")) node.Fail("position", "is required");
    position = node["position"].Vector(3, "needs 3 values (x, y, z)");
  });
}

void LimitsSpec::Serialize(Archive* a) {
  a->Visit(Field("position")
               .Doc("joint position hinges (URDF limits), and each support state's positions as "
                    "hard bounds at the limits (Ceres parameter bounds, docs/method.md §7)"),
           &position);
  a->Visit(Field("velocity")
               .Doc("joint speed hinges, and each support state's speeds as hard bounds (Ceres "
                    "parameter bounds: LM's steps are projected onto them, docs/method.md §7)"),
           &velocity);
  a->Visit(Field("interpolated").Doc("also on the interpolated states"), &interpolated);
  a->Visit(Covariance("covariance").Doc("hinge variance (σ = 1e-3: stiff)"), &covariance);
  a->Visit(NonNegative("margin").Doc(
               "μ ≥ 0 moved inside the position limits, for the interior of the trajectory (and "
               "waypoints, state priors): a given start or goal may lie in the margin or at a "
               "limit, and `position_limits` checks the limits themselves"),
           &margin);
  a->Visit(NonNegative("velocity_margin")
               .Doc("moved inside the speed limits [rad/s]: the hinge is soft, and between "
                    "evaluation points the speed may overshoot it by up to 0.02 rad/s (measured on "
                    "the Panda scenario; 0.01 was not enough there)"),
           &velocity_margin);
  a->Visit(Field("max_velocity")
               .PerJoint(true)
               .Above(0.0)
               .Message("values must be > 0")
               .Default("URDF")
               .Doc("one number for all joints, or n values [rad/s]. Set it for joints whose URDF "
                    "gives no `<limit>` (continuous joints may omit it): their speed is otherwise "
                    "unbounded, and the report and `validate` warn"),
           &max_velocity);
  // Above acceleration_margin too: ValidateLimits.
  a->Visit(Field("max_acceleration")
               .PerJoint(true)
               .Above(0.0)
               .Message("values must be finite and above limits.acceleration_margin (> 0)")
               .Default("none")
               .Doc("one number for all joints, or n values [rad/s²]. A URDF carries no "
                    "acceleration limits, so by default there are none (the report's "
                    "`acceleration_limits` requirement says so). Set: a hinge on θ̈ at both ends of "
                    "every interval between support states, where the GP's Hermite acceleration "
                    "(linear in time there) has its extremes, so the bound holds on the whole "
                    "continuous trajectory; `limits.retime` then also stretches time until no "
                    "acceleration exceeds its limit (a stretch by s divides accelerations by s²)"),
           &max_acceleration);
  a->Visit(NonNegative("acceleration_margin")
               .Doc("moved inside the acceleration limits [rad/s²]: the hinge is soft"),
           &acceleration_margin);
  a->Visit(Field("retime").Doc(
               "where the optimum still overshoots a speed limit (the hinges are soft), stretch "
               "its time uniformly by the overshoot ratio (the peak speed found exactly: the "
               "Hermite velocity is quadratic between support states): the path and m along it are "
               "unchanged, every speed is divided by the factor (exact for the GP's Hermite "
               "interpolation), T grows. The report gives `retime_factor` and a warning. A stretch "
               "past 200000 output samples is not made (a warning says so, and `velocity_limits` "
               "fails). Only where the time is the planner's (no `trajectory.duration` key, or "
               "`auto`); never with a `trajectory.duration` given as a number, timed "
               "`end_effector_waypoints` or an `end_effector_path`, whose times are the task's: "
               "there the speed peaks get hinges of their own, the limit hinges are stiffened and "
               "the solve resumed until the limits hold, or the requirement fails. `false` keeps "
               "the optimum as it is and fails `velocity_limits` instead"),
           &retime);
}

void ObstacleSpec::Serialize(Archive* a) {
  a->Visit(Field("name")
               .Default("`obstacle_K`")
               .Doc("unique; named in the report where the clearance is least"),
           &name);
  a->Key(
      Field("shape")
          .Default("required")
          .Doc(
              R"md(`sphere` (`radius`), `box` (`size: [x, y, z]`, side lengths, centred), `cylinder` or `capsule` (`radius`, `length` along local z, centred; a capsule adds hemispheres at the ends). Sizes 1e-6 … 1e3 m. Or `mesh` (`file`, `scale`) or `point_cloud` (`file`, `resolution`): docs/collision.md, "Mesh and point-cloud obstacles")md"));
  a->Key(Field("file").Default("—").Doc(
      "mesh: STL, OBJ, COLLADA (.dae) or PLY; point_cloud: `.xyz` (x y z per line), `.ply` or "
      "`.pcd` (ASCII or binary). Relative to this file; at most 512 MB"));
  a->Key(
      Field("scale").Default("1").Doc("mesh: one factor or `[x, y, z]` applied to its vertices"));
  a->Key(Field("resolution")
             .Default("required for a point_cloud")
             .Doc("voxel side [m], 0.001 … 1: every cell holding a point becomes occupied"));
  a->Key(Field("radius").Default("—").Doc("sphere, cylinder, capsule: radius [m]"));
  a->Key(Field("length").Default("—").Doc("cylinder, capsule: length along local z [m]"));
  a->Key(Field("size").Default("—").Doc("box: side lengths [x, y, z] [m]"));
  a->Key(Field("position").Default("[0, 0, 0]").Doc("centre [m]"));
  a->Key(Field("rpy")
             .Default("[0, 0, 0]")
             .Doc("orientation, URDF convention R = Rz(yaw)·Ry(pitch)·Rx(roll) [rad]; or "
                  "`quaternion: [x, y, z, w]` (normalised), not both"));
  a->Key(Field("quaternion")
             .Default("—")
             .Doc("orientation [x, y, z, w] (normalised), instead of `rpy`"));
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("name")) name = "obstacle_" + node.key().substr(node.key().rfind('.') + 1);
    ReadPose(node, &pose);
    if (node.Has("shape") && (node["shape"].Is("mesh") || node["shape"].Is("point_cloud"))) {
      ReadFileObstacle(node, this);
      return;
    }
    for (const char* key : {"file", "scale", "resolution"}) {
      if (node.Has(key)) node[key].Fail("applies to a mesh or point_cloud only");
    }
    ReadShape(node, &shape);
  });
}

void CollisionBodySpec::Serialize(Archive* a) {
  a->Visit(Field("link").Required().Default("required").Doc("the chain link the body moves with"),
           &link);
  a->Key(Field("shape").Default("required").Doc("`sphere` or `capsule`"));
  a->Key(Field("radius").Default("required").Doc("[m]"));
  a->Key(Field("length").Default("0").Doc("capsule: length along local z [m]"));
  a->Key(Field("position").Default("[0, 0, 0]").Doc("centre in the link frame [m]"));
  a->Key(Field("rpy").Default("[0, 0, 0]").Doc("orientation in the link frame [rad]"));
  a->Key(Field("quaternion").Default("—").Doc("orientation [x, y, z, w], instead of `rpy`"));
  a->Visit(
      Field("name").Default("the link").Doc("named in the report where the clearance is least"),
      &name);
  a->Read([this](const ConfigNode& node) {
    ReadShape(node, &shape);
    ReadPose(node, &origin);
  });
}

void CollisionSpec::Serialize(Archive* a) {
  a->Visit(Field("enabled").Doc(
               "add the factors and the dense check (when there are obstacles or self pairs)"),
           &enabled);
  a->Visit(Field("epsilon").Range(0.0, 10.0).Doc("ε [m], 0 … 10: the clearance the hinge asks for"),
           &epsilon);
  a->Visit(Field("self_epsilon")
               .Range(0.0, 10.0)
               .Doc("ε of the self-collision pairs [m], 0 … 10 (links two joints apart pass close "
                    "by design)"),
           &self_epsilon);
  a->Visit(Covariance("covariance")
               .Doc("Σ_obs = σ² [m²] (σ = 1 mm, as stiff as the limit hinges; softer hinges let "
                    "thin obstacles be tunnelled through, docs/results.md)"),
           &covariance);
  a->Visit(Field("interpolated")
               .Doc("also on the interpolated states (without them an arm can pass through a thin "
                    "obstacle between support states)"),
           &interpolated);
  a->Key(Field("self_pairs")
             .Default("[]")
             .Doc("self-collision: `[[link, link], …]`, every body of one link against every body "
                  "of the other; the links must be moved by joints at least two apart. Replaces "
                  "the sampled pairs of `self_collision` and turns collision on without obstacles "
                  "too. At most 256 bodies plus body pairs"));
  a->Choice(Field("self_collision")
                .Doc("without `self_pairs`, which link pairs are checked against each other: those "
                     "at least two joints apart, less those in contact at the zero configuration "
                     "and those that 2000 seeded random configurations within the limits never "
                     "bring within 5 cm or always keep in contact (docs/collision.md). `auto`: "
                     "when the bodies are the URDF's and there are obstacles; `true`: always (free "
                     "space and `collision.bodies` too); `false`: none. A sampled pair in contact "
                     "at the start or goal configuration is left out with a warning"),
            &self_collision,
            {{SelfCollision::kAuto, "auto"},
             {SelfCollision::kOn, "true"},
             {SelfCollision::kOff, "false"}});
  a->Visit(Field("check_step")
               .Range(1e-5, 1.0)
               .Doc("the dense check samples so that no body's key point moves farther than this "
                    "between samples [m]; it visits at most 2e7 configurations, and if it stops "
                    "there, `collision_free` is not met and a warning says where it stopped"),
           &check_step);
  a->Visit(Field("ignore_links")
               .Expect("a list of link names")
               .Doc("chain links whose URDF collision geometry is left out on purpose. A link "
                    "whose `<collision>` elements give no body is an error naming the link and the "
                    "URDF while collision is active, unless it is listed here or "
                    "`collision.bodies` replaces the URDF's bodies"),
           &ignore_links);
  a->Choice(
      Field("check_geometry")
          .Doc(
              "what the dense check after solving measures against the obstacles: `bodies` (the "
              "factors' spheres and capsules, which contain the meshes they were fitted to) or "
              "`meshes` (the URDF's collision meshes themselves, FCL's exact distance; links "
              "without meshes by their bodies). report.json's `min_clearance.geometry` says which"),
      &check_geometry, {{CheckGeometry::kBodies, "bodies"}, {CheckGeometry::kMeshes, "meshes"}});
  a->Section(Field("fit").Doc("spheres and capsules fitted to each link's `<collision>` meshes: "
                              "every mesh vertex inside their union (docs/collision.md)"),
             [this](Archive* f) { SerializeFit(f, &fit); });
  a->List(
      Field("bodies")
          .Default("the URDF's")
          .Doc(
              R"md(robot bodies replacing the URDF's collision elements: a list of `{link, shape: sphere \| capsule, radius, length, position, rpy \| quaternion, name}` in the link frame (at most 32))md"),
      &bodies);
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("self_pairs")) return;
    const ConfigNode pairs = node["self_pairs"];
    if (!pairs.IsList()) pairs.Fail("must be a list of [link, link] pairs");
    for (size_t i = 0; i < pairs.size(); ++i) {
      if (!pairs[i].IsList() || pairs[i].size() != 2) {
        pairs[i].Fail("must be a pair of link names: [link, link]");
      }
      self_pairs.emplace_back(pairs[i][0].Text(), pairs[i][1].Text());
    }
  });
}

void InitializationSpec::Serialize(Archive* a) {
  a->Choice(
      Field("method").Doc("`auto`, `straight_line`, `waypoints` or `planner` (the forms above); "
                          "`initialization: straight_line` is short for `{method: straight_line}`"),
      &kind, InitializationNames());
  a->Key(
      Field("waypoints")
          .Default("—")
          .Doc(
              "with `method: waypoints`: the interior joint-space waypoints, a list of n-vectors"));
  a->Visit(Field("ik_solutions")
               .Range(1, 1000)
               .Doc("with `goal.end_effector`: the distinct IK solutions to score (1 … 1000; "
                    "multi-start damped least squares within the joint limits, at most 20 starts "
                    "per solution, solutions at least 0.1 rad apart)"),
           &ik_solutions);
  a->Visit(
      Field("candidates")
          .Range(1, 64)
          .Doc("with `method: planner`: how many planner seeds (`planner.seed`, `planner.seed` + "
               "1, …) may each start a solve, beside the straight line, on `solver.threads` "
               "workers, in waves of two (the first seed with the straight line first; the default "
               "fills two waves); after a wave that gave a plan meeting every requirement with min "
               "m ≥ 0.1·m_max, no further seed starts. The plan returned is the best of those that "
               "meet every requirement: among those whose min m is at least half the largest min "
               "m, the one with the highest m avg (1 … 64; 1 is the single seed and no straight "
               "line). The report lists every candidate solved"),
      &candidates);
  a->Visit(Field("ik_seed")
               .Range(0, 1e9)
               .Message("must be an integer >= 0")
               .Doc("seeds the IK starts: the same seed gives the same solutions, and the first K "
                    "of K' > K"),
           &ik_seed);
  a->Section(Field("planner"), [this](Archive* p) { SerializePlannerOptions(p, &planner); });
  a->Read([this](const ConfigNode& node) {
    if (!node.Has("waypoints")) return;
    const ConfigNode list = node["waypoints"];
    if (!list.IsList()) list.Fail("must be a list of configurations");
    for (size_t i = 0; i < list.size(); ++i) waypoints.push_back(list[i].Vector());
  });
}

void SolverSpec::Serialize(Archive* a) {
  a->Visit(Field("max_iterations")
               .Range(0, 100000)
               .Doc("stopping here before convergence fails the `converged` requirement (status "
                    "`not_converged`, exit 1, and a warning)"),
           &max_iterations);
  a->Visit(Field("threads")
               .Range(0, 64)
               .Message("must be an integer from 0 (one per core) to 64")
               .Doc("worker threads for the candidate solves (`initialization.candidates`); 0: one "
                    "per core. The result does not depend on it"),
           &threads);
  a->Visit(
      Field("accept_early_stop")
          .Doc("`true` accepts a solve stopped at `max_iterations` (or another limit) as "
               "converged, e.g. for real-time replanning with a small budget; the warning stays"),
      &accept_early_stop);
  a->Visit(
      Field("coarse_to_fine")
          .Doc(
              R"md(above 41 support states, solve first on a grid 4× coarser (recursively, down to 41 or fewer) and start from its optimum resampled onto the full grid: LM's relative stopping test ends a fine solve from a poor start early (docs/results.md, "Resolution"). Not with `state_priors` or a top-level `end_effector.index`, whose support indices belong to the full grid)md"),
      &coarse_to_fine);
  a->Visit(
      Positive("function_tolerance")
          .Doc(
              R"md(relative cost change that stops the solver: the speed–quality knob. On Table I, 3e-4 took about a fifth less time than 1e-4, for m avg under 1 % lower, on the UR10, the Panda and the iiwa14; 1e-3 took 6–18 % less again, but `panda_goal_config` lost 6 % of its m avg (docs/results.md, "Table I"))md"),
      &function_tolerance);
  a->Visit(Positive("gradient_tolerance")
               .Doc("Ceres' gradient tolerance: the solver stops when the largest component of the "
                    "(projected) gradient is below it"),
           &gradient_tolerance);
  a->Visit(Positive("parameter_tolerance")
               .Doc("Ceres' parameter tolerance: the solver stops when a step is shorter than this "
                    "relative to the parameters' size"),
           &parameter_tolerance);
  a->Visit(
      Field("initial_trust_region_radius")
          .Range(kMinInitialTrustRegionRadius, kMaxInitialTrustRegionRadius)
          .Doc("LM's first trust-region radius, 1e-6 to 1e16 (the first damping is its inverse). "
               "Ceres' default 1e4 makes the first step nearly Gauss–Newton; from it, the steps "
               "projected onto the speed bounds were cut short by the line search (Table I: 52 "
               "against 37.5 median iterations, and one scenario stopped after 3). Obstacle hinges "
               "only act within ε, so from a planner's collision-free path a long first step can "
               "jump through an obstacle that the linearisation does not see; Fig. 4 starts at 0.5 "
               "(docs/results.md). With `coarse_to_fine`, it is the first radius of the coarsest "
               "level; each finer level starts at the radius where the coarser one stopped (capped "
               "at this value where obstacles are active)"),
      &initial_trust_region_radius);
  a->Choice(
      Field("linear_solver")
          .Doc(
              "`auto`, `dense_qr`, `dense_normal_cholesky`, `sparse_normal_cholesky`. `auto`: "
              "dense normal equations up to 48 parameters, sparse Cholesky above (measured below)"),
      &linear_solver, LinearSolverNames());
}

void OutputSpec::Serialize(Archive* a) {
  a->Visit(Positive("dt").Doc("step of the dense samples in the outputs and report [s] (`--dt` "
                              "overrides); at most 200000 samples"),
           &dt);
  a->Visit(Field("viewer").Doc(
               "write `scene.json` and `viewer.html` (a self-contained 3-D viewer of the plan, "
               "docs/viewer.md) beside the other outputs; `false` leaves both out"),
           &viewer);
}

void RequirementsSpec::Serialize(Archive* a) {
  a->Visit(
      Positive("boundary_tolerance")
          .Doc(
              R"md(max \|θ(0) − start\| and \|θ(T) − goal\| for `fixed` positions, and max \|θ̇(0) − start.velocity\|, \|θ̇(T) − goal.velocity\| for held velocities (a soft prior or `free` is the user's choice))md"),
      &boundary_tolerance);
  a->Visit(Positive("tip_tolerance").Doc("max tip distance to `end_effector.position` [m]"),
           &tip_tolerance);
  a->Visit(NonNegative("limit_tolerance")
               .Doc("allowed excess over position and speed limits, at the exact extremes of the "
                    "continuous trajectory (docs/method.md §12), whatever `output.dt`"),
           &limit_tolerance);
  a->Visit(Field("min_clearance")
               .Range(-10.0, 10.0)
               .Doc("with obstacles: the least clearance the dense check must find [m] "
                    "(`collision_free`); a start or goal configuration closer than this to an "
                    "obstacle (or a self-collision pair) is refused before solving"),
           &min_clearance);
}

void ProblemSpec::Serialize(Archive* a) {
  a->Key(Field("description").Default("—").Doc("free text"));
  a->Section(Field("robot").Required(), &robot);
  a->Section(Field("trajectory"), &trajectory);
  a->Section(
      Field("start").Required().Doc("the first support state (its rows below); `goal` is the last"),
      [this](Archive* s) { start.Serialize(s, false); });
  a->Section(Field("goal").SameAs("start").Doc("the last support state"),
             [this](Archive* g) { goal.Serialize(g, true); });
  a->Section(
      Field("manipulability")
          .Doc("the paper's log-manipulability factor h = log((m_max+c)/(m+c)), residual h/√Σ_S"),
      &manipulability);
  a->List(Field("state_priors").Default("[]").Doc("list of priors on intermediate support states"),
          &state_priors);
  a->List(
      Field("end_effector_waypoints")
          .Default("none")
          .Doc("tip targets at given times, a list of maps: each is held by an end-effector factor "
               "(a position, or an SE(3) pose factor with an orientation) on the support or "
               "interpolated state at its time, and `waypoints_reached` checks each at its time "
               "(times stretched by retiming, if any). A factor pulled off by more than half its "
               "tolerance is stiffened ×100 and the solve resumed, as for goal.end_effector"),
      &end_effector_waypoints);
  a->Section(
      Field("end_effector_path")
          .Default("none")
          .Doc(
              "a timed tip path the tip follows: an end-effector factor (position, or SE(3) pose "
              "with orientations) on every support and interpolated state in the path's time span "
              "(with `interpolated_per_interval: 0`, on 8 points per interval of its own), the "
              "target interpolated between the points; the manipulability factors then act in the "
              "path's null space. The initial trajectory is inverse kinematics along the path from "
              "the start configuration. `path_tracked` checks the dense samples (max and RMS in "
              "the report); a path missed by more than half its tolerance is stiffened ×100 and "
              "the solve resumed. Without `trajectory.duration` the duration is the path's last "
              "time; `auto`, retiming and `goal.end_effector` do not apply. A path that moves at t "
              "= 0 needs the arm moving: unless `start.velocity` is given, it is held at the least "
              "joint velocity that moves the tip with the path (J⁺ẋ); at the end, `goal.velocity` "
              "is free unless given. A report warning says when the arm moves at either end"),
      [this](Archive* p) { SerializeTipPath(p, &end_effector_path); });
  a->Section(
      Field("end_effector")
          .Given(&end_effector.enabled)
          .Default("none")
          .Doc("deprecated (a warning says so): one tip position on a support state, by index; "
               "`end_effector_waypoints` takes a time instead. r = (p_tip − p_goal)/σ"),
      &end_effector);
  a->Section(Field("limits").Doc("GPMP2-style hinges on support and interpolated states"), &limits);
  a->List(Field("obstacles")
              .Default("[]")
              .Doc("static obstacles in the base frame (docs/collision.md); a composite (a table: "
                   "top and legs) is several entries"),
          &obstacles);
  a->Section(Field("collision")
                 .Doc("hinge factors max(0, ε − d)/σ per robot body (to its nearest obstacle) and "
                      "per self-collision pair, active when there are obstacles or `self_pairs`"),
             &collision);
  a->Section(
      Field("initialization")
          .Shorthand("method")
          .Default("`auto`")
          .Doc("`auto`: `planner` where there are `obstacles` (and collision checking is on) and a "
               "goal configuration or tip goal to plan to, else `straight_line`; the report names "
               "the one used. `straight_line` (θ̇ = (θ_goal − θ_start)/T); `{method: waypoints, "
               "waypoints: [[…], …]}`: piecewise linear through the interior joint-space "
               "waypoints, equal time per segment; or `{method: planner}`: a collision-free path "
               "from OMPL's RRT-Connect (needs `obstacles`), simplified, timed by joint-space arc "
               "length at rest at both ends (u = L·(3s² − 2s³), s = t/T)"),
      &initialization);
  a->Section(Field("baselines")
                 .Doc("gains of the Table I baselines (docs/baselines.md); the defaults are the "
                      "best of the Table I sweep"),
             [this](Archive* b) {
               b->Section(Field("zhang_qp"),
                          [this](Archive* z) { SerializeZhangQp(z, &planner.zhang_qp); });
               b->Section(Field("chiaverini_dls"),
                          [this](Archive* d) { SerializeDls(d, &planner.chiaverini_dls); });
             });
  a->Choice(
      Field("planner").Doc(
          R"md(`gp_manipulability` (this library's optimiser), or a Table I baseline, `zhang_qp` or `chiaverini_dls` (docs/baselines.md): a velocity controller stepped at `output.dt` from the start until the tip is within `requirements.tip_tolerance` of the goal (`goal.end_effector`, or the goal configuration's tip) or 5·duration (at least 50 s) has passed, with the same speed limits. Its run is the output trajectory (and the report's "initial" too), judged by the same requirements as the optimiser's (docs/method.md §13): the tip goal is `end_effector_reached`, and `converged` means the tip was reached within the step budget. Obstacles are not seen by the baselines, but the dense check is applied to their runs all the same. A velocity controller leaves at its first command, so a baseline needs `start.velocity: free`)md"),
      &planner.kind, MethodNames());
  a->Section(Field("solver").Doc("Ceres Levenberg–Marquardt"), &solver);
  a->Section(Field("output"), &output);
  a->Section(Field("requirements")
                 .Doc("checked after solving; any unmet one is exit code 1 (the list and the "
                      "status rule: docs/method.md §13)"),
             &requirements);
  a->Read([this](const ConfigNode& root) { ReadAcrossSections(root, this); });
}

}  // namespace manipopt
