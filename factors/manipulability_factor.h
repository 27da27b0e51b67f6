// ManipulabilityFactor: the paper's log-manipulability likelihood at a support or interpolated
// state, r = log((m_max + c)/(m + c))/√Σ_S, ∂r/∂θ = −∇m/((m + c)√Σ_S).
#pragma once

#include <memory>
#include <vector>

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

class ManipulabilityFactor : public PointFactor {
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
  std::shared_ptr<KinematicsCache> cache_;
  std::vector<int> slots_;
  ManipulabilityCost cost_;
  double inverse_sqrt_covariance_;
  // Each point's m and ∇m at the θ they were computed for. LM evaluates the residuals at a
  // trial point and, if it accepts it, the Jacobians at the same point: the gradient costs
  // little once the index's elimination is done, so both are kept from the first evaluation and
  // the second one skips the elimination (Fig. 3's solve −4 %). Sized once.
  struct Memo {
    JointVector theta;
    bool valid = false;
    double m = 0.0;
    JointVector gradient;
  };
  mutable std::vector<Memo> memos_;
};

}  // namespace manipopt
