// GP prior matrices and interpolation: docs/method.md check values and the identities they obey.
#include <manipopt/core/gp_prior.h>

#include <cmath>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/core/trajectory.h>

namespace manipopt {
namespace {

Eigen::VectorXd Vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(GpPriorTest, GpmpCheckValues) {
  // GPMP2's own test: Δ = 0.1, θ₁ = (2,−5,7), θ̇₁ = (−1,2,−9), θ₂ = (−8,4,−8), θ̇₂ = (3,−4,7).
  const double dt = 0.1;
  Eigen::VectorXd x1(6), x2(6);
  x1 << 2, -5, 7, -1, 2, -9;
  x2 << -8, 4, -8, 3, -4, 7;
  const Eigen::VectorXd e = GpTransition(dt, 3) * x1 - x2;
  EXPECT_LT((e - Vec({9.9, -8.8, 14.1, -4, 6, -16})).norm(), 1e-12);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(3, 3);
  EXPECT_NEAR(0.5 * e.dot(GpInverseCovariance(dt, identity) * e), 2.44252e6, 1e1);
  EXPECT_NEAR(0.5 * e.dot(GpInverseCovariance(dt, 0.01 * identity) * e), 2.44252e8, 1e3);
  // The whitened residual gives the same cost.
  EXPECT_NEAR(0.5 * (GpWhitening(dt, identity) * e).squaredNorm(), 2.44252e6, 1e1);
}

TEST(GpPriorTest, InverseAndWhiteningAreConsistentForFullQc) {
  Eigen::MatrixXd qc(3, 3);
  qc << 2.0, 0.3, -0.1, 0.3, 1.5, 0.2, -0.1, 0.2, 0.8;
  for (double dt : {0.01, 0.5, 3.0}) {
    const Eigen::MatrixXd q = GpCovariance(dt, qc);
    const Eigen::MatrixXd q_inverse = GpInverseCovariance(dt, qc);
    EXPECT_LT((q * q_inverse - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-9);
    const Eigen::MatrixXd w = GpWhitening(dt, qc);
    EXPECT_LT((w.transpose() * w - q_inverse).norm(), 1e-9 * q_inverse.norm());
  }
}

TEST(GpPriorTest, InterpolationCheckValues) {
  const HermiteWeights w = ComputeHermiteWeights(0.03, 0.1);
  Eigen::Matrix2d lambda, psi;
  lambda << 0.784, 0.0147, -12.6, 0.07;
  psi << 0.216, -0.0063, 12.6, -0.33;
  EXPECT_LT((w.lambda - lambda).norm(), 1e-12);
  EXPECT_LT((w.psi - psi).norm(), 1e-12);
}

TEST(GpPriorTest, ClosedFormEqualsDefinitionAndQcCancels) {
  Eigen::MatrixXd qc(2, 2);
  qc << 3.0, 0.5, 0.5, 0.7;
  for (double s : {0.1, 0.37, 0.8}) {
    const double dt = 0.4, tau = s * dt;
    Eigen::MatrixXd lambda, psi;
    GpInterpolationMatrices(tau, dt, qc, &lambda, &psi);
    const HermiteWeights w = ComputeHermiteWeights(tau, dt);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
    Eigen::MatrixXd lambda_closed(4, 4), psi_closed(4, 4);
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) {
        lambda_closed.block(2 * r, 2 * c, 2, 2) = w.lambda(r, c) * identity;
        psi_closed.block(2 * r, 2 * c, 2, 2) = w.psi(r, c) * identity;
      }
    }
    EXPECT_LT((lambda - lambda_closed).norm(), 1e-9) << "s = " << s;
    EXPECT_LT((psi - psi_closed).norm(), 1e-9) << "s = " << s;
  }
}

TEST(TrajectoryTest, InterpolatesSupportStatesAndDerivatives) {
  // A cubic in time is reproduced exactly by the Hermite interpolation of its own samples.
  auto cubic = [](double t) { return 1.0 + 0.5 * t - 0.3 * t * t + 0.07 * t * t * t; };
  auto cubic_dot = [](double t) { return 0.5 - 0.6 * t + 0.21 * t * t; };
  auto cubic_ddot = [](double t) { return -0.6 + 0.42 * t; };
  std::vector<double> times;
  std::vector<Eigen::VectorXd> q, v;
  for (int i = 0; i <= 4; ++i) {
    const double t = 2.5 * i;
    times.push_back(t);
    q.push_back(Eigen::VectorXd::Constant(2, cubic(t)));
    v.push_back(Eigen::VectorXd::Constant(2, cubic_dot(t)));
  }
  const Trajectory trajectory(times, q, v);
  Eigen::VectorXd p, pd, pdd;
  for (double t : {0.0, 1.3, 2.5, 6.1, 9.99, 10.0}) {
    trajectory.Evaluate(t, &p, &pd, &pdd);
    EXPECT_NEAR(p[0], cubic(t), 1e-12) << t;
    EXPECT_NEAR(pd[1], cubic_dot(t), 1e-12) << t;
    EXPECT_NEAR(pdd[0], cubic_ddot(t), 1e-12) << t;
  }
}

TEST(TrajectoryTest, SampleTimesCoverTheEnd) {
  const Trajectory trajectory({0.0, 1.0, 2.05}, {Vec({0}), Vec({1}), Vec({2})},
                              {Vec({0}), Vec({0}), Vec({0})});
  const std::vector<double> t = trajectory.SampleTimes(0.5);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_DOUBLE_EQ(t[4], 2.0);
  EXPECT_DOUBLE_EQ(t.back(), 2.05);
  EXPECT_EQ(trajectory.SampleTimes(0.5).front(), 0.0);
  const Trajectory exact({0.0, 1.0}, {Vec({0}), Vec({1})}, {Vec({0}), Vec({0})});
  EXPECT_EQ(exact.SampleTimes(0.1).size(), 11u);
}

TEST(TrajectoryTest, SmoothnessCostIsZeroForConstantVelocity) {
  const Trajectory line({0.0, 1.0, 2.0}, {Vec({0}), Vec({0.5}), Vec({1.0})},
                        {Vec({0.5}), Vec({0.5}), Vec({0.5})});
  EXPECT_NEAR(line.SmoothnessCost(Eigen::MatrixXd::Identity(1, 1)), 0.0, 1e-15);
  const Trajectory bent({0.0, 1.0, 2.0}, {Vec({0}), Vec({1.0}), Vec({1.0})},
                        {Vec({0.5}), Vec({0.5}), Vec({0.5})});
  EXPECT_GT(bent.SmoothnessCost(Eigen::MatrixXd::Identity(1, 1)), 1.0);
}

TEST(TrajectoryTest, FromIsTheSameCurveShiftedToZero) {
  // Random support states: the rest from t is the same curve at t + s, on a partial interval
  // as on whole ones, and a support state just after t is merged into the state at t.
  std::vector<double> times{0.0, 1.0, 2.5, 4.0};
  std::vector<Eigen::VectorXd> q{Vec({0.1, -1}), Vec({0.7, 0.2}), Vec({-0.4, 0.9}), Vec({1, 0})};
  std::vector<Eigen::VectorXd> v{Vec({0, 0.3}), Vec({1.2, -0.5}), Vec({0.4, 0.8}), Vec({0, 0})};
  const Trajectory trajectory(times, q, v);
  for (double from : {0.0, 0.4, 1.0, 2.5 - 1e-10, 3.9}) {
    const Trajectory rest = trajectory.From(from);
    EXPECT_EQ(rest.start_time(), 0.0);
    EXPECT_NEAR(rest.end_time(), 4.0 - from, 1e-15) << from;
    const bool merged = from == 2.5 - 1e-10;  // the knot at 2.5 is gone: O(1e-10) apart
    const double tolerance = merged ? 1e-8 : 1e-12;
    Eigen::VectorXd a, ad, add, b, bd, bdd;
    for (double s = 0.0; s <= rest.end_time(); s += 0.05) {
      trajectory.Evaluate(from + s, &a, &ad, &add);
      rest.Evaluate(s, &b, &bd, &bdd);
      ASSERT_LT((a - b).lpNorm<Eigen::Infinity>(), tolerance) << from << " " << s;
      ASSERT_LT((ad - bd).lpNorm<Eigen::Infinity>(), tolerance) << from << " " << s;
      if (!merged) {
        ASSERT_LT((add - bdd).lpNorm<Eigen::Infinity>(), 1e-10) << from << " " << s;
      }
    }
  }
  EXPECT_EQ(trajectory.From(2.5 - 1e-10).num_support_states(), 2);  // 2.5 merged
  EXPECT_THROW(trajectory.From(4.0), Error);
  EXPECT_THROW(trajectory.From(-0.1), Error);
  EXPECT_THROW(trajectory.From(std::nan("")), Error);
  EXPECT_THROW(Trajectory().From(0.0), Error);
}

}  // namespace
}  // namespace manipopt
