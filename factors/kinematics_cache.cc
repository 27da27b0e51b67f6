// KinematicsCache: recompute a slot only when its θ changes.
#include <manipopt/factors/kinematics_cache.h>

#include <algorithm>
#include <stdexcept>
#include <string>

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

int CheckedJointCount(const std::shared_ptr<KinematicsCache>& cache, const std::vector<int>& slots,
                      const char* factor) {
  if (!cache) throw std::invalid_argument(std::string(factor) + ": null kinematics cache");
  for (int slot : slots) {
    if (slot < 0 || slot >= cache->num_slots()) {
      throw std::invalid_argument(std::string(factor) + ": slot " + std::to_string(slot) +
                                  " is not one of the cache's " +
                                  std::to_string(cache->num_slots()));
    }
  }
  return cache->model().num_joints();
}

}  // namespace manipopt
