// The constant-velocity Gaussian-process prior (white noise on acceleration) between support
// states x = [θ; θ̇] of a trajectory, and the interpolation it induces (docs/method.md §1–2).
//
// All state-space matrices are (2n)×(2n) with the position block first; they factor as a
// 2×2 per-joint matrix ⊗ an n×n matrix of Qc, which is how they are built.
#pragma once

#include <Eigen/Core>

namespace manipopt {

/// Φ(Δ) = [I ΔI; 0 I].
Eigen::MatrixXd GpTransition(double dt, int num_joints);
/// Q(Δ) = [Δ³/3·Qc  Δ²/2·Qc; Δ²/2·Qc  Δ·Qc].
Eigen::MatrixXd GpCovariance(double dt, const Eigen::MatrixXd& qc);
/// Q(Δ)⁻¹ = [12/Δ³·Qc⁻¹  −6/Δ²·Qc⁻¹; −6/Δ²·Qc⁻¹  4/Δ·Qc⁻¹].
Eigen::MatrixXd GpInverseCovariance(double dt, const Eigen::MatrixXd& qc);
/// An upper-triangular W with WᵀW = Q(Δ)⁻¹, so that the GP prior residual is W(Φxᵢ − xᵢ₊₁).
/// Qc must be symmetric positive definite.
Eigen::MatrixXd GpWhitening(double dt, const Eigen::MatrixXd& qc);

/// \brief Interpolation weights at τ ∈ [0, Δ] between two support states: per joint,
/// [θ(τ); θ̇(τ)] = Λ·[θᵢ; θ̇ᵢ] + Ψ·[θᵢ₊₁; θ̇ᵢ₊₁] with 2×2 Λ and Ψ (Qc cancels: the result is the
/// cubic Hermite spline), and the weights for θ̈(τ).
struct HermiteWeights {
  Eigen::Matrix2d lambda;  ///< rows: θ, θ̇; columns: θᵢ, θ̇ᵢ
  Eigen::Matrix2d psi;     ///< rows: θ, θ̇; columns: θᵢ₊₁, θ̇ᵢ₊₁
  Eigen::Vector2d lambda_acceleration;  ///< θ̈(τ) = this·[θᵢ; θ̇ᵢ] + psi_acceleration·[θᵢ₊₁; θ̇ᵢ₊₁]
  Eigen::Vector2d psi_acceleration;
};
HermiteWeights ComputeHermiteWeights(double tau, double dt);

/// \brief Λ(τ) = Φ(τ) − Q(τ)Φ(Δ−τ)ᵀQ(Δ)⁻¹Φ(Δ) and Ψ(τ) = Q(τ)Φ(Δ−τ)ᵀQ(Δ)⁻¹ from their
/// definitions ((2n)×(2n)); the tests check them against the closed form above.
void GpInterpolationMatrices(double tau, double dt, const Eigen::MatrixXd& qc,
                             Eigen::MatrixXd* lambda, Eigen::MatrixXd* psi);

}  // namespace manipopt
