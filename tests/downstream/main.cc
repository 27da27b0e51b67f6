// Downstream smoke program: load a URDF through the installed library and print m at a pose.
#include <iostream>

#include "kinematics/kinematics.h"
#include "kinematics/manipulability.h"
#include "kinematics/robot_model.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const manipopt::RobotModel model = manipopt::RobotModel::FromUrdfFile(argv[1]);
  manipopt::KinematicsData data(model);
  Eigen::VectorXd q(6);
  q << 0.3, -1.2, 1.6, -1.9, -1.5707963, 0.4;
  manipopt::ComputeForwardKinematics(model, q, &data);
  const double m = manipopt::Manipulability(data.jacobian, manipopt::ManipulabilityRows::kAll);
  std::cout << "m = " << m << "\n";
  return m > 0.3 && m < 0.31 ? 0 : 1;
}
