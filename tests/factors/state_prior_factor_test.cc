// StatePriorFactor: a prior on some components of a support state.
#include <manipopt/factors/state_prior_factor.h>

#include <cmath>

#include <gtest/gtest.h>

#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

TEST(StatePriorFactorTest, ConstrainsOnlyGivenComponents) {
  Eigen::VectorXd mean(4), sigma(4);
  mean << 1, 2, 0, 0;
  sigma << 0.1, 0.1, INFINITY, 0.5;  // position both joints, velocity of joint 2 only
  const StatePriorFactor factor(mean, sigma);
  EXPECT_EQ(factor.num_residuals(), 3);
  const std::vector<double> x = {1.5, 2.0, 9.0, -1.0};
  const std::vector<double> r = Evaluate(factor, {x});
  EXPECT_NEAR(r[0], 5.0, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], -2.0, 1e-12);
  ExpectJacobiansMatchNumeric(factor, {x});
}

}  // namespace
}  // namespace manipopt::test
