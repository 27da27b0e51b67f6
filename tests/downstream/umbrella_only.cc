// Downstream smoke program: the umbrella header alone, as an application includes it. The test
// also preprocesses this file to check that no backend header (Ceres, FCL, OMPL, yaml-cpp,
// urdfdom) comes with it. Usage: umbrella_only path/to/ur10.urdf
#include <iostream>

#include <manipopt/manipopt.h>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const manipopt::RobotModel model = manipopt::RobotModel::FromUrdfFile(argv[1]);
  manipopt::KinematicsData data(model);
  Eigen::VectorXd q(6);
  q << 0.3, -1.2, 1.6, -1.9, -1.5707963, 0.4;
  manipopt::ComputeForwardKinematics(model, q, &data);
  const double m = manipopt::Manipulability(data.jacobian, manipopt::ManipulabilityRows::kAll);
  std::cout << "manipopt " << manipopt::Version() << " (" << MANIPOPT_VERSION_STRING
            << "): m = " << m << "\n";
  return m > 0.3 && m < 0.31 && std::string(manipopt::Version()) == MANIPOPT_VERSION_STRING ? 0 : 1;
}
