// Forward kinematics and the closed-form Jacobian derivatives (docs/kinematics.md).
#include <manipopt/kinematics/kinematics.h>

#include <cmath>
#include <string>

#include <manipopt/core/error.h>

namespace manipopt {
namespace {

// R ← R·Rot(axis, angle). Most URDF axes are ±z: that case mixes two columns instead of a
// full 3×3 product.
void Rotate(const Eigen::Vector3d& axis, double angle, Eigen::Matrix3d* rotation) {
  if (axis.x() == 0.0 && axis.y() == 0.0) {
    const double c = std::cos(angle), s = axis.z() > 0 ? std::sin(angle) : -std::sin(angle);
    const Eigen::Vector3d x = rotation->col(0), y = rotation->col(1);
    rotation->col(0) = c * x + s * y;
    rotation->col(1) = c * y - s * x;
  } else {
    *rotation = *rotation * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  }
}

}  // namespace

KinematicsData::KinematicsData(const RobotModel& model, Derivatives derivatives)
    : q(JointVector::Zero(model.num_joints())),
      joint_frames(model.num_joints(), Eigen::Isometry3d::Identity()),
      joint_axes(model.num_joints(), Eigen::Vector3d::UnitZ()),
      jacobian(Jacobian::Zero(6, model.num_joints())) {
  if (derivatives == Derivatives::kAllocated) {
    jacobian_derivatives.assign(model.num_joints(), Jacobian::Zero(6, model.num_joints()));
  }
}

void ComputeForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                              KinematicsData* data) {
  const int n = model.num_joints();
  if (q.size() != n) {
    throw Error("expected " + std::to_string(n) + " joint values, got " + std::to_string(q.size()));
  }
  data->q = q;
  const std::vector<Joint>& joints = model.joints();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Joint& joint = joints[k];
    position += rotation * joint.origin.translation();
    rotation = rotation * joint.origin.linear();
    if (joint.is_revolute()) {
      Rotate(joint.axis, q[k], &rotation);
    } else {
      position += rotation * (q[k] * joint.axis);
    }
    data->joint_frames[k].linear() = rotation;
    data->joint_frames[k].translation() = position;
    data->joint_axes[k].noalias() = rotation * joint.axis;
  }
  const Link& tip = model.tip();
  data->tip_pose = tip.joint < 0 ? tip.offset : data->joint_frames[tip.joint] * tip.offset;

  const Eigen::Vector3d& tip_position = data->tip_pose.translation();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d& z = data->joint_axes[k];
    if (joints[k].is_revolute()) {
      data->jacobian.col(k).head<3>() = z.cross(tip_position - data->joint_frames[k].translation());
      data->jacobian.col(k).tail<3>() = z;
    } else {
      data->jacobian.col(k).head<3>() = z;
      data->jacobian.col(k).tail<3>().setZero();
    }
  }
}

void ComputeJacobianDerivatives(const RobotModel& model, KinematicsData* data) {
  // Moving joint j rotates (revolute) everything after it about z_j, or translates it
  // (prismatic). For column k of J = [Jv_k; Jω_k]:
  //   j ≤ k, j revolute:  ∂Jv_k = z_j × Jv_k,  ∂Jω_k = z_j × Jω_k
  //   j > k:              ∂Jv_k = Jω_k × Jv_j (the tip moves by Jv_j), ∂Jω_k = 0
  //   j ≤ k, j prismatic: 0 (a translation changes neither axes nor lever arms after it).
  const int n = model.num_joints();
  if (static_cast<int>(data->jacobian_derivatives.size()) != n) {
    data->jacobian_derivatives.assign(n, Jacobian::Zero(6, n));  // Derivatives::kOnFirstUse
  }
  const std::vector<Joint>& joints = model.joints();
  const Jacobian& J = data->jacobian;
  for (int j = 0; j < n; ++j) {
    Jacobian& dJ = data->jacobian_derivatives[j];
    const Eigen::Vector3d& z_j = data->joint_axes[j];
    const bool revolute = joints[j].is_revolute();
    for (int k = 0; k < n; ++k) {
      if (j <= k) {
        if (revolute) {
          dJ.col(k).head<3>() = z_j.cross(J.col(k).head<3>());
          dJ.col(k).tail<3>() = z_j.cross(J.col(k).tail<3>());
        } else {
          dJ.col(k).setZero();
        }
      } else {
        dJ.col(k).head<3>() = J.col(k).tail<3>().cross(J.col(j).head<3>());
        dJ.col(k).tail<3>().setZero();
      }
    }
  }
}

Eigen::Isometry3d LinkPose(const RobotModel& model, const KinematicsData& data, int link) {
  const Link& l = model.links().at(link);
  return l.joint < 0 ? l.offset : data.joint_frames[l.joint] * l.offset;
}

void ComputePointJacobian(const RobotModel& model, const KinematicsData& data, int link,
                          const Eigen::Vector3d& point_world, PointJacobian* jacobian) {
  const int n = model.num_joints();
  const int last_joint = model.links().at(link).joint;
  jacobian->setZero(3, n);
  for (int k = 0; k <= last_joint; ++k) {
    const Eigen::Vector3d& z = data.joint_axes[k];
    jacobian->col(k) =
        model.joints()[k].is_revolute()
            ? Eigen::Vector3d(z.cross(point_world - data.joint_frames[k].translation()))
            : z;
  }
}

}  // namespace manipopt
