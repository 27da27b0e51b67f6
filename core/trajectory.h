// A continuous-time trajectory: support states [θᵢ; θ̇ᵢ] at increasing times, queried at any
// time by the GP (cubic Hermite) interpolation in O(1) on a uniform grid.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace manipopt {

class Trajectory {
 public:
  Trajectory() = default;
  /// \param[in] times strictly increasing support times.
  /// \param[in] positions, velocities one n-vector per support time.
  /// Throws manipopt::Error on inconsistent sizes or non-increasing times.
  Trajectory(std::vector<double> times, std::vector<Eigen::VectorXd> positions,
             std::vector<Eigen::VectorXd> velocities);

  int num_joints() const { return positions_.empty() ? 0 : static_cast<int>(positions_[0].size()); }
  int num_support_states() const { return static_cast<int>(times_.size()); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<Eigen::VectorXd>& positions() const { return positions_; }
  const std::vector<Eigen::VectorXd>& velocities() const { return velocities_; }
  /// 0 for an empty (default-constructed) trajectory.
  double start_time() const { return times_.empty() ? 0.0 : times_.front(); }
  double end_time() const { return times_.empty() ? 0.0 : times_.back(); }

  /// \brief θ, θ̇, θ̈ at time t (clamped to [start, end]); any output may be null. Throws
  /// manipopt::Error on an empty trajectory or a non-finite t.
  void Evaluate(double t, Eigen::VectorXd* position, Eigen::VectorXd* velocity = nullptr,
                Eigen::VectorXd* acceleration = nullptr) const;

  /// \brief The rest of the trajectory from time t, shifted to start at 0: the state at t, then
  /// every later support state. The same curve (Hermite interpolation of a cubic on a part of
  /// its interval is the cubic itself); a support state within 1e-9 s after t is merged into
  /// the state at t. Throws manipopt::Error unless start_time() ≤ t < end_time().
  Trajectory From(double t) const;
  /// \brief start, start + dt, …, and always the end time. Throws manipopt::Error unless
  /// dt > 0 gives at most 1e7 samples.
  std::vector<double> SampleTimes(double dt) const;

  /// \brief Σᵢ ½ eᵢᵀ Q(Δᵢ)⁻¹ eᵢ, eᵢ = Φ(Δᵢ)xᵢ − xᵢ₊₁: the GP prior cost (the paper's Fig. 3d).
  /// Throws manipopt::Error unless qc is n×n.
  double SmoothnessCost(const Eigen::MatrixXd& qc) const;

 private:
  int IntervalAt(double t) const;

  std::vector<double> times_;
  std::vector<Eigen::VectorXd> positions_;
  std::vector<Eigen::VectorXd> velocities_;
  bool uniform_ = false;
};

}  // namespace manipopt
