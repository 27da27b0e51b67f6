// Primal active-set method with a working set of bounds; the equalities are always active.
#include <manipopt/solver/baselines/active_set_qp.h>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/QR>

namespace manipopt {

QpResult SolveBoundedQp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                        const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& x0, int max_iterations) {
  const int n = static_cast<int>(x0.size());
  const int m = static_cast<int>(A.rows());
  constexpr double kTolerance = 1e-9;
  QpResult result;
  result.x = x0;
  Eigen::VectorXd& x = result.x;
  if ((A * x - b).lpNorm<Eigen::Infinity>() > kTolerance ||
      ((x - lower).array() < -kTolerance).any() || ((upper - x).array() < -kTolerance).any()) {
    return result;  // not a feasible start
  }
  // state[i]: 0 free, -1 held at its lower bound, +1 held at its upper bound.
  std::vector<int> state(n, 0);
  for (; result.iterations < max_iterations; ++result.iterations) {
    std::vector<int> free;
    for (int i = 0; i < n; ++i) {
      if (state[i] == 0) free.push_back(i);
    }
    const int f = static_cast<int>(free.size());
    // The step p on the free variables: min ½pᵀHp + (Hx + g)ᵀp with A p = 0, p held = 0.
    const Eigen::VectorXd gradient = H * x + g;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(f + m, f + m);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(f + m);
    for (int r = 0; r < f; ++r) {
      for (int c = 0; c < f; ++c) kkt(r, c) = H(free[r], free[c]);
      for (int e = 0; e < m; ++e) kkt(r, f + e) = kkt(f + e, r) = A(e, free[r]);
      rhs[r] = -gradient[free[r]];
    }
    Eigen::VectorXd p = Eigen::VectorXd::Zero(n);
    if (f > 0) {
      const Eigen::VectorXd solution = kkt.completeOrthogonalDecomposition().solve(rhs);
      for (int r = 0; r < f; ++r) p[free[r]] = solution[r];
    }

    if (p.lpNorm<Eigen::Infinity>() < kTolerance) {
      // Stationary on the working set: the multipliers of the held bounds decide.
      // Equality multipliers from the free rows: (Hx + g)_F = A_Fᵀλ (least squares).
      Eigen::MatrixXd a_free(m, f);
      Eigen::VectorXd g_free(f);
      for (int r = 0; r < f; ++r) {
        a_free.col(r) = A.col(free[r]);
        g_free[r] = gradient[free[r]];
      }
      const Eigen::VectorXd lambda =
          m > 0 && f > 0
              ? Eigen::VectorXd(a_free.transpose().completeOrthogonalDecomposition().solve(g_free))
              : Eigen::VectorXd::Zero(m);
      const Eigen::VectorXd reduced = gradient - A.transpose() * lambda;
      int release = -1;
      double worst = -kTolerance;
      for (int i = 0; i < n; ++i) {
        // At a lower bound the multiplier is +reduced_i, at an upper bound −reduced_i.
        const double multiplier = state[i] == -1 ? reduced[i] : state[i] == 1 ? -reduced[i] : 0.0;
        if (multiplier < worst) {
          worst = multiplier;
          release = i;
        }
      }
      if (release < 0) {
        result.solved = true;
        return result;
      }
      state[release] = 0;
      continue;
    }
    // The longest step along p that keeps every free variable within its bounds.
    double step = 1.0;
    int blocking = -1;
    for (int i : free) {
      if (p[i] < -kTolerance) {
        const double limit = (lower[i] - x[i]) / p[i];
        if (limit < step) step = limit, blocking = i;
      } else if (p[i] > kTolerance) {
        const double limit = (upper[i] - x[i]) / p[i];
        if (limit < step) step = limit, blocking = i;
      }
    }
    x += std::max(step, 0.0) * p;
    if (blocking >= 0) {
      state[blocking] = p[blocking] < 0 ? -1 : 1;
      x[blocking] = state[blocking] < 0 ? lower[blocking] : upper[blocking];
    }
  }
  return result;
}

}  // namespace manipopt
