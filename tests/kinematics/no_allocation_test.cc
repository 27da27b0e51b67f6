// The kinematics hot path (FK, J, ∂J, index and gradient) must not touch the heap. This test
// is compiled with EIGEN_RUNTIME_NO_MALLOC together with the kinematics sources, so any Eigen
// allocation while the guard is off aborts the test.
#include <random>

#include <gtest/gtest.h>

#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include "test_support.h"

namespace manipopt {
namespace {

TEST(NoAllocationTest, FullGradientEvaluation) {
  for (const char* stem : {"ur10", "panda", "planar3"}) {
    const RobotModel model = test::LoadRobot(stem);
    KinematicsData data(model);
    std::mt19937 rng(7);
    // Near-singular points take the SVD path, ordinary ones the inverse or Cholesky path: cover
    // both.
    std::vector<Eigen::VectorXd> configurations;
    for (int i = 0; i < 10; ++i) configurations.push_back(test::RandomConfiguration(model, &rng));
    configurations.push_back(Eigen::VectorXd::Zero(model.num_joints()));
    JointVector gradient(model.num_joints());
    double sum = 0.0;
    for (const Eigen::VectorXd& q : configurations) {
      Eigen::internal::set_is_malloc_allowed(false);
      ComputeForwardKinematics(model, q, &data);
      ComputeJacobianDerivatives(model, &data);  // still allocation-free, though unused below
      for (ManipulabilityRows rows : {ManipulabilityRows::kAll, ManipulabilityRows::kTranslational,
                                      ManipulabilityRows::kRotational}) {
        sum += ManipulabilityWithGradient(data, rows, &gradient);
        sum += InverseCondition(data.jacobian, rows);
      }
      Eigen::internal::set_is_malloc_allowed(true);
    }
    EXPECT_TRUE(std::isfinite(sum)) << stem;
  }
}

}  // namespace
}  // namespace manipopt
