// ProblemSpec::Validate: each field's range from its Serialize (the range check below), then
// the checks among fields, in named phases, with the key path of each.
#include <manipopt/solver/spec/problem_spec.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <unordered_set>

#include <Eigen/Cholesky>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/point_cloud.h>
#include <manipopt/kinematics/self_collision.h>
#include <manipopt/solver/spec/archive.h>

namespace manipopt {
namespace {

void Require(bool ok, const std::string& key, const std::string& message) {
  if (!ok) throw Error(message, "", key);
}

std::string Printed(const char* format, double a, double b = 0.0) {
  char text[96];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

void RequireInRange(double value, double lo, double hi, const std::string& key) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;  // the message only on failure
  Require(false, key, Printed("must be a number from %g to %g", lo, hi));
}

void RequireJointVector(const Eigen::VectorXd& v, int n, const std::string& key) {
  if (v.size() == n && v.allFinite()) return;
  Require(
      v.size() == n, key,
      "needs " + std::to_string(n) + " values (one per joint), got " + std::to_string(v.size()));
  Require(v.allFinite(), key, "values must be finite");
}

// Require, naming the key of `member`, which is found (a visit of the whole spec) only when the
// check fails: the checks run on every ProblemBuilder, and passing is the rule.
template <typename Member>
void RequireOf(bool ok, const ProblemSpec& spec, const Member* member, const std::string& message) {
  if (!ok) Require(false, KeyOf(spec, member), message);
}

// Every field's range, as its Serialize gives it, and every per-joint vector's length.
class RangeCheck final : public KeyPathArchive {
 public:
  explicit RangeCheck(int joints) : joints_(joints) {}

  void Visit(const Field&, bool*) override {}
  void Visit(const Field& f, double* v) override { Number(f, *v); }
  void Visit(const Field& f, long* v) override {
    if (!f.has_range || (*v >= f.lo && *v <= f.hi)) return;
    Require(false, PathOf(f),
            *f.range_message ? std::string(f.range_message)
                             : Printed("must be an integer from %.0f to %.0f", f.lo, f.hi));
  }
  void Visit(const Field&, std::string*) override {}
  void Visit(const Field& f, std::optional<double>* v) override {
    if (*v) Number(f, **v);
  }
  // The key path and the message are made only for a value that fails: the check runs on
  // every ProblemBuilder, and passing values are the rule.
  void Visit(const Field& f, Eigen::VectorXd* v) override {
    const bool one_for_all = f.broadcast && v->size() == 1;
    if (f.per_joint && (v->size() > 0 || f.required) && !one_for_all &&
        !(v->size() == joints_ && v->allFinite())) {
      RequireJointVector(*v, joints_, PathOf(f));
    }
    for (Eigen::Index i = 0; i < v->size() && f.has_range; ++i) {
      if (InRange(f, (*v)[i])) continue;
      Require(false, PathOf(f),
              *f.range_message ? std::string(f.range_message)
                               : Printed("values must be from %g to %g", f.lo, f.hi));
    }
  }
  void Visit(const Field&, std::vector<std::string>*) override {}

 private:
  static bool InRange(const Field& f, double x) {
    return std::isfinite(x) && (f.lo_open ? x > f.lo : x >= f.lo) && x <= f.hi;
  }
  void Number(const Field& f, double value) const {
    if (!f.has_range || InRange(f, value)) return;
    std::string message = f.range_message;
    if (message.empty() && std::isinf(f.hi)) {
      message = Printed(
          f.lo_open ? "must be a finite number > %g" : "must be a finite number >= %g", f.lo);
    } else if (message.empty()) {
      message =
          Printed(f.lo_open ? "must be a number in (%g, %g]" : "must be a number from %g to %g",
                  f.lo, f.hi);
    }
    Require(false, PathOf(f), message);
  }

  int joints_;
};

// Sizes in metres: positive and at most 1 km (anything larger is a unit mistake).
void ValidateShape(const Shape& shape, const std::string& key) {
  const ShapeSizes sizes = SizesOf(shape.kind);
  if (sizes.size) {
    for (int k = 0; k < 3; ++k) RequireInRange(shape.size[k], 1e-6, 1e3, key + ".size");
  }
  if (sizes.radius) RequireInRange(shape.radius, 1e-6, 1e3, key + ".radius");
  if (sizes.length) RequireInRange(shape.length, sizes.min_length, 1e3, key + ".length");
}

void ValidatePose(const Eigen::Isometry3d& pose, const std::string& key) {
  Require(pose.translation().allFinite() && pose.translation().cwiseAbs().maxCoeff() <= 1e4,
          key + ".position", "values must be finite, at most 1e4 m from the base");
  Require(pose.linear().allFinite(), key + ".rpy", "the orientation must be finite");
}

std::string NotALink(const std::string& name, const RobotModel& robot) {
  return "'" + name + "' is not a link of the chain from '" + robot.base_link() + "' to '" +
         robot.tip_link() + "'";
}

// The evaluation grid and the GP's Qc.
void ValidateTrajectory(const ProblemSpec& spec, int n) {
  const TrajectorySpec& t = spec.trajectory;
  const double points =
      double(t.support_states) + double(t.support_states - 1) * t.interpolated_per_interval;
  RequireOf(points <= 100000, spec, &t.interpolated_per_interval,
            "gives more than 100000 evaluation points in all (support_states + intervals × "
            "interpolated_per_interval)");
  const std::string qc = "trajectory.qc";
  if (t.qc.size() == 0) return RequireInRange(t.qc_scale, 1e-12, 1e12, qc);
  Require(t.qc.rows() == n && t.qc.cols() == n, qc,
          "a matrix Qc must be " + std::to_string(n) + "×" + std::to_string(n));
  Require(t.qc.allFinite() && t.qc.cwiseAbs().maxCoeff() <= 1e12, qc,
          "values must be finite and at most 1e12 in magnitude");
  Require((t.qc - t.qc.transpose()).norm() <= 1e-12 * t.qc.norm(), qc, "must be symmetric");
  Require(
      t.qc.llt().info() == Eigen::Success && t.qc.llt().matrixLLT().diagonal().minCoeff() > 1e-6,
      qc, "must be positive definite (eigenvalues above 1e-12)");
}

// A goal is a configuration, a tip target (goal.end_effector) or free along a tip path.
void ValidateGoal(const ProblemSpec& spec, int n) {
  const BoundarySpec& goal = spec.goal;
  if (goal.reach) {
    Require(goal.position.size() == 0, "goal.end_effector",
            "give goal.position or goal.end_effector, not both");
    Require(goal.end_effector.allFinite(), "goal.end_effector", "values must be finite");
    if (goal.end_effector_orientation) {
      Require(goal.end_effector_orientation->coeffs().allFinite() &&
                  std::abs(goal.end_effector_orientation->norm() - 1.0) < 1e-6,
              "goal.end_effector.orientation", "must be a finite unit quaternion");
    }
    Require(!spec.end_effector.enabled, "end_effector",
            "goal.end_effector already sets the tip goal; drop one of the two");
    Require(spec.initialization.kind != InitializationSpec::Kind::kWaypoints, "initialization",
            "goal.end_effector plans to inverse-kinematics solutions; joint-space waypoints "
            "need a goal configuration");
  } else if (goal.position_free) {
    Require(spec.end_effector_path.enabled(), "goal.position",
            "free needs an end_effector_path (without one nothing says where the arm goes)");
    Require(!goal.fixed, "goal.fixed", "contradicts goal.position: free");
  } else {
    RequireJointVector(goal.position, n, "goal.position");
  }
}

void ValidateTargets(const ProblemSpec& spec, int n) {
  const int states = spec.trajectory.support_states;
  for (size_t i = 0; i < spec.state_priors.size(); ++i) {
    const StatePriorSpec& p = spec.state_priors[i];
    RequireOf(p.index >= 0 && p.index < states, spec, &p.index,
              "must be a support state index from 0 to " + std::to_string(states - 1));
    if (!p.mean_from_initial && !(p.position.size() == n && p.position.allFinite())) {
      RequireJointVector(p.position, n, KeyOf(spec, &p.position));
    }
  }
  Require(spec.end_effector_waypoints.size() <= 10000, "end_effector_waypoints",
          "at most 10000 waypoints");
  for (const TipWaypoint& w : spec.end_effector_waypoints) {
    if (!spec.trajectory.auto_duration && std::isfinite(w.time) && w.time >= 0.0 &&
        w.time <= spec.trajectory.duration && w.target.position.allFinite()) {
      continue;
    }
    const std::string key = KeyOf(spec, &w.time);
    Require(!spec.trajectory.auto_duration, key,
            "needs a fixed trajectory.duration (not auto) to be placed in time");
    Require(std::isfinite(w.time) && w.time >= 0.0 && w.time <= spec.trajectory.duration, key,
            "must be within [0, trajectory.duration]");
    Require(w.target.position.allFinite(), key.substr(0, key.rfind('.')) + ".position",
            "values must be finite");
  }
  const EndEffectorSpec& e = spec.end_effector;
  if (!e.enabled) return;
  Require(e.position.allFinite(), "end_effector.position", "values must be finite");
  RequireOf(e.index >= -1 && e.index < states, spec, &e.index,
            "must be -1 (the last state) or a support state index from 0 to " +
                std::to_string(states - 1));
  // The planner's own tip goal may sit on a held goal: an IK solution that leaves the arm no
  // freedom, held exactly (the factor then only reports the tip's miss).
  const int index = spec.EndEffectorIndex();
  const bool held_end =
      (index == 0 && spec.start.fixed) || (index == states - 1 && spec.goal.fixed);
  RequireOf(!held_end || e.from_goal, spec, &e.index,
            "is on a state whose position is fixed, where the goal can have no effect; set "
            "goal.fixed (or start.fixed) to false");
}

void ValidateLimits(const ProblemSpec& spec, const RobotModel& robot) {
  const LimitsSpec& limits = spec.limits;
  if (limits.max_acceleration.size() > 0) {
    RequireOf(limits.max_acceleration.minCoeff() > limits.acceleration_margin, spec,
              &limits.max_acceleration,
              "values must be finite and above limits.acceleration_margin (> 0)");
  }
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& joint = robot.joints()[j];
    if (limits.velocity) {
      RequireOf(spec.MaxVelocity(robot, j) > limits.velocity_margin, spec, &limits.velocity_margin,
                "is not below the speed limit of joint '" + joint.name + "'");
    }
    if (joint.has_position_limits() && limits.position) {
      RequireOf(joint.upper - joint.lower > 2 * limits.margin, spec, &limits.margin,
                "leaves no room between the limits of joint '" + joint.name + "'");
    }
  }
}

void ValidateObstacles(const ProblemSpec& spec) {
  std::unordered_set<std::string> names;  // a set: linear in the number of obstacles
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ObstacleSpec& obstacle = spec.obstacles[i];
    const std::string key = "obstacles." + std::to_string(i);
    if (obstacle.parts) {
      Require(!obstacle.parts->empty(), key + ".file", "the obstacle has no parts");
    } else {
      ValidateShape(obstacle.shape, key);
    }
    ValidatePose(obstacle.pose, key);
    Require(names.insert(obstacle.name).second, key + ".name",
            "'" + obstacle.name + "' names an earlier obstacle too");
  }
}

// The robot's bodies and pairs: the config's, or the URDF's where it gives them.
void ValidateCollisionBodies(const ProblemSpec& spec, const RobotModel& robot) {
  const CollisionSpec& collision = spec.collision;
  for (size_t i = 0; i < collision.bodies.size(); ++i) {
    const CollisionBodySpec& b = collision.bodies[i];
    const std::string key = "collision.bodies." + std::to_string(i);
    Require(robot.LinkIndex(b.link) >= 0, key + ".link", NotALink(b.link, robot));
    Require(b.shape.kind == Shape::Kind::kSphere || b.shape.kind == Shape::Kind::kCapsule,
            key + ".shape", "robot bodies must be spheres or capsules");
    ValidateShape(b.shape, key);
    ValidatePose(b.origin, key);
  }
  Require(collision.bodies.size() <= size_t(kMaxCollisionHinges), "collision.bodies",
          "more than " + std::to_string(kMaxCollisionHinges) + " bodies");
  for (size_t i = 0; i < collision.self_pairs.size(); ++i) {
    const std::string key = "collision.self_pairs." + std::to_string(i);
    const auto& [first, second] = collision.self_pairs[i];
    for (const std::string* name : {&first, &second}) {
      Require(robot.LinkIndex(*name) >= 0, key, NotALink(*name, robot));
    }
    const int a = robot.LinkIndex(first), b = robot.LinkIndex(second);
    const int joints_apart = std::abs(robot.links()[a].joint - robot.links()[b].joint);
    Require(joints_apart >= 2, key,
            "'" + first + "' and '" + second + "' are " +
                (joints_apart == 0 ? "one rigid body" : "adjacent (one joint apart)") +
                ": self-collision pairs must be at least two joints apart");
  }
  for (size_t i = 0; i < collision.ignore_links.size(); ++i) {
    const std::string& name = collision.ignore_links[i];
    Require(robot.LinkIndex(name) >= 0, "collision.ignore_links." + std::to_string(i),
            NotALink(name, robot));
  }
}

}  // namespace

void ProblemSpec::ValidateGeometry(const RobotModel& robot, const RobotGeometry& geometry) const {
  const ProblemSpec& spec = *this;
  if (!spec.CollisionActive()) return;
  const CollisionSpec& collision = spec.collision;
  Require(geometry.links.size() == robot.links().size(), "robot.urdf",
          "the robot geometry was read for another model (" +
              std::to_string(geometry.links.size()) + " links, the model " +
              std::to_string(robot.links().size()) + ")");
  if (collision.bodies.empty()) {
    const std::string urdf_name = spec.robot.urdf.empty() ? "the URDF" : spec.robot.urdf;
    // A link whose collision geometry gives no body would pass through obstacles unseen: refuse
    // it unless the user replaces the bodies or opts the link out by name.
    const std::vector<std::string>& ignored = collision.ignore_links;
    for (size_t l = 0; l < robot.links().size(); ++l) {
      const Link& link = robot.links()[l];
      const std::vector<std::string>& skipped = geometry.links[l].skipped;
      if (skipped.empty() ||
          std::find(ignored.begin(), ignored.end(), link.name) != ignored.end()) {
        continue;
      }
      Require(false, "collision.bodies",
              "link '" + link.name + "' of " + urdf_name + " has collision geometry " +
                  "that gives no body (" + skipped.front() +
                  "); give spheres or capsules for the robot in collision.bodies, or leave " +
                  "the link out with collision.ignore_links: [" + link.name + "]");
    }
    const size_t urdf_bodies = BodiesFromUrdf(robot, geometry, collision.ignore_links).size();
    Require(urdf_bodies > 0, "collision.bodies",
            "collision is on but the chain has no collision geometry (the URDF gives no spheres, "
            "boxes, cylinders or meshes, or the planner was given no RobotGeometry); give bodies "
            "here or set collision.enabled: false");
    Require(urdf_bodies <= size_t(kMaxCollisionHinges), "collision.bodies",
            "the URDF gives more than " + std::to_string(kMaxCollisionHinges) +
                " collision bodies; give fewer here");
  }
  if (collision.check_geometry == CollisionSpec::CheckGeometry::kMeshes) {
    Require(collision.bodies.empty(), "collision.check_geometry",
            "meshes are the URDF's: with collision.bodies there are none to check");
    Require(!MeshesFromUrdf(robot, geometry, collision.ignore_links).empty(),
            "collision.check_geometry",
            "the URDF gives the chain's moving links no collision mesh to check");
  }
  const CollisionScene scene = MakeCollisionScene(spec, robot, geometry);
  Require(scene.bodies.size() + scene.self_pairs.size() <= size_t(kMaxCollisionHinges),
          "collision.self_pairs",
          "bodies plus body pairs exceed " + std::to_string(kMaxCollisionHinges) +
              " (one hinge residual each per point)");
  for (size_t i = 0; i < collision.self_pairs.size(); ++i) {
    bool paired = false;
    for (const auto& [a, b] : scene.self_pairs) {
      paired = paired || (scene.bodies[a].link == robot.LinkIndex(collision.self_pairs[i].first) &&
                          scene.bodies[b].link == robot.LinkIndex(collision.self_pairs[i].second));
    }
    Require(paired, "collision.self_pairs." + std::to_string(i),
            "a link of this pair has no collision body");
  }
}

namespace {

// The initialisation's own inputs, the baselines' path gain and the output's sample count.
void ValidateMethods(const ProblemSpec& spec, int n) {
  const InitializationSpec& init = spec.initialization;
  if (init.kind == InitializationSpec::Kind::kWaypoints) {
    Require(!init.waypoints.empty(), "initialization.waypoints",
            "`waypoints` initialisation needs at least one waypoint");
  }
  if (init.kind == InitializationSpec::Kind::kPlanner) {
    Require(!spec.obstacles.empty(), "initialization.method",
            "`planner` initialisation plans around obstacles: the config has none");
  }
  for (size_t i = 0; i < init.waypoints.size(); ++i) {
    RequireJointVector(init.waypoints[i], n, "initialization.waypoints." + std::to_string(i));
  }
  // Tracking a path at output.dt, the error shrinks by 1 − gain·dt per step: monotone below 1/dt.
  if (spec.end_effector_path.enabled()) {
    const double gain = spec.planner.zhang_qp.tracking_gain;
    if (!(gain >= 0.0 && gain <= 1.0 / spec.output.dt)) {
      RequireInRange(gain, 0.0, 1.0 / spec.output.dt,
                     KeyOf(spec, &spec.planner.zhang_qp.tracking_gain));
    }
  }
  RequireOf(spec.trajectory.duration / spec.output.dt <= kMaxOutputSamples, spec, &spec.output.dt,
            "gives more than " + std::to_string(static_cast<long>(kMaxOutputSamples)) +
                " samples over the duration");
}

}  // namespace

Eigen::MatrixXd ProblemSpec::QcMatrix(int num_joints) const {
  if (trajectory.qc.size() > 0) return trajectory.qc;
  return trajectory.qc_scale * Eigen::MatrixXd::Identity(num_joints, num_joints);
}

void ProblemSpec::Validate(const RobotModel& robot, const RobotGeometry& geometry) const {
  ValidateRanges(robot);
  ValidateGeometry(robot, geometry);
  ValidateFeasibility(robot, geometry);
}

void ProblemSpec::ValidateRanges(const RobotModel& robot) const {
  const int n = robot.num_joints();
  RangeCheck ranges(n);
  // Visiting writes nothing (Archive::Choice and the integer conversions write only changes).
  const_cast<ProblemSpec*>(this)->Serialize(&ranges);
  ValidateTrajectory(*this, n);
  ValidateGoal(*this, n);
  ValidateTipPath();
  ValidateTargets(*this, n);
  ValidateLimits(*this, robot);
  ValidateObstacles(*this);
  ValidateCollisionBodies(*this, robot);
  ValidateMethods(*this, n);
}

void ProblemSpec::ValidateTipPath() const {
  const TipPath& path = end_effector_path;
  if (!path.enabled()) return;
  const std::string key = "end_effector_path";
  // Errors name the point: inline by its index, from a file by the file's line.
  auto require_point = [&](bool ok, size_t k, const std::string& message) {
    if (path.file.empty()) return Require(ok, key + ".points." + std::to_string(k), message);
    const int line = k < path.file_lines.size() ? path.file_lines[k] : 0;
    Require(ok, key + ".file", path.file + ":" + std::to_string(line) + ": " + message);
  };
  Require(!goal.reach, "goal.end_effector",
          "with an end_effector_path the tip's end is the path's last point: give goal.position "
          "(a configuration) or goal.position: free instead");
  Require(!trajectory.auto_duration, "trajectory.duration",
          "auto cannot be used with an end_effector_path: the path's times set the timing");
  Require(InitializationKind() == InitializationSpec::Kind::kStraightLine, "initialization",
          "an end_effector_path starts from inverse kinematics along the path; waypoints and "
          "planner initialisation do not apply");
  Require(path.times.size() >= 2 && path.times.size() <= 100000, key,
          "needs from 2 to 100000 points");
  Require(path.positions.size() == path.times.size(), key, "one position per time");
  Require(path.orientations.empty() || path.orientations.size() == path.times.size(), key,
          "give an orientation on every point or on none");
  for (size_t k = 0; k < path.times.size(); ++k) {
    const double t = path.times[k];
    require_point(std::isfinite(t) && t >= 0.0 && t <= trajectory.duration + 1e-9, k,
                  "its time must be within [0, trajectory.duration]");
    require_point(k == 0 || t > path.times[k - 1], k, "times must increase strictly");
    require_point(path.positions[k].allFinite() && path.positions[k].cwiseAbs().maxCoeff() <= 1e4,
                  k, "positions must be finite, at most 1e4 m from the base");
    if (!path.orientations.empty()) {
      require_point(path.orientations[k].coeffs().allFinite() &&
                        std::abs(path.orientations[k].norm() - 1.0) < 1e-6,
                    k, "the orientation must be a finite unit quaternion");
    }
  }
  Require(path.free_axis == FreeAxis::kNone || path.has_orientation(), key + ".free_axis",
          "needs orientations on the points (qx, qy, qz, qw)");
}

void ProblemSpec::ValidateFeasibility(const RobotModel& robot, const RobotGeometry& geometry,
                                      const CollisionScene* given_scene) const {
  // What the requirements check after solving, checked before it where the input alone decides
  // it: a start the limits or an obstacle already rule out can only fail.
  const int n = robot.num_joints();
  // limits.margin keeps the interior in from the limits; a given start or goal may sit at one.
  auto within_limits = [&](const Eigen::VectorXd& q, const std::string& key, double margin) {
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot.joints()[j];
      if (!joint.has_position_limits()) continue;
      const double lower = joint.lower + margin, upper = joint.upper - margin;
      char text[240];
      std::snprintf(text, sizeof(text), "joint '%s' at %.6g is outside its limits [%.6g, %.6g]%s",
                    joint.name.c_str(), q[j], lower, upper,
                    margin > 0 ? " (moved in by limits.margin)" : "");
      Require(q[j] >= lower - 1e-12 && q[j] <= upper + 1e-12, key, text);
    }
  };
  auto within_speeds = [&](const BoundarySpec& b, const std::string& key) {
    if (b.velocity.size() == 0 || b.velocity_hold == BoundarySpec::VelocityHold::kFree) return;
    for (int j = 0; j < n; ++j) {
      char text[200];
      std::snprintf(text, sizeof(text), "joint '%s' at %.6g is above its speed limit %.6g",
                    robot.joints()[j].name.c_str(), b.velocity[j], MaxVelocity(robot, j));
      Require(std::abs(b.velocity[j]) <= MaxVelocity(robot, j), key, text);
    }
  };
  within_limits(start.position, "start.position", 0.0);
  within_speeds(start, "start.velocity");
  const bool goal_configuration = !goal.reach && !goal.position_free;
  if (goal_configuration) within_limits(goal.position, "goal.position", 0.0);
  within_speeds(goal, "goal.velocity");
  // A path that holds the tip at t = 0 (or T) must start (end) where a fixed start (goal)
  // configuration puts it.
  const TipPath& path = end_effector_path;
  auto path_meets = [&](const Eigen::VectorXd& q, double t, const char* what,
                        const std::string& key) {
    KinematicsData data(robot);
    ComputeForwardKinematics(robot, q, &data);
    const TipError off = MeasureTipError(data.tip_pose, path.At(t));
    const double tolerance = path.position_tolerance.value_or(requirements.tip_tolerance);
    char text[260];
    std::snprintf(text, sizeof(text),
                  "the path is %.4g m and %.4g rad from the %s configuration's tip at t = %.6g s; "
                  "make them meet (or leave that end out of the path's span)",
                  off.distance, off.angle, what, t);
    Require(off.distance <= tolerance &&
                (!path.has_orientation() || off.angle <= path.orientation_tolerance),
            key, text);
  };
  if (path.enabled() && path.Covers(0.0) && start.fixed) {
    path_meets(start.position, 0.0, "start",
               path.file.empty() ? "end_effector_path.points.0" : "end_effector_path.file");
  }
  if (path.enabled() && path.Covers(trajectory.duration) && goal_configuration && goal.fixed) {
    path_meets(goal.position, trajectory.duration, "goal", "goal.position");
  }
  for (size_t i = 0; i < initialization.waypoints.size(); ++i) {
    within_limits(initialization.waypoints[i], "initialization.waypoints." + std::to_string(i),
                  limits.margin);
  }
  for (size_t i = 0; i < state_priors.size(); ++i) {
    if (!state_priors[i].mean_from_initial) {
      within_limits(state_priors[i].position, "state_priors." + std::to_string(i) + ".mean",
                    limits.margin);
    }
  }
  if (!CollisionActive()) return;
  std::optional<CollisionScene> made;
  if (!given_scene) made = MakeCollisionScene(*this, robot, geometry);
  const CollisionScene& scene = given_scene ? *given_scene : *made;
  KinematicsData data(robot);
  std::vector<PairClearance> pairs;
  auto collision_free = [&](const Eigen::VectorXd& q, const std::string& key) {
    ComputeForwardKinematics(robot, q, &data);
    int body = -1, obstacle = -1;
    const double least = LeastClearance(robot, data, scene.bodies, scene.obstacles, &body,
                                        &obstacle, CurrentTree(scene));
    const double needed = requirements.min_clearance;
    char text[300];
    if (body >= 0) {
      std::snprintf(text, sizeof(text),
                    "is in collision: body '%s' is %.4g m from obstacle '%s' (required: %.4g m)",
                    scene.bodies[body].name.c_str(), least, scene.obstacles[obstacle].name.c_str(),
                    needed);
      Require(least >= needed, key, text);
    }
    ComputePairClearances(robot, data, scene.bodies, scene.self_pairs, INFINITY, &pairs);
    for (size_t k = 0; k < pairs.size(); ++k) {
      std::snprintf(text, sizeof(text),
                    "is in self-collision: bodies '%s' and '%s' are %.4g m apart (required: "
                    "%.4g m)",
                    scene.bodies[scene.self_pairs[k].first].name.c_str(),
                    scene.bodies[scene.self_pairs[k].second].name.c_str(), pairs[k].distance,
                    needed);
      Require(pairs[k].distance >= needed, key, text);
    }
  };
  collision_free(start.position, "start.position");
  if (goal_configuration) collision_free(goal.position, "goal.position");
}

std::vector<std::string> ProblemSpec::Warnings(const RobotModel& robot) const {
  std::vector<std::string> warnings;
  if (end_effector.enabled && !end_effector.from_goal) {
    warnings.push_back(
        "the top-level end_effector key is deprecated: use end_effector_waypoints (a tip target "
        "at a time, with an optional orientation)");
  }
  if (end_effector_path.enabled() &&
      (end_effector_path.times.front() > 1e-9 ||
       end_effector_path.times.back() < trajectory.duration - 1e-9)) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "end_effector_path covers t = %.6g to %.6g s of the %.6g s trajectory: outside "
                  "that span nothing holds the tip",
                  end_effector_path.times.front(), end_effector_path.times.back(),
                  trajectory.duration);
    warnings.push_back(text);
  }
  for (int j = 0; j < robot.num_joints(); ++j) {
    if (limits.velocity && std::isinf(MaxVelocity(robot, j))) {
      warnings.push_back("joint '" + robot.joints()[j].name +
                         "' has no speed limit (the URDF gives it no <limit>), so nothing bounds "
                         "its speed; set limits.max_velocity (one value or one per joint)");
    }
  }
  return warnings;
}

namespace {

// What the dense check measured, in the user's terms: the config's bodies, or the URDF's
// primitives and the bodies fitted to its meshes (which contain every mesh vertex).
std::string CheckedGeometry(const ProblemSpec& spec, const RobotModel& robot,
                            const RobotGeometry& geometry) {
  if (!spec.collision.bodies.empty()) return "the config's collision.bodies";
  if (spec.collision.check_geometry == CollisionSpec::CheckGeometry::kMeshes) {
    return "the URDF's collision meshes against obstacles (links without meshes: their bodies; "
           "self-collision pairs: bodies); links fixed to the base are not checked";
  }
  bool fitted = false, primitives = false, fixed = false;
  for (size_t l = 0; l < robot.links().size(); ++l) {
    for (const CollisionPrimitive& c : geometry.links[l].collisions) {
      if (robot.links()[l].joint < 0) {
        fixed = true;
      } else {
        (c.fitted ? fitted : primitives) = true;
      }
    }
  }
  std::string what = fitted && primitives ? "the URDF's primitives and the bodies fitted to its "
                                            "collision meshes (containing every mesh vertex)"
                     : fitted ? "bodies fitted to the URDF's collision meshes (containing every "
                                "mesh vertex)"
                              : "the URDF's collision primitives";
  if (fixed) what += "; links fixed to the base are not checked";
  return what;
}

// The sampled self-collision pairs, less those in contact at the given start or goal
// configuration: fitted bodies are a little larger than the links, and a pose the user gives
// is taken as free of self-collision (the warning says which pairs go unchecked).
void AddSampledSelfPairs(const ProblemSpec& spec, const RobotModel& robot,
                         const RobotGeometry& geometry, CollisionScene* scene) {
  // The URDF's bodies: the model's pairs, sampled once; hand-written ones: sampled here.
  SelfCollisionPairs sampled;
  if (spec.collision.bodies.empty()) {
    for (const auto& [a, b] : SampledSelfPairs(robot, geometry)) {
      AppendBodyPairs(scene->bodies, a, b, &sampled.bodies);
    }
  } else {
    sampled = SampleSelfCollisionPairs(robot, scene->bodies);
  }
  std::vector<const Eigen::VectorXd*> given;
  const int n = robot.num_joints();
  if (spec.start.position.size() == n) given.push_back(&spec.start.position);
  if (!spec.goal.reach && !spec.goal.position_free && spec.goal.position.size() == n) {
    given.push_back(&spec.goal.position);
  }
  std::vector<bool> touching(sampled.bodies.size(), false);
  KinematicsData data(robot);
  std::vector<PairClearance> clearances;
  for (const Eigen::VectorXd* q : given) {
    if (!q->allFinite()) continue;
    ComputeForwardKinematics(robot, *q, &data);
    ComputePairClearances(robot, data, scene->bodies, sampled.bodies, 0.0, &clearances);
    for (size_t k = 0; k < clearances.size(); ++k)
      touching[k] = touching[k] || clearances[k].distance <= 0.0;
  }
  std::vector<std::string> dropped;
  for (size_t k = 0; k < sampled.bodies.size(); ++k) {
    const auto& [a, b] = sampled.bodies[k];
    if (!touching[k]) {
      scene->self_pairs.push_back(sampled.bodies[k]);
      continue;
    }
    dropped.push_back(scene->bodies[a].name + " and " + scene->bodies[b].name);
  }
  if (!dropped.empty()) {
    std::string text = "self-collision: " + std::to_string(dropped.size()) +
                       " sampled body pair(s) touch at the given start or goal and are not "
                       "checked: ";
    for (size_t k = 0; k < dropped.size(); ++k) text += (k ? ", " : "") + dropped[k];
    scene->warnings.push_back(text);
  }
}

}  // namespace

CollisionScene MakeCollisionScene(const ProblemSpec& spec, const RobotModel& robot,
                                  const RobotGeometry& geometry) {
  CollisionScene scene;
  if (spec.collision.bodies.empty()) {
    scene.bodies = BodiesFromUrdf(robot, geometry, spec.collision.ignore_links);
  } else {
    for (const CollisionBodySpec& b : spec.collision.bodies) {
      scene.bodies.emplace_back(b.name.empty() ? b.link : b.name, robot.LinkIndex(b.link), b.origin,
                                b.shape);
    }
  }
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const ObstacleSpec& o = spec.obstacles[i];
    if (!o.parts) {
      scene.obstacles.emplace_back(o.name, o.shape, o.pose);
      continue;
    }
    // Every part carries the obstacle's name (the report names the obstacle, not a voxel) and
    // its index (the hinges count an obstacle once, at its nearest part).
    for (const ObstaclePart& part : *o.parts) {
      scene.obstacles.emplace_back(o.name, part.shape, o.pose * part.offset, static_cast<int>(i));
    }
  }
  scene.obstacle_tree = ObstacleTree(scene.obstacles);
  if (spec.collision.check_geometry == CollisionSpec::CheckGeometry::kMeshes &&
      spec.collision.bodies.empty()) {
    scene.meshes = MeshesFromUrdf(robot, geometry, spec.collision.ignore_links);
  }
  for (const auto& [first, second] : spec.collision.self_pairs) {
    AppendBodyPairs(scene.bodies, robot.LinkIndex(first), robot.LinkIndex(second),
                    &scene.self_pairs);
  }
  if (spec.SamplesSelfPairs()) AddSampledSelfPairs(spec, robot, geometry, &scene);
  scene.checked_geometry = CheckedGeometry(spec, robot, geometry);
  return scene;
}

GeometryOptions GeometryOptionsFor(const ProblemSpec& spec,
                                   const std::vector<std::string>& extra_package_paths) {
  GeometryOptions options;
  options.load_meshes = spec.CollisionActive() && spec.collision.bodies.empty();
  options.ignore_links = spec.collision.ignore_links;
  options.packages.package_paths = extra_package_paths;
  for (const std::string& folder : spec.robot.package_paths) {
    options.packages.package_paths.push_back(folder);
  }
  options.fit = spec.collision.fit;
  options.load_visuals = spec.output.viewer;  // drawn by viewer.html, nothing else
  return options;
}

ObstacleSpec MeshObstacle(const std::string& name, const std::string& path,
                          const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  ObstacleSpec obstacle;
  obstacle.name = name;
  obstacle.pose = pose;
  obstacle.file = path;
  const TriangleMesh mesh =
      ReadMesh(path, "obstacle mesh").Transformed(Eigen::Isometry3d::Identity(), scale);
  try {
    obstacle.parts = std::make_shared<const std::vector<ObstaclePart>>(MeshObstacleParts(mesh));
  } catch (const Error& e) {
    throw Error(e.message(), path);
  }
  return obstacle;
}

ObstacleSpec PointCloudObstacle(const std::string& name, const std::string& path, double resolution,
                                const Eigen::Isometry3d& pose) {
  if (!(resolution >= 1e-3 && resolution <= 1.0)) {
    throw Error("the resolution must be from 0.001 to 1 m", path);
  }
  ObstacleSpec obstacle;
  obstacle.name = name;
  obstacle.pose = pose;
  obstacle.file = path;
  const std::vector<Eigen::Vector3d> points = ReadPointCloud(path);
  try {
    obstacle.parts =
        std::make_shared<const std::vector<ObstaclePart>>(VoxelObstacleParts(points, resolution));
  } catch (const Error& e) {
    throw Error(e.message(), path);
  }
  return obstacle;
}

const EnumNames<SolverSpec::LinearSolver>& LinearSolverNames() {
  using LinearSolver = SolverSpec::LinearSolver;
  static const EnumNames<LinearSolver> names = {
      {LinearSolver::kAuto, "auto"},
      {LinearSolver::kDenseQr, "dense_qr"},
      {LinearSolver::kDenseNormalCholesky, "dense_normal_cholesky"},
      {LinearSolver::kSparseNormalCholesky, "sparse_normal_cholesky"}};
  return names;
}

const EnumNames<InitializationSpec::Kind>& InitializationNames() {
  using Kind = InitializationSpec::Kind;
  static const EnumNames<Kind> names = {{Kind::kAuto, "auto"},
                                        {Kind::kStraightLine, "straight_line"},
                                        {Kind::kWaypoints, "waypoints"},
                                        {Kind::kPlanner, "planner"}};
  return names;
}

const EnumNames<MethodSpec::Kind>& MethodNames() {
  static const EnumNames<MethodSpec::Kind> names = {
      {MethodSpec::Kind::kGpManipulability, "gp_manipulability"},
      {MethodSpec::Kind::kZhangQp, "zhang_qp"},
      {MethodSpec::Kind::kChiaveriniDls, "chiaverini_dls"}};
  return names;
}

InitializationSpec::Kind ProblemSpec::InitializationKind() const {
  if (initialization.kind != InitializationSpec::Kind::kAuto) return initialization.kind;
  const bool plannable = collision.enabled && !obstacles.empty() && !end_effector_path.enabled() &&
                         end_effector_waypoints.empty() && !goal.position_free;
  return plannable ? InitializationSpec::Kind::kPlanner : InitializationSpec::Kind::kStraightLine;
}

}  // namespace manipopt
