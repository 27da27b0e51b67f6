// ManipulabilityFactor: the paper's log-manipulability likelihood at a support or interpolated
// state, r = log((m_max + c)/(m + c))/√Σ_S, ∂r/∂θ = −∇m/((m + c)√Σ_S).
#pragma once

#include <memory>
#include <vector>

#include <manipopt/factors/kinematic_point_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/point_factor.h>
#include <manipopt/kinematics/manipulability.h>

namespace manipopt {

struct ManipulabilityCost {
  ManipulabilityRows rows = ManipulabilityRows::kAll;
  double m_max = 1.0;        ///< manipulability at which the cost vanishes
  double c = 1e-3;           ///< > 0: caps the log's growth as m → 0
  double covariance = 1e-4;  ///< Σ_S > 0: smaller weights manipulability more
};

// Each point's m and ∇m at the θ they were computed for: the gradient costs little once the
// index's elimination is done, so both are kept from the residual evaluation and the Jacobian
// evaluation at the same θ skips the elimination (Fig. 3's solve −4 %).
struct ManipulabilityMemo {
  double m = 0.0;
  JointVector gradient;
};

class ManipulabilityFactor : public KinematicPointFactor<ManipulabilityMemo> {
 public:
  /// \param[in] slot this point's slot in cache (KinematicsCache::AddSlot).
  ManipulabilityFactor(std::shared_ptr<KinematicsCache> cache, int slot,
                       const EvaluationPoint& point, const ManipulabilityCost& cost);
  /// Several interpolated points of one interval, with one cache slot each.
  ManipulabilityFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                       std::vector<EvaluationPoint> points, const ManipulabilityCost& cost);

  /// h = log((m_max + c)/(m + c)) for an index value m.
  static double LogCost(double m, const ManipulabilityCost& cost);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  ManipulabilityCost cost_;
  double inverse_sqrt_covariance_;
};

}  // namespace manipopt
