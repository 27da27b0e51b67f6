// EndEffectorPositionFactor.
#include <manipopt/factors/end_effector_factor.h>

#include <cmath>
#include <stdexcept>

namespace manipopt {

EndEffectorPositionFactor::EndEffectorPositionFactor(std::shared_ptr<KinematicsCache> cache,
                                                     int slot, const EvaluationPoint& point,
                                                     const Eigen::Vector3d& goal, double sigma)
    : KinematicPointFactor("EndEffectorPositionFactor", std::move(cache), {slot}, 3, {point}),
      goal_(goal),
      inverse_sigma_(1.0 / sigma) {
  if (!(sigma > 0.0) || !std::isfinite(sigma) || !goal.allFinite()) {
    throw std::invalid_argument("EndEffectorPositionFactor: sigma > 0 and a finite goal");
  }
}

bool EndEffectorPositionFactor::EvaluateState(int, const double* position, const double*,
                                              double* residuals, double* d_position,
                                              double*) const {
  const KinematicsData& data = Kinematics(0, position);
  const Eigen::Vector3d r = (data.tip_pose.translation() - goal_) * inverse_sigma_;
  for (int i = 0; i < 3; ++i) residuals[i] = r[i];
  if (d_position) {
    const int n = num_joints();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < n; ++j) d_position[i * n + j] = data.jacobian(i, j) * inverse_sigma_;
    }
  }
  return true;
}

}  // namespace manipopt
