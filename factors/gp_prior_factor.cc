// GpPriorFactor: precomputed whitening, then two matrix-vector products per evaluation.
#include <manipopt/factors/gp_prior_factor.h>

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>

#include <manipopt/core/gp_prior.h>

namespace manipopt {

GpPriorFactor::GpPriorFactor(double dt, const Eigen::MatrixXd& qc) {
  const int n = static_cast<int>(qc.rows());
  if (!(dt > 0.0) || !std::isfinite(dt) || n == 0 || qc.cols() != n || !qc.allFinite() ||
      !qc.isApprox(qc.transpose()) || Eigen::LLT<Eigen::MatrixXd>(qc).info() != Eigen::Success) {
    throw std::invalid_argument("GpPriorFactor: dt > 0 and a symmetric positive definite Qc");
  }
  const Eigen::MatrixXd w = GpWhitening(dt, qc);
  w_phi_ = w * GpTransition(dt, n);
  minus_w_ = -w;
  set_num_residuals(2 * n);
  mutable_parameter_block_sizes()->push_back(2 * n);
  mutable_parameter_block_sizes()->push_back(2 * n);
}

bool GpPriorFactor::Evaluate(double const* const* parameters, double* residuals,
                             double** jacobians) const {
  const Eigen::Index size = w_phi_.rows();
  const Eigen::Map<const Eigen::VectorXd> x0(parameters[0], size), x1(parameters[1], size);
  Eigen::Map<Eigen::VectorXd> r(residuals, size);
  r.noalias() = w_phi_ * x0;
  r.noalias() += minus_w_ * x1;
  if (jacobians) {
    if (jacobians[0]) Eigen::Map<RowMajor>(jacobians[0], size, size) = w_phi_;
    if (jacobians[1]) Eigen::Map<RowMajor>(jacobians[1], size, size) = minus_w_;
  }
  return true;
}

}  // namespace manipopt
