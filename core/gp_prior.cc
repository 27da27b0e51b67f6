// GP prior matrices and Hermite interpolation weights.
#include <manipopt/core/gp_prior.h>

#include <cmath>

#include <Eigen/Cholesky>

namespace manipopt {
namespace {

// a ⊗ b for a 2×2 per-joint matrix and an n×n joint matrix.
Eigen::MatrixXd Kron(const Eigen::Matrix2d& a, const Eigen::MatrixXd& b) {
  const Eigen::Index n = b.rows();
  Eigen::MatrixXd out(2 * n, 2 * n);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) out.block(r * n, c * n, n, n) = a(r, c) * b;
  }
  return out;
}

Eigen::MatrixXd SpdInverse(const Eigen::MatrixXd& a) {
  return a.llt().solve(Eigen::MatrixXd::Identity(a.rows(), a.cols()));
}

}  // namespace

Eigen::MatrixXd GpTransition(double dt, int num_joints) {
  Eigen::Matrix2d phi;
  phi << 1.0, dt, 0.0, 1.0;
  return Kron(phi, Eigen::MatrixXd::Identity(num_joints, num_joints));
}

Eigen::MatrixXd GpCovariance(double dt, const Eigen::MatrixXd& qc) {
  Eigen::Matrix2d q;
  q << dt * dt * dt / 3.0, dt * dt / 2.0, dt * dt / 2.0, dt;
  return Kron(q, qc);
}

Eigen::MatrixXd GpInverseCovariance(double dt, const Eigen::MatrixXd& qc) {
  Eigen::Matrix2d q_inverse;
  q_inverse << 12.0 / (dt * dt * dt), -6.0 / (dt * dt), -6.0 / (dt * dt), 4.0 / dt;
  return Kron(q_inverse, SpdInverse(qc));
}

Eigen::MatrixXd GpWhitening(double dt, const Eigen::MatrixXd& qc) {
  // Per joint: w = [2√3·Δ^{-3/2}  −√3·Δ^{-1/2}; 0  Δ^{-1/2}], wᵀw = Q₁(Δ)⁻¹. For Qc, an M with
  // MᵀM = Qc⁻¹: M = Lᵀ from the Cholesky factor L of Qc⁻¹. Then (w ⊗ M)ᵀ(w ⊗ M) = Q⁻¹.
  Eigen::Matrix2d w;
  w << 2.0 * std::sqrt(3.0) * std::pow(dt, -1.5), -std::sqrt(3.0) / std::sqrt(dt), 0.0,
      1.0 / std::sqrt(dt);
  const Eigen::MatrixXd m = SpdInverse(qc).llt().matrixU();
  return Kron(w, m);
}

HermiteWeights ComputeHermiteWeights(double tau, double dt) {
  const double s = tau / dt, s2 = s * s, s3 = s2 * s;
  HermiteWeights h;
  h.lambda << 1 - 3 * s2 + 2 * s3, dt * (s - 2 * s2 + s3), 6 * (s2 - s) / dt, 1 - 4 * s + 3 * s2;
  h.psi << 3 * s2 - 2 * s3, dt * (s3 - s2), 6 * (s - s2) / dt, 3 * s2 - 2 * s;
  h.lambda_acceleration << (12 * s - 6) / (dt * dt), (6 * s - 4) / dt;
  h.psi_acceleration << (6 - 12 * s) / (dt * dt), (6 * s - 2) / dt;
  return h;
}

void GpInterpolationMatrices(double tau, double dt, const Eigen::MatrixXd& qc,
                             Eigen::MatrixXd* lambda, Eigen::MatrixXd* psi) {
  const int n = static_cast<int>(qc.rows());
  const Eigen::MatrixXd phi_rest_t = GpTransition(dt - tau, n).transpose();
  *psi = GpCovariance(tau, qc) * phi_rest_t * GpInverseCovariance(dt, qc);
  *lambda = GpTransition(tau, n) - *psi * GpTransition(dt, n);
}

}  // namespace manipopt
