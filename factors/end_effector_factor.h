// EndEffectorPositionFactor: the tip at a goal position, r = (p_e(θ) − p_goal)/σ,
// ∂r/∂θ = J_v/σ, on a support state (usually the last).
#pragma once

#include <memory>

#include <Eigen/Core>

#include <manipopt/factors/kinematic_point_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/point_factor.h>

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

}  // namespace manipopt
