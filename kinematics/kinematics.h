// Forward kinematics, the geometric Jacobian and its derivatives, following the Model/Data
// split: RobotModel is const and shared, KinematicsData is a preallocated workspace that
// ComputeForwardKinematics fills once per configuration and the queries below then read.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

/// 6×n geometric Jacobian, rows [v; ω], base frame, reference point at the tip origin.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
/// 3×n translational Jacobian of a point.
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxJoints>;

/// \brief Workspace for one configuration of one RobotModel. Construct once, reuse: nothing
/// here allocates after construction.
struct KinematicsData {
  /// Whether the n matrices of jacobian_derivatives are made now (ComputeJacobianDerivatives
  /// then allocates nothing) or only on first use: the planner's kinematics cache keeps one
  /// KinematicsData per evaluation point and never needs them.
  enum class Derivatives { kAllocated, kOnFirstUse };
  explicit KinematicsData(const RobotModel& model,
                          Derivatives derivatives = Derivatives::kAllocated);

  JointVector q;
  /// World (base-frame) pose of each moving joint's frame after its motion, i.e. of the frame
  /// of the link it moves.
  std::vector<Eigen::Isometry3d> joint_frames;
  /// World joint axes z_k, and a point p_k on each (the joint frame origin).
  std::vector<Eigen::Vector3d> joint_axes;
  Eigen::Isometry3d tip_pose = Eigen::Isometry3d::Identity();
  Jacobian jacobian;
  /// jacobian_derivatives[j] = ∂J/∂q_j; filled by ComputeJacobianDerivatives.
  std::vector<Jacobian> jacobian_derivatives;
};

/// \brief Joint frames, tip pose and Jacobian at q. Throws manipopt::Error if q has the wrong
/// size.
void ComputeForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                              KinematicsData* data);

/// \brief ∂J/∂q_j for every j, from the Jacobian columns alone (closed form, no differencing).
/// Requires ComputeForwardKinematics on the same data. Allocates only for data made with
/// Derivatives::kOnFirstUse, on its first call.
void ComputeJacobianDerivatives(const RobotModel& model, KinematicsData* data);

/// \brief World pose of link `link` (an index into model.links()).
Eigen::Isometry3d LinkPose(const RobotModel& model, const KinematicsData& data, int link);

/// \brief Translational Jacobian of a point rigidly attached to link `link`, given by its
/// current world position: column k is z_k × (point − p_k) for revolute and z_k for prismatic
/// joints at or before the link, zero after it.
void ComputePointJacobian(const RobotModel& model, const KinematicsData& data, int link,
                          const Eigen::Vector3d& point_world, PointJacobian* jacobian);

}  // namespace manipopt
