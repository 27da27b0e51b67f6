// Shared by the factor tests: the Jacobian check of every analytic Jacobian against Ceres'
// numerical derivatives, and small helpers (parameter blocks, the UR10).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include <manipopt/kinematics/robot_model.h>
#include "test_support.h"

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

/// [θ; θ̇] as one parameter block.
inline std::vector<double> State(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  std::vector<double> x(q.data(), q.data() + q.size());
  x.insert(x.end(), v.data(), v.data() + v.size());
  return x;
}

/// The residuals of `cost` at `blocks` (no Jacobians).
inline std::vector<double> Evaluate(const ceres::CostFunction& cost,
                                    const std::vector<std::vector<double>>& blocks) {
  std::vector<const double*> pointers;
  for (const auto& b : blocks) pointers.push_back(b.data());
  std::vector<double> r(cost.num_residuals());
  EXPECT_TRUE(cost.Evaluate(pointers.data(), r.data(), nullptr));
  return r;
}

/// The bundled UR10, and a configuration of it with the elbow angle given (0: singular).
inline std::shared_ptr<const RobotModel> Ur10() {
  return std::make_shared<const RobotModel>(LoadRobot("ur10"));
}

inline Eigen::VectorXd Ur10Q(double elbow) {
  Eigen::VectorXd q(6);
  q << 0.4, -1.1, elbow, -1.3, 1.2, 0.7;
  return q;
}

}  // namespace manipopt::test
