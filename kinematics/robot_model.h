// RobotModel: the immutable kinematic description of a serial chain (base link to tip link) read
// from a URDF. Fixed joints are folded into constant transforms so that kinematics only visits
// the moving joints. Kinematic quantities live in KinematicsData (kinematics/kinematics.h); the
// links' collision and visual geometry in RobotGeometry (kinematics/robot_geometry.h), beside it.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace manipopt {

/// Largest number of moving joints in a chain. Fixed-capacity Eigen types use it so that the
/// kinematics hot path never allocates.
constexpr int kMaxJoints = 12;

/// A joint-space vector with fixed capacity kMaxJoints (no heap allocation).
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;

enum class JointType { kRevolute, kContinuous, kPrismatic };

/// \brief One moving joint of the chain.
struct Joint {
  std::string name;
  JointType type = JointType::kRevolute;
  /// Pose of the joint frame (before its motion) in the frame of the previous moving joint
  /// (after its motion), or in the base frame for the first joint; fixed joints folded in.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  /// Unit axis in the joint frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Position limits; -inf/+inf for a continuous joint.
  double lower = 0.0;
  double upper = 0.0;
  /// Speed limit (rad/s or m/s); +inf when the URDF gives none (continuous joints only).
  double max_velocity = 0.0;

  bool is_revolute() const { return type != JointType::kPrismatic; }
  bool has_position_limits() const { return type != JointType::kContinuous; }
  /// The range samplers draw from (random starts, inverse kinematics, RRT-Connect): the limits,
  /// or one turn, [−π, π], for a continuous joint.
  double sampling_lower() const { return has_position_limits() ? lower : -kPi; }
  double sampling_upper() const { return has_position_limits() ? upper : kPi; }

  static constexpr double kPi = 3.14159265358979323846;
};

/// \brief A link that moves with the chain (on it, or fixed off it), located relative to the
/// moving joint that carries it.
struct Link {
  std::string name;
  /// Index of the last moving joint between the base and this link; -1 if none (fixed to base).
  int joint = -1;
  /// Pose of the link frame in that joint's frame (after its motion), or in the base frame.
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  /// False for a link off the chain: beyond the tip or branching off a chain link (a hand,
  /// fingers, a camera mount), carried by the chain link it hangs from.
  bool on_chain = true;
};

/// \brief A movable joint off the chain (a gripper's finger joint), held at one position so that
/// the links beyond it move with the chain as if the joint were fixed.
struct HeldJoint {
  std::string name;
  double position = 0.0;  ///< rad or m
  /// True when the held positions the model was loaded with (the config's robot.fixed_joints)
  /// gave it;
  /// otherwise the joint's zero, or the limit nearest zero when zero lies outside them.
  bool given = false;
};

/// Positions of movable joints off the chain (a gripper's fingers: the config's
/// robot.fixed_joints), by joint name; the links beyond them are placed accordingly.
using HeldPositions = std::vector<std::pair<std::string, double>>;

/// \brief A serial chain from a URDF, validated on construction.
///
/// Throws manipopt::Error for a broken URDF, unknown or ambiguous links, or unsupported features
/// (mimic, floating or planar joints on the chain).
class RobotModel {
 public:
  /// \param[in] path URDF file.
  /// \param[in] base base link name; empty means the URDF root link.
  /// \param[in] tip tip link name; empty means the default tip (see docs/kinematics.md).
  /// \param[in] held_positions where movable joints off the chain are held (HeldJoint).
  static RobotModel FromUrdfFile(const std::string& path, const std::string& base = "",
                                 const std::string& tip = "",
                                 const HeldPositions& held_positions = {});
  /// \param[in] source_name how errors name the source (a file name or "<string>"); relative
  /// mesh paths are resolved against its folder.
  static RobotModel FromUrdfString(const std::string& xml, const std::string& base = "",
                                   const std::string& tip = "",
                                   const std::string& source_name = "<string>",
                                   const HeldPositions& held_positions = {});

  const std::string& name() const { return name_; }
  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  /// The links of the chain in order, from the base (index 0) to the tip (tip_index()), then
  /// the links off the chain that move with it (Link::on_chain false), each after its parent.
  const std::vector<Link>& links() const { return links_; }
  int tip_index() const { return tip_index_; }
  const Link& tip() const { return links_[tip_index_]; }
  const std::string& base_link() const { return links_.front().name; }
  const std::string& tip_link() const { return tip().name; }
  /// The movable joints off the chain whose links are carried (held at a position).
  const std::vector<HeldJoint>& held_joints() const { return held_joints_; }
  std::vector<std::string> joint_names() const;
  /// Index into links(), or -1 if the link does not move with the chain.
  int LinkIndex(const std::string& link_name) const;
  /// True if every position lies within its limits (to 1e-12).
  bool WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  RobotModel() = default;
  std::string name_;
  std::vector<Joint> joints_;
  std::vector<Link> links_;
  int tip_index_ = 0;
  std::vector<HeldJoint> held_joints_;
};

}  // namespace manipopt
