// Manipulability measures of a Jacobian and their analytic gradients.
//
// The Yoshikawa index of a row block A (k×n) of J is m = √det(AAᵀ) = σ₁⋯σ_k (for n < k it is
// generalised to √det(AᵀA) = σ₁⋯σ_n). Its gradient uses an inverse (square A) or Cholesky
// when A is well conditioned and the singular-value product form otherwise, so it is finite
// and exact at and near singular configurations (docs/kinematics.md).
#pragma once

#include <string>

#include <Eigen/Core>

#include <manipopt/core/enum_names.h>
#include <manipopt/kinematics/kinematics.h>

namespace manipopt {

/// Which rows of J the index measures.
enum class ManipulabilityRows { kAll, kTranslational, kRotational };

/// The rows' names: "all", "translational", "rotational".
const EnumNames<ManipulabilityRows>& ManipulabilityRowNames();
/// "all", "translational" or "rotational".
inline const char* ToString(ManipulabilityRows rows) {
  return NameOf(ManipulabilityRowNames(), rows);
}
/// Parses the names of ToString; returns false for anything else.
inline bool ParseManipulabilityRows(const std::string& text, ManipulabilityRows* rows) {
  return ValueNamed(ManipulabilityRowNames(), text, rows);
}

/// Singular values of a row block, descending (min(k, n) of them).
using SingularValues = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

/// \brief The Yoshikawa index of the selected rows of J.
double Manipulability(const Jacobian& jacobian, ManipulabilityRows rows);

/// \brief The index and its gradient with respect to q (∂m/∂q_j, n values).
/// Requires ComputeForwardKinematics on data; ∂J is not needed (the gradient contracts J's
/// closed-form derivatives in O(n), docs/kinematics.md). Allocation-free.
double ManipulabilityWithGradient(const KinematicsData& data, ManipulabilityRows rows,
                                  JointVector* gradient);

/// \brief Singular values of the selected rows of J, descending.
SingularValues ComputeSingularValues(const Jacobian& jacobian, ManipulabilityRows rows);

/// \brief The smallest singular value of the full J (of min(6, n)). From the smallest eigenvalue
/// of the smaller Gram matrix when J is well conditioned (for n ≥ 6 by Laguerre's method on its
/// tridiagonal form, docs/kinematics.md), from the SVD otherwise, so it stays exact near
/// singularities.
double SmallestSingularValue(const Jacobian& jacobian);

/// \brief σ_min / σ_max of the selected rows (0 at a singularity, 1 when isotropic).
double InverseCondition(const Jacobian& jacobian, ManipulabilityRows rows);

}  // namespace manipopt

namespace manipopt {

/// A tip twist [v; ω] in the base frame.
using Twist = Eigen::Matrix<double, 6, 1>;

/// \brief ‖J⁺ẋ‖∞: the largest joint speed needed to move the tip with twist ẋ (minimum-norm
/// joint velocity). +inf when ẋ leaves the range of J (the motion is impossible there).
double JointSpeedForTipTwist(const Jacobian& jacobian, const Twist& twist);

/// SmallestSingularValue(J) and JointSpeedForTipTwist(J, ẋ) at once, sharing one Gram matrix
/// (the dense report's per-sample figures).
struct SigmaMinAndJointSpeed {
  double sigma_min = 0.0;
  double joint_speed = 0.0;
};
SigmaMinAndJointSpeed ComputeSigmaMinAndJointSpeed(const Jacobian& jacobian, const Twist& twist);

/// The unit of the manipulability index of `robot` over `rows` (m³ for a revolute chain's
/// translational rows, 1 for the rotational ones alone), for a chart's axis.
std::string ManipulabilityUnit(const RobotModel& robot, ManipulabilityRows rows);

}  // namespace manipopt
