// Shared helpers for the test suite: bundled robot paths and seeded random configurations.
#pragma once

#include <random>
#include <string>

#include <Eigen/Core>

#include "kinematics/robot_model.h"

namespace manipopt::test {

inline std::string RobotPath(const std::string& stem) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/" + stem + ".urdf";
}

inline RobotModel LoadRobot(const std::string& stem, const std::string& tip = "") {
  return RobotModel::FromUrdfFile(RobotPath(stem), "", tip);
}

/// Uniform within the limits (±π for unlimited joints), from a generator the caller seeds.
inline Eigen::VectorXd RandomConfiguration(const RobotModel& model, std::mt19937* rng) {
  Eigen::VectorXd q(model.num_joints());
  for (int j = 0; j < model.num_joints(); ++j) {
    const Joint& joint = model.joints()[j];
    const double lo = joint.has_position_limits() ? joint.lower : -3.14159;
    const double hi = joint.has_position_limits() ? joint.upper : 3.14159;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(*rng);
  }
  return q;
}

}  // namespace manipopt::test
