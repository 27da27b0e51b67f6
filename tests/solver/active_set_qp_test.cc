// The active-set QP solver against exhaustive enumeration of active sets on random small QPs,
// and its refusal of an infeasible start.
#include <manipopt/solver/baselines/active_set_qp.h>

#include <cmath>
#include <random>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <manipopt/core/random.h>

namespace manipopt {
namespace {

// The best feasible KKT point over every assignment of free / at-lower / at-upper (3ⁿ of them).
double BruteForceMinimum(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                         const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                         const Eigen::VectorXd& l, const Eigen::VectorXd& u) {
  const int n = static_cast<int>(g.size()), m = static_cast<int>(A.rows());
  int combinations = 1;
  for (int i = 0; i < n; ++i) combinations *= 3;
  double best = INFINITY;
  for (int code = 0; code < combinations; ++code) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> free;
    for (int i = 0, c = code; i < n; ++i, c /= 3) {
      if (c % 3 == 0)
        free.push_back(i);
      else
        x[i] = c % 3 == 1 ? l[i] : u[i];
    }
    const int f = static_cast<int>(free.size());
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(f + m, f + m);
    Eigen::VectorXd rhs(f + m);
    const Eigen::VectorXd fixed_gradient = H * x + g;
    const Eigen::VectorXd fixed_residual = b - A * x;
    for (int r = 0; r < f; ++r) {
      for (int c = 0; c < f; ++c) kkt(r, c) = H(free[r], free[c]);
      for (int e = 0; e < m; ++e) kkt(r, f + e) = kkt(f + e, r) = A(e, free[r]);
      rhs[r] = -fixed_gradient[free[r]];
    }
    rhs.tail(m) = fixed_residual;
    if (f + m > 0) {
      const Eigen::VectorXd s = kkt.colPivHouseholderQr().solve(rhs);
      for (int r = 0; r < f; ++r) x[free[r]] = s[r];
    }
    if ((A * x - b).norm() > 1e-8) continue;
    if (((x - l).array() < -1e-9).any() || ((u - x).array() < -1e-9).any()) continue;
    best = std::min(best, 0.5 * x.dot(H * x) + g.dot(x));
  }
  return best;
}

TEST(ActiveSetQpTest, MatchesExhaustiveEnumerationOnRandomProblems) {
  std::mt19937 rng(21);
  UniformReal u(-1.0, 1.0);
  int active_at_optimum = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 4, m = trial % 3 == 0 ? 0 : 1 + trial % 2;
    Eigen::MatrixXd M(n, n), A(m, n);
    Eigen::VectorXd g(n), lower(n), upper(n), x0(n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) M(i, j) = u(rng);
      for (int e = 0; e < m; ++e) A(e, i) = u(rng);
      g[i] = 3 * u(rng);
      lower[i] = -0.5 - std::abs(u(rng));
      upper[i] = 0.5 + std::abs(u(rng));
      x0[i] = 0.4 * u(rng);
    }
    const Eigen::MatrixXd H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd b = A * x0;
    const QpResult qp = SolveBoundedQp(H, g, A, b, lower, upper, x0);
    ASSERT_TRUE(qp.solved) << "trial " << trial;
    EXPECT_LT((A * qp.x - b).norm(), 1e-8);
    EXPECT_TRUE(((qp.x - lower).array() >= -1e-9).all() && ((upper - qp.x).array() >= -1e-9).all());
    const double objective = 0.5 * qp.x.dot(H * qp.x) + g.dot(qp.x);
    EXPECT_NEAR(objective, BruteForceMinimum(H, g, A, b, lower, upper), 1e-8) << "trial " << trial;
    active_at_optimum += ((qp.x - lower).array().abs() < 1e-9).count() +
                         ((upper - qp.x).array().abs() < 1e-9).count();
  }
  EXPECT_GT(active_at_optimum, 100);  // the bounds mattered
}

TEST(ActiveSetQpTest, RefusesAnInfeasibleStart) {
  const Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::VectorXd g = Eigen::VectorXd::Zero(2);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Ones(1, 2);
  const Eigen::VectorXd b = Eigen::VectorXd::Constant(1, 1.0);
  const Eigen::VectorXd lower = -Eigen::VectorXd::Ones(2), upper = Eigen::VectorXd::Ones(2);
  EXPECT_FALSE(
      SolveBoundedQp(H, g, A, b, lower, upper, Eigen::VectorXd::Zero(2)).solved);  // Ax ≠ b
  EXPECT_FALSE(SolveBoundedQp(H, g, A, b, lower, upper, Eigen::Vector2d(2.0, -1.0))
                   .solved);  // out of bounds
  const QpResult ok = SolveBoundedQp(H, g, A, b, lower, upper, Eigen::Vector2d(1.0, 0.0));
  ASSERT_TRUE(ok.solved);
  EXPECT_NEAR(ok.x[0], 0.5, 1e-12);  // the projection of 0 onto x₁ + x₂ = 1
  EXPECT_NEAR(ok.x[1], 0.5, 1e-12);
}

}  // namespace
}  // namespace manipopt
