// EndEffectorPositionFactor: the tip at a goal position, r = (p_e(θ) − p_goal)/σ,
// ∂r/∂θ = J_v/σ, on a support state (usually the last). EndEffectorPoseFactor: the tip at a
// goal pose, position and rotation whitened separately. TipPathFactor: either, at each point of
// a tip path.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <manipopt/factors/kinematic_point_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/point_factor.h>
#include <manipopt/kinematics/inverse_kinematics.h>  // FreeAxis

namespace manipopt {

class EndEffectorPositionFactor : public KinematicPointFactor<> {
 public:
  EndEffectorPositionFactor(std::shared_ptr<KinematicsCache> cache, int slot,
                            const EvaluationPoint& point, const Eigen::Vector3d& goal,
                            double sigma);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  Eigen::Vector3d goal_;
  double inverse_sigma_;
};

/// \brief The rotation error φ = log(R_goalᵀ R) ∈ ℝ³ (angle · axis, angle in [0, π], in the goal
/// frame), and if `d_body` is not null the inverse right Jacobian J_r⁻¹(φ): dφ = J_r⁻¹(φ) δ for a
/// right perturbation R·exp([δ]×). Finite at φ = 0 and at |φ| = π (docs/method.md §7,
/// "End-effector pose").
Eigen::Vector3d RotationError(const Eigen::Matrix3d& rotation, const Eigen::Matrix3d& goal,
                              Eigen::Matrix3d* d_body = nullptr);

/// \brief The tip at a goal pose (base frame). Six residuals: (p − p_goal)/σ_p and, for the
/// whole rotation, φ/σ_r with φ = log(R_goalᵀ R); with a free axis a (the tool's x, y or z),
/// (R a − R_goal a)/σ_r, the chord between the tool's axis and the goal's (|·| = 2 sin(angle/2),
/// the angle for small errors), smooth everywhere and blind to rotations about a. Analytic
/// Jacobians: J_v/σ_p; J_r⁻¹(φ) Rᵀ J_ω/σ_r, or −[R a]× J_ω/σ_r.
class EndEffectorPoseFactor : public KinematicPointFactor<> {
 public:
  EndEffectorPoseFactor(std::shared_ptr<KinematicsCache> cache, int slot,
                        const EvaluationPoint& point, const Eigen::Vector3d& position,
                        const Eigen::Quaterniond& orientation, FreeAxis free_axis,
                        double position_sigma, double orientation_sigma);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  Eigen::Vector3d goal_position_;
  Eigen::Matrix3d goal_rotation_;
  FreeAxis free_axis_;
  double inverse_position_sigma_, inverse_orientation_sigma_;
};

/// \brief The tip along a path: one target per point (all with an orientation or all without),
/// the residual of EndEffectorPositionFactor or EndEffectorPoseFactor at each. One factor holds
/// the support state or the interpolated points of one interval (factors/point_factor.h).
class TipPathFactor : public KinematicPointFactor<> {
 public:
  TipPathFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                std::vector<EvaluationPoint> points, const std::vector<TipTarget>& targets,
                double position_sigma, double orientation_sigma);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Matrix3d> rotations_;
  std::vector<FreeAxis> free_axes_;
  bool oriented_ = false;
  double inverse_position_sigma_, inverse_orientation_sigma_;
};

/// \brief The residual the end-effector factors share, at the kinematics `data`: 3 position rows
/// (p − p_goal)/σ_p and, with a `goal_rotation`, 3 rotation rows as EndEffectorPoseFactor's;
/// d_position (row-major, rows × n) is written when not null. False for a non-finite rotation.
bool TipResidual(const KinematicsData& data, const Eigen::Vector3d& goal_position,
                 const Eigen::Matrix3d* goal_rotation, FreeAxis free_axis,
                 double inverse_position_sigma, double inverse_orientation_sigma, int n,
                 double* residuals, double* d_position);

}  // namespace manipopt
