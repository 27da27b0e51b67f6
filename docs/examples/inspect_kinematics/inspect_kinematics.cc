// Kinematics without planning: forward kinematics, the Jacobian, the manipulability index and
// its gradient at a configuration, with the preallocated workspace a control loop would reuse.
// Usage: inspect_kinematics path/to/robot.urdf [q1 q2 ... qn]   (default: the middle of the
// joint ranges, 0 for a continuous joint)
#include <cmath>
#include <cstdlib>
#include <iostream>

#include <manipopt/manipopt.h>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: inspect_kinematics ROBOT.urdf [q1 ... qn]\n";
    return 2;
  }
  try {
    const manipopt::RobotModel model = manipopt::RobotModel::FromUrdfFile(argv[1]);
    const int n = model.num_joints();
    Eigen::VectorXd q(n);
    for (int j = 0; j < n; ++j) {
      const manipopt::Joint& joint = model.joints()[j];
      const bool bounded = std::isfinite(joint.lower) && std::isfinite(joint.upper);
      q[j] = argc == 2 + n ? std::atof(argv[2 + j])
             : bounded     ? 0.5 * (joint.lower + joint.upper)
                           : 0.0;
    }
    if (argc != 2 && argc != 2 + n) {
      std::cerr << model.tip_link() << " chain has " << n << " joints: give all " << n << "\n";
      return 2;
    }

    manipopt::KinematicsData data(model);  // allocated once, reused by every call
    manipopt::ComputeForwardKinematics(model, q, &data);
    manipopt::JointVector gradient;
    const double m =
        manipopt::ManipulabilityWithGradient(data, manipopt::ManipulabilityRows::kAll, &gradient);
    std::cout << n << " joints, tip " << model.tip_link() << "\n"
              << "q        = " << q.transpose() << "\n"
              << "tip      = " << data.tip_pose.translation().transpose() << " m\n"
              << "J (6x" << n << ", linear rows first) =\n"
              << data.jacobian << "\n"
              << "m        = " << m << "\n"
              << "dm/dq    = " << gradient.transpose() << "\n";

    // The same and more (singular values, per-direction indices) in one call.
    const manipopt::Inspection inspection = manipopt::Inspect(model, q);
    std::cout << "sigma    = " << inspection.singular_values.transpose() << "\n"
              << "1/cond   = " << inspection.inverse_condition << "\n";
    return 0;
  } catch (const manipopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
