// Jacobian checks for factors: every analytic Jacobian against Ceres' numerical derivatives.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

namespace manipopt::test {

/// Checks every Jacobian block of `cost` at `blocks` against Ridders-extrapolated numerical
/// differences: each entry's error must be below precision · max(1, largest entry of the block).
/// (An error relative to each entry alone would fail on entries that are exactly zero
/// analytically and 1e-12 numerically.)
inline void ExpectJacobiansMatchNumeric(const ceres::CostFunction& cost,
                                        const std::vector<std::vector<double>>& blocks,
                                        double precision = 1e-7) {
  ceres::NumericDiffOptions options;
  options.ridders_relative_initial_step_size = 1e-5;  // small: near-singular points
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  const ceres::GradientChecker checker(&cost, no_manifolds, options);
  std::vector<const double*> pointers;
  for (const std::vector<double>& block : blocks) pointers.push_back(block.data());
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(pointers.data(), precision, &results);
  ASSERT_TRUE(results.return_value) << "the cost function failed";
  for (size_t b = 0; b < blocks.size(); ++b) {
    // Plain loops: the matrices were allocated inside libceres, whose Eigen alignment settings
    // need not match this build's vectorised reductions (ASan flags the reads).
    const auto& analytic = results.jacobians[b];
    const auto& numeric = results.numeric_jacobians[b];
    ASSERT_EQ(analytic.size(), numeric.size());
    double scale = 1.0, error = 0.0;
    for (Eigen::Index i = 0; i < numeric.size(); ++i) {
      scale = std::max(scale, std::abs(numeric.data()[i]));
      error = std::max(error, std::abs(analytic.data()[i] - numeric.data()[i]));
    }
    EXPECT_LE(error, precision * scale) << "block " << b << "\n" << results.error_log;
  }
}

}  // namespace manipopt::test
