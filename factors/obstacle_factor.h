// ObstacleFactor: the paper's obstacle hinge (docs/method.md §6) at a support state or at the
// interpolated states of one interval. One hinge per robot body and point on its
// kObstaclesPerBody nearest obstacles within ε: r_b = (Σ_o r_bo²)^½ with
// r_bo = max(0, ε − d_bo)/σ_obs and d_bo the body's signed distance to obstacle o, so that
// ∂r_b/∂θ = Σ_o r_bo ∂r_bo/∂θ / r_b with ∂r_bo/∂θ = −nᵀ J_p(w)/σ_obs when that hinge is active
// (w the witness point on the body, n the direction of increasing distance, J_p the
// translational Jacobian of w fixed to its link). The cost is the sum of every body–obstacle
// hinge's square. A hinge on the nearest obstacle alone lets a body between two (a shelf's
// boards, a cage's walls) be pushed out of one into the other, unseen until it is inside. Then
// one hinge per self-collision pair (a, b), the same hinge on their distance, with
// ∂d/∂θ = nᵀ (J_p,a(w_a) − J_p,b(w_b)).
//
// Rows: a point has at most kObstacleRowsPerPoint rows. With more hinges than that, the largest
// hinges get a row each and the last row pools the rest, R = (Σ r²)^½: the same cost and
// gradient, and the Gauss–Newton curvature stays exact while no more hinges than rows are
// active. Most hinges are zero at any time, and Ceres forms JᵀJ over every row, zero or not.
#pragma once

#include <memory>
#include <vector>

#include <manipopt/factors/kinematic_point_factor.h>
#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/point_factor.h>
#include <manipopt/kinematics/collision_model.h>

namespace manipopt {

/// Most Jacobian rows an obstacle factor gives one point (see above).
constexpr int kObstacleRowsPerPoint = 3;
/// How many of its nearest obstacles within ε each body's hinge counts.
constexpr int kObstaclesPerBody = 3;

struct ObstacleHinge {
  double epsilon = 0.1;  ///< ε ≥ 0: the clearance below which the hinge acts [m]
  double sigma = 1e-2;   ///< σ_obs > 0
  /// The ε of the self-collision pairs: links two joints apart may pass close by design.
  double self_epsilon = 0.01;
};

// Each point's clearances at the θ they were computed for: this halves the distance queries.
struct ObstacleMemo {
  std::vector<BodyClearance> clearances;  ///< kObstaclesPerBody per body, nearest first
  std::vector<PairClearance> pairs;
};

class ObstacleFactor : public KinematicPointFactor<ObstacleMemo> {
 public:
  /// \param[in] slots one cache slot per point (shared with the other factors on the point).
  ObstacleFactor(std::shared_ptr<KinematicsCache> cache, std::vector<int> slots,
                 std::vector<EvaluationPoint> points, std::shared_ptr<const CollisionScene> scene,
                 const ObstacleHinge& hinge);

 protected:
  bool EvaluateState(int p, const double* position, const double* velocity, double* residuals,
                     double* d_position, double* d_velocity) const override;

 private:
  std::shared_ptr<const CollisionScene> scene_;
  const ObstacleTree* tree_;  ///< CurrentTree(*scene_), checked once at construction
  ObstacleHinge hinge_;
  int num_hinges_;  ///< bodies + self-collision pairs
};

}  // namespace manipopt
