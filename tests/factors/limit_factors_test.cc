// LimitFactor: joint position and speed hinges on both sides and inside, pooled points;
// AccelerationLimitFactor at an interval's ends; PeakLimitFactor (positions, speeds) between them.
#include <manipopt/factors/limit_factors.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/core/trajectory.h>

#include "factors/factor_test_support.h"
#include "test_support.h"

// In manipopt::test, beside the shared helpers (factor_test_support.h).
namespace manipopt::test {
namespace {

LimitHinge Hinge() {
  LimitHinge h;
  h.lower = {-1.0, -2.0, -INFINITY};
  h.upper = {1.0, 0.5, INFINITY};
  h.margin = 0.1;
  h.sigma = 0.01;
  return h;
}

TEST(LimitFactorTest, JointHingeOnBothSidesAndInside) {
  const LimitFactor factor(LimitFactor::Quantity::kPosition, Hinge(), {EvaluationPoint::Support()});
  // Joint 1 below lo+μ, joint 2 above hi−μ, joint 3 unlimited.
  // One residual: ‖c‖/σ, so the cost is Σ_j ½c_j²/σ² as with one residual per joint.
  EXPECT_EQ(factor.num_residuals(), 1);
  const std::vector<double> outside = {-0.95, 0.45, 100.0, 5, 5, 5};
  std::vector<double> r = Evaluate(factor, {outside});
  EXPECT_NEAR(r[0], std::hypot(0.05, 0.05) / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {outside});
  const std::vector<double> below_only = {-0.95, 0.0, 0.0, 5, 5, 5};
  EXPECT_NEAR(Evaluate(factor, {below_only})[0], 0.05 / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {below_only});
  const std::vector<double> above_only = {0.0, 0.45, 0.0, 5, 5, 5};
  EXPECT_NEAR(Evaluate(factor, {above_only})[0], 0.05 / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(factor, {above_only});
  const std::vector<double> inside = {0.2, -1.0, 3.0, 5, 5, 5};
  r = Evaluate(factor, {inside});
  EXPECT_EQ(r[0], 0.0);
  ExpectJacobiansMatchNumeric(factor, {inside});
  const std::vector<double> far_below = {-3.0, -5.0, 0.0, 0, 0, 0};
  ExpectJacobiansMatchNumeric(factor, {far_below});
}

TEST(LimitFactorTest, VelocityHingeOnBothSidesAndInterpolated) {
  const LimitFactor support(LimitFactor::Quantity::kVelocity, Hinge(),
                            {EvaluationPoint::Support()});
  // Two residuals: the largest excess, then the other joints folded (joint 3 is unlimited).
  ASSERT_EQ(support.num_residuals(), 2);
  const std::vector<double> fast = {0, 0, 0, 1.5, -2.5, 7.0};
  std::vector<double> r = Evaluate(support, {fast});
  EXPECT_NEAR(r[0], 0.6 / 0.01, 1e-9);  // a tie: the first joint
  EXPECT_NEAR(r[1], 0.6 / 0.01, 1e-9);
  const std::vector<double> second_largest = {0, 0, 0, 1.0, -2.8, 7.0};
  r = Evaluate(support, {second_largest});
  EXPECT_NEAR(r[0], 0.9 / 0.01, 1e-9);
  EXPECT_NEAR(r[1], 0.1 / 0.01, 1e-9);
  ExpectJacobiansMatchNumeric(support, {second_largest});
  const std::vector<double> one_over = {0, 0, 0, 0.0, -2.8, 7.0};
  r = Evaluate(support, {one_over});
  EXPECT_NEAR(r[0], 0.9 / 0.01, 1e-9);
  EXPECT_EQ(r[1], 0.0);
  ExpectJacobiansMatchNumeric(support, {one_over});
  // Just inside and just outside the margin on each side. (Where two excesses are equal in
  // magnitude the rows swap joints: the cost stays smooth, the rows do not, so no tie here.)
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, 0.899, -1.899, 1.0}});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, 0.901, -1.903, 1.0}});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, 0.903, -1.901, 1.0}});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, -0.901, 0.403, 1.0}});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, -0.899, 0.401, 1.0}});
  ExpectJacobiansMatchNumeric(support, {std::vector<double>{0, 0, 0, 0.2, -0.3, 1.0}});

  const LimitFactor interpolated(LimitFactor::Quantity::kVelocity, Hinge(),
                                 {EvaluationPoint::Interpolated(0.4, 1.0)});
  const LimitFactor joint_interpolated(LimitFactor::Quantity::kPosition, Hinge(),
                                       {EvaluationPoint::Interpolated(0.4, 1.0)});
  const std::vector<double> x0 = {-2.0, 1.0, 0.0, 3.0, -1.0, 0.0};
  const std::vector<double> x1 = {2.0, 0.0, 1.0, -3.0, 2.0, 0.5};
  ExpectJacobiansMatchNumeric(interpolated, {x0, x1});
  ExpectJacobiansMatchNumeric(joint_interpolated, {x0, x1});
  const std::vector<double> slow0 = {0.1, 0.1, 0.0, 0.1, 0.1, 0.0};
  ExpectJacobiansMatchNumeric(interpolated, {slow0, slow0});
}

TEST(LimitFactorTest, PooledPointsKeepThePerPointCost) {
  // Joint limits pool an interval's points into one residual R, with ½R² = Σ_p ½r_p² of
  // single-point factors. Three interpolated points of a rest-to-rest interval θ: 0 → P on
  // joint 1 (limits ±0.9 with the margin): inside (R = 0), one point over, all three below.
  std::vector<EvaluationPoint> points;
  for (double tau : {0.2, 0.5, 0.8}) points.push_back(EvaluationPoint::Interpolated(tau, 1.0));
  const LimitFactor pooled(LimitFactor::Quantity::kPosition, Hinge(), points);
  ASSERT_EQ(pooled.num_residuals(), 1);
  const std::vector<int> expected_active = {0, 1, 3};
  const std::vector<double> ends = {0.5, 1.5, -10.0};
  for (size_t k = 0; k < ends.size(); ++k) {
    const std::vector<std::vector<double>> blocks = {std::vector<double>(6, 0.0),
                                                     {ends[k], 0.0, 0.0, 0.0, 0.0, 0.0}};
    double squares = 0.0;
    int active = 0;
    for (const EvaluationPoint& p : points) {
      const double r =
          Evaluate(LimitFactor(LimitFactor::Quantity::kPosition, Hinge(), {p}), blocks)[0];
      squares += r * r;
      active += r > 0.0;
    }
    EXPECT_EQ(active, expected_active[k]);
    EXPECT_NEAR(Evaluate(pooled, blocks)[0], std::sqrt(squares), 1e-9 * (1.0 + squares));
    ExpectJacobiansMatchNumeric(pooled, blocks);
  }
  // Speed limits keep two rows per point.
  EXPECT_EQ(LimitFactor(LimitFactor::Quantity::kVelocity, Hinge(), points).num_residuals(), 6);
}

TEST(AccelerationLimitFactorTest, EndsAreTheHermiteAccelerationsAndJacobiansMatch) {
  // Limits ±2 (margin 0.1) on joints 1 and 2, none on joint 3; Δ = 0.5 s.
  LimitHinge hinge;
  hinge.lower = {-2.0, -2.0, -INFINITY};
  hinge.upper = {2.0, 2.0, INFINITY};
  hinge.margin = 0.1;
  hinge.sigma = 0.01;
  const double dt = 0.5;
  const AccelerationLimitFactor factor(hinge, dt);
  ASSERT_EQ(factor.num_residuals(), 4);  // per end: the largest excess, the rest
  // The hinge sees exactly the trajectory's θ̈ just after tᵢ and just before tᵢ₊₁.
  const Eigen::Vector3d q0(0.1, -0.2, 0.3), v0(0.2, 0.1, -0.4), q1(0.3, -0.1, 0.9),
      v1(-0.1, 0.3, 0.2);
  const Trajectory curve({0.0, dt}, {q0, q1}, {v0, v1});
  Eigen::VectorXd a_start, a_end;
  curve.Evaluate(1e-12, nullptr, nullptr, &a_start);
  curve.Evaluate(dt - 1e-12, nullptr, nullptr, &a_end);
  auto hinge_of = [&](const Eigen::VectorXd& a) {
    double squared = 0.0;
    for (int j = 0; j < 2; ++j) {
      const double over = std::max(0.0, std::abs(a[j]) - 1.9);
      squared += over * over;
    }
    return std::sqrt(squared) / 0.01;
  };
  // Scaled so that some ends are over the limit and some inside, on both sides.
  for (double scale : {0.5, 3.0, -3.0, 8.0}) {
    const std::vector<std::vector<double>> blocks = {State(scale * q0, scale * v0),
                                                     State(scale * q1, scale * v1)};
    const std::vector<double> r = Evaluate(factor, blocks);
    const double at_start = std::hypot(r[0], r[1]), at_end = std::hypot(r[2], r[3]);
    EXPECT_NEAR(at_start, hinge_of(scale * a_start), 1e-6 * (1.0 + at_start)) << scale;
    EXPECT_NEAR(at_end, hinge_of(scale * a_end), 1e-6 * (1.0 + at_end)) << scale;
    EXPECT_GE(r[0], r[1]) << scale;  // two limited joints: the largest, then the other
    EXPECT_GE(r[2], r[3]) << scale;
    ExpectJacobiansMatchNumeric(factor, blocks);
  }
  // Inside everywhere: zero residuals and Jacobians.
  const std::vector<std::vector<double>> calm = {State(0.1 * q0, 0.1 * v0),
                                                 State(0.1 * q1, 0.1 * v1)};
  EXPECT_EQ(Evaluate(factor, calm), std::vector<double>({0.0, 0.0, 0.0, 0.0}));
  ExpectJacobiansMatchNumeric(factor, calm);
  EXPECT_THROW(AccelerationLimitFactor(hinge, 0.0), std::invalid_argument);
}

// The peaks between support states: a joint whose two ends are inside its limits but whose
// cubic rises above (or dips below) them in between, against a dense scan of the trajectory.
TEST(PeakLimitFactorTest, PositionPeaksBetweenSupportStatesAgainstADenseScanAndJacobians) {
  LimitHinge hinge;
  hinge.lower = {-1.0, -1.0, -INFINITY};
  hinge.upper = {1.0, 1.0, INFINITY};
  hinge.margin = 0.05;
  hinge.sigma = 0.01;
  const double dt = 0.8;
  const PeakLimitFactor factor(hinge, dt, PeakOf::kPosition);
  ASSERT_EQ(factor.num_residuals(), 2);
  // Joint 1 leaves 0.9 rising and returns to 0.92 falling: a peak above 0.95 in between.
  // Joint 2 dips below −0.95 (or not, by the speed), joint 3 has no limits.
  for (const auto& [v1, v2] : std::vector<std::pair<double, double>>{
           {0.6, -0.9}, {0.2, -0.3}, {0.05, -0.05}, {1.5, 2.0}, {-1.2, -1.6}}) {
    const Eigen::Vector3d q0(0.9, -0.9, 3.0), q1(0.92, -0.85, -2.0);
    const Eigen::Vector3d dq0(v1, v2, 1.0), dq1(-v1, -v2, 4.0);
    const Trajectory curve({0.0, dt}, {q0, q1}, {dq0, dq1});
    // The excess a dense scan finds above max(hi − μ, ends), below min(lo + μ, ends).
    double expected[2] = {0.0, 0.0};
    Eigen::VectorXd q;
    for (int k = 1; k < 20000; ++k) {
      curve.Evaluate(dt * k / 20000.0, &q);
      for (int j = 0; j < 2; ++j) {
        const double hi = std::max({0.95, q0[j], q1[j]}), lo = std::min({-0.95, q0[j], q1[j]});
        const double over = q[j] > hi ? q[j] - hi : q[j] < lo ? q[j] - lo : 0.0;
        if (std::abs(over) > std::abs(expected[j])) expected[j] = over;
      }
    }
    const std::vector<std::vector<double>> blocks = {State(q0, dq0), State(q1, dq1)};
    const std::vector<double> r = Evaluate(factor, blocks);
    SCOPED_TRACE(::testing::Message() << "speeds " << v1 << ", " << v2);
    const double largest = std::max(std::abs(expected[0]), std::abs(expected[1]));
    const double rest = std::min(std::abs(expected[0]), std::abs(expected[1]));
    EXPECT_NEAR(r[0], largest / 0.01, 1e-6);
    EXPECT_NEAR(r[1], rest / 0.01, 1e-6);
    ExpectJacobiansMatchNumeric(factor, blocks, 1e-6);
  }
  // A peak that sits at an end is the support hinge's, not this factor's.
  const std::vector<std::vector<double>> at_end = {
      State(Eigen::Vector3d(0.99, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.0)),
      State(Eigen::Vector3d(0.5, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, 0.0))};
  EXPECT_EQ(Evaluate(factor, at_end), std::vector<double>({0.0, 0.0}));
  EXPECT_THROW(PeakLimitFactor(hinge, 0.0, PeakOf::kPosition), std::invalid_argument);
}

// Speeds between support states: θ̇ is quadratic on the interval, and its one extreme can lie
// above the limit while both ends are within it, against a dense scan.
TEST(PeakLimitFactorTest, SpeedPeaksBetweenSupportStatesAgainstADenseScanAndJacobians) {
  LimitHinge hinge;
  hinge.lower = {-1.0, -2.0, -1.5};
  hinge.upper = {1.0, 2.0, 1.5};
  hinge.margin = 0.03;
  hinge.sigma = 0.01;
  const double dt = 0.7;
  const PeakLimitFactor factor(hinge, dt, PeakOf::kSpeed);
  for (const auto& [rise, v_end] : std::vector<std::pair<double, double>>{
           {0.8, 0.9}, {0.5, 0.2}, {0.1, 0.1}, {1.2, -0.5}, {-0.9, -0.95}}) {
    // Joint 1 covers `rise` starting and ending at v_end: its mid-interval speed peaks above
    // the ends; joint 2 goes the other way, joint 3 barely moves.
    const Eigen::Vector3d q0(0.0, 0.0, 0.0), q1(rise, -1.5 * rise, 0.01);
    const Eigen::Vector3d dq0(v_end, -1.8 * v_end, 0.0), dq1(v_end, -1.8 * v_end, 0.02);
    const Trajectory curve({0.0, dt}, {q0, q1}, {dq0, dq1});
    double expected[3] = {0.0, 0.0, 0.0};
    Eigen::VectorXd q, v;
    for (int k = 1; k < 20000; ++k) {
      curve.Evaluate(dt * k / 20000.0, &q, &v);
      for (int j = 0; j < 3; ++j) {
        const double hi = std::max({hinge.upper[j] - 0.03, dq0[j], dq1[j]});
        const double lo = std::min({hinge.lower[j] + 0.03, dq0[j], dq1[j]});
        const double over = v[j] > hi ? v[j] - hi : v[j] < lo ? v[j] - lo : 0.0;
        if (std::abs(over) > std::abs(expected[j])) expected[j] = over;
      }
    }
    std::vector<double> sorted = {std::abs(expected[0]), std::abs(expected[1]),
                                  std::abs(expected[2])};
    std::sort(sorted.begin(), sorted.end());
    const std::vector<std::vector<double>> blocks = {State(q0, dq0), State(q1, dq1)};
    const std::vector<double> r = Evaluate(factor, blocks);
    SCOPED_TRACE(::testing::Message() << "rise " << rise << ", end speed " << v_end);
    EXPECT_NEAR(r[0], sorted[2] / 0.01, 1e-6);
    EXPECT_NEAR(r[1], std::hypot(sorted[0], sorted[1]) / 0.01, 1e-6);
    ExpectJacobiansMatchNumeric(factor, blocks, 1e-6);
  }
  EXPECT_GT(Evaluate(factor, {State(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.9, 0, 0)),
                              State(Eigen::Vector3d(0.8, 0, 0), Eigen::Vector3d(0.9, 0, 0))})[0],
            0.0);  // 0.8 rad in 0.7 s from 0.9 rad/s at both ends peaks at 1.41 rad/s
}

// Obstacle hinge: a sphere placed beside the forearm capsule at a chosen clearance.

}  // namespace
}  // namespace manipopt::test
