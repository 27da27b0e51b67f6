// Everything `manipopt inspect` reports about one configuration, computed by the library so
// that embedding code gets the same numbers as the CLI.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

struct Inspection {
  Eigen::VectorXd q;
  bool within_limits = false;
  Eigen::Vector3d tip_position;
  Eigen::Quaterniond tip_orientation;  ///< w ≥ 0
  double manipulability_all = 0.0;
  double manipulability_translational = 0.0;
  double manipulability_rotational = 0.0;
  Eigen::VectorXd singular_values;  ///< of the full J, descending
  double inverse_condition = 0.0;
  Jacobian jacobian;
  Eigen::VectorXd manipulability_gradient;  ///< of the full-row index
  /// ‖J⁺ẋ‖∞ for a 1 cm/s tip motion along base x, y, z; +inf where impossible.
  std::array<double, 3> joint_speed_for_1cm_per_s{};
};

/// \brief Evaluates q (which may lie outside the limits). Throws manipopt::Error on a size
/// mismatch.
Inspection Inspect(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace manipopt
