// A compact primal active-set solver for small dense QPs with equality and bound constraints,
//   min ½xᵀHx + gᵀx   s.t.   Ax = b,   l ≤ x ≤ u,
// H symmetric positive definite (Nocedal & Wright, Numerical Optimization, Alg. 16.3), for the
// Zhang et al. baseline. No QP solver is packaged for C++ on this platform.
#pragma once

#include <Eigen/Core>

namespace manipopt {

struct QpResult {
  bool solved = false;  ///< converged to a KKT point
  Eigen::VectorXd x;
  int iterations = 0;
};

/// \brief Solves the QP from a feasible starting point x0 (Ax0 = b, l ≤ x0 ≤ u, checked to
/// 1e-9; otherwise solved = false). At most max_iterations working-set changes.
QpResult SolveBoundedQp(const Eigen::MatrixXd& H, const Eigen::VectorXd& g,
                        const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                        const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& x0, int max_iterations = 200);

}  // namespace manipopt
