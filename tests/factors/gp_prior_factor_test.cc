// GpPriorFactor: the whitened GP prior error and its Jacobians.
#include <manipopt/factors/gp_prior_factor.h>

#include <cmath>

#include <gtest/gtest.h>

#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

TEST(GpPriorFactorTest, ResidualIsWhitenedErrorAndJacobiansMatch) {
  const Eigen::MatrixXd qc = 1e5 * Eigen::MatrixXd::Identity(3, 3);
  const GpPriorFactor factor(0.1, qc);
  const std::vector<double> x1 = {2, -5, 7, -1, 2, -9}, x2 = {-8, 4, -8, 3, -4, 7};
  const std::vector<double> r = Evaluate(factor, {x1, x2});
  double cost = 0.0;
  for (double ri : r) cost += 0.5 * ri * ri;
  EXPECT_NEAR(cost, 2.44252e6 / 1e5, 1e-4);
  ExpectJacobiansMatchNumeric(factor, {x1, x2});
}

}  // namespace
}  // namespace manipopt::test
