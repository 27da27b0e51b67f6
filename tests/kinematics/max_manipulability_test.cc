// EstimateMaxManipulability: the known maximum of a planar arm, an upper bound on sampled
// values for real arms, the documented UR10 figure, determinism.
#include <manipopt/kinematics/max_manipulability.h>

#include <random>

#include <gtest/gtest.h>

#include <manipopt/kinematics/kinematics.h>
#include "test_support.h"

namespace manipopt {
namespace {

TEST(MaxManipulabilityTest, PlanarArmReachesItsClosedFormMaximum) {
  // Planar 3R, links 0.5, 0.5: the (v_x, v_y, ω_z) Jacobian has det = l1·l2·sin θ2, so the
  // largest m is l1·l2 = 0.25, at θ2 = ±π/2 (inside the ±π limits).
  const RobotModel planar = test::LoadRobot("planar3");
  EXPECT_NEAR(EstimateMaxManipulability(planar, ManipulabilityRows::kAll), 0.25, 1e-6);
}

TEST(MaxManipulabilityTest, NoSampledConfigurationExceedsTheEstimate) {
  for (const char* stem : {"ur10", "panda", "iiwa14"}) {
    const RobotModel model = test::LoadRobot(stem);
    KinematicsData data(model);
    std::mt19937 rng(31);
    for (ManipulabilityRows rows : {ManipulabilityRows::kAll, ManipulabilityRows::kTranslational,
                                    ManipulabilityRows::kRotational}) {
      const double estimate = EstimateMaxManipulability(model, rows);
      ASSERT_GT(estimate, 0.0) << stem;
      double sampled = 0.0;
      for (int i = 0; i < 2000; ++i) {
        ComputeForwardKinematics(model, test::RandomConfiguration(model, &rng), &data);
        sampled = std::max(sampled, Manipulability(data.jacobian, rows));
      }
      EXPECT_LE(sampled, estimate * (1.0 + 1e-9)) << stem;
      EXPECT_GT(sampled, 0.5 * estimate) << stem;  // the estimate is not wildly above either
      EXPECT_EQ(EstimateMaxManipulability(model, rows), estimate) << stem;  // deterministic
    }
  }
}

TEST(MaxManipulabilityTest, Ur10MatchesTheDocumentedFigure) {
  // docs/results.md and every Fig. 3 report: m_max = 0.3578 for the UR10 (all rows).
  EXPECT_NEAR(EstimateMaxManipulability(test::LoadRobot("ur10"), ManipulabilityRows::kAll),
              0.35778936558822644, 1e-12);
}

}  // namespace
}  // namespace manipopt
