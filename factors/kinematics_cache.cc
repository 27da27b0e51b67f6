// KinematicsCache: recompute a slot only when its θ changes.
#include <manipopt/factors/kinematics_cache.h>

#include <algorithm>

namespace manipopt {

KinematicsCache::KinematicsCache(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)) {}

int KinematicsCache::AddSlot() {
  slots_.emplace_back(*model_);
  return num_slots() - 1;
}

const KinematicsData& KinematicsCache::Get(int slot, const double* theta) {
  Slot& s = slots_[slot];
  const int n = model_->num_joints();
  const bool same_theta = s.valid && std::equal(theta, theta + n, s.data.q.data());
  if (!same_theta) {
    ComputeForwardKinematics(*model_, Eigen::Map<const Eigen::VectorXd>(theta, n), &s.data);
    s.valid = true;
    ++computations_;
  }
  return s.data;
}

}  // namespace manipopt
