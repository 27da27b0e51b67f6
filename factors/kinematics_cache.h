// KinematicsCache: the kinematics of each evaluation point (a support state or an
// interpolated state), computed once per configuration and shared by every factor on it.
//
// Factors ask for their slot with the θ they were handed. The cache recomputes only when θ
// differs from the slot's last θ, so it can never hand out stale
// values: correct under any evaluation order (trial points, GradientChecker, Problem::Evaluate)
// and, in a solve, each point's FK and J are computed once per new iterate (the manipulability
// gradient needs no ∂J: kinematics/manipulability.h). Not
// thread-safe: solve with num_threads = 1 (the planner does).
#pragma once

#include <algorithm>
#include <memory>
#include <vector>

#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {

class KinematicsCache {
 public:
  explicit KinematicsCache(std::shared_ptr<const RobotModel> model);

  /// Adds an evaluation point and returns its slot number.
  int AddSlot();
  /// Room for `count` slots in all, so that adding them moves none.
  void Reserve(int count) { slots_.reserve(static_cast<size_t>(std::max(count, 0))); }
  int num_slots() const { return static_cast<int>(slots_.size()); }
  const RobotModel& model() const { return *model_; }

  /// \brief FK and J at θ (n values) for a slot.
  const KinematicsData& Get(int slot, const double* theta);

  /// Number of FK evaluations so far (for tests of the sharing).
  long computations() const { return computations_; }

 private:
  struct Slot {
    explicit Slot(const RobotModel& model)
        : data(model, KinematicsData::Derivatives::kOnFirstUse) {}
    KinematicsData data;
    bool valid = false;
  };
  std::shared_ptr<const RobotModel> model_;
  std::vector<Slot> slots_;
  long computations_ = 0;
};

/// \brief The joint count of `cache`'s model, for a factor's constructor. Throws
/// std::invalid_argument naming `factor` for a null cache or a slot that is not the cache's.
int CheckedJointCount(const std::shared_ptr<KinematicsCache>& cache, const std::vector<int>& slots,
                      const char* factor);

}  // namespace manipopt
