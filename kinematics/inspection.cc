// Inspect(): one configuration's pose, indices and agility figures.
#include <manipopt/kinematics/inspection.h>

namespace manipopt {

Inspection Inspect(const RobotModel& model, const Eigen::VectorXd& q) {
  KinematicsData data(model);
  ComputeForwardKinematics(model, q, &data);

  Inspection out;
  out.q = q;
  out.within_limits = model.WithinLimits(q);
  out.tip_position = data.tip_pose.translation();
  out.tip_orientation = Eigen::Quaterniond(data.tip_pose.linear()).normalized();
  if (out.tip_orientation.w() < 0.0) out.tip_orientation.coeffs() *= -1.0;
  JointVector gradient;
  out.manipulability_all = ManipulabilityWithGradient(data, ManipulabilityRows::kAll, &gradient);
  out.manipulability_gradient = gradient;
  out.manipulability_translational =
      Manipulability(data.jacobian, ManipulabilityRows::kTranslational);
  out.manipulability_rotational = Manipulability(data.jacobian, ManipulabilityRows::kRotational);
  out.singular_values = ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll);
  out.inverse_condition = InverseCondition(data.jacobian, ManipulabilityRows::kAll);
  out.jacobian = data.jacobian;
  for (int axis = 0; axis < 3; ++axis) {
    Twist twist = Twist::Zero();
    twist[axis] = 0.01;
    out.joint_speed_for_1cm_per_s[axis] = JointSpeedForTipTwist(data.jacobian, twist);
  }
  return out;
}

}  // namespace manipopt
