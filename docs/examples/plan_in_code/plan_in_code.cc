// Builds a planning problem in C++ (no YAML), plans, and samples the result: the library use
// an embedding application needs. Usage: plan_in_code path/to/ur10.urdf
#include <iostream>
#include <memory>

#include <manipopt/manipopt.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_in_code ROBOT.urdf\n";
    return 2;
  }
  try {
    // The kinematic chain, and beside it the links' collision geometry (what obstacles are
    // kept from), both read from the URDF.
    auto robot =
        std::make_shared<const manipopt::RobotModel>(manipopt::RobotModel::FromUrdfFile(argv[1]));
    auto geometry = std::make_shared<const manipopt::RobotGeometry>(
        manipopt::RobotGeometry::FromUrdfFile(*robot, argv[1]));

    manipopt::ProblemSpec spec;  // defaults: 10 s, 11 support states, Qc = 1e5·I, Σ_S = 1e-4
    spec.robot.urdf = argv[1];
    spec.start.position.resize(6);
    spec.start.position << 0.3, -1.2, 0.001, -1.9, -1.5707963, 0.4;  // near-singular elbow
    spec.goal.position.resize(6);
    spec.goal.position << 1.0, -1.4, 1.0, -1.2, -1.5707963, 0.5;
    // An obstacle: the URDF's collision bodies keep clear of it (hinge factors on every support
    // and interpolated state, then a dense check of the result).
    manipopt::ObstacleSpec ball;
    ball.name = "ball";
    ball.shape = manipopt::Shape::Sphere(0.15);
    ball.pose.translation() << -0.6, -0.6, 0.3;
    spec.obstacles.push_back(ball);

    const manipopt::Planner planner(spec, robot, geometry);  // validates the spec
    const manipopt::PlanResult result = planner.Plan();

    // The optimised trajectory is continuous: query it at any time.
    Eigen::VectorXd q, q_dot;
    for (double t : {0.0, 2.5, 5.0, 7.5, 10.0}) {
      result.optimized.Evaluate(t, &q, &q_dot);
      std::cout << "t = " << t << " s  q = " << q.transpose() << "\n";
    }
    const manipopt::Report& report = result.report;
    std::cout << "status " << manipopt::ToString(report.status) << ", average manipulability "
              << report.manipulability_initial.avg << " -> " << report.manipulability_optimized.avg
              << " in " << report.timing_ms.total << " ms, least clearance "
              << report.min_clearance_optimized << " m\n";
    for (const manipopt::Requirement& requirement : report.requirements) {
      if (!requirement.met) {
        std::cout << "not met: " << requirement.name << ": " << requirement.detail << "\n";
      }
    }

    return report.status == manipopt::PlanStatus::kSolved ? 0 : 1;
  } catch (const manipopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
