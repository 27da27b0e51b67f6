// KinematicPointFactor: what the factors that need the kinematics at their points share (the
// manipulability, end-effector and obstacle factors): the kinematics cache, one cache slot per
// point, and per point a memo of what the factor computed at the θ it saw last.
#pragma once

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <manipopt/factors/kinematics_cache.h>
#include <manipopt/factors/point_factor.h>

namespace manipopt {

/// For a factor that keeps nothing per point.
struct NoMemo {};

/// \brief `Memo` is what a factor keeps per point (default-constructible, sized once so that an
/// evaluation allocates nothing). LM evaluates the residuals at a trial point and, if it accepts
/// it, the Jacobians at the same point: a memo that is current at θ lets the second evaluation
/// skip the work.
template <typename Memo = NoMemo>
class KinematicPointFactor : public PointFactor {
 protected:
  /// Throws std::invalid_argument naming `factor` for a null cache, a slot that is not the
  /// cache's, or a slot count other than the point count.
  KinematicPointFactor(const char* factor, std::shared_ptr<KinematicsCache> cache,
                       std::vector<int> slots, int residuals_per_point,
                       std::vector<EvaluationPoint> points, Rows rows = Rows::kPerPoint)
      : PointFactor(CheckedJointCount(cache, slots, factor), residuals_per_point, std::move(points),
                    rows),
        cache_(std::move(cache)),
        slots_(std::move(slots)),
        memos_(slots_.size()) {
    if (static_cast<int>(slots_.size()) != num_points()) {
      throw std::invalid_argument(std::string(factor) + ": one cache slot per point");
    }
  }

  const RobotModel& model() const { return cache_->model(); }

  /// FK and J of point p at θ (n values), shared with the other factors on the point.
  const KinematicsData& Kinematics(int p, const double* position) const {
    return cache_->Get(slots_[p], position);
  }

  /// \brief Point p's memo. *current says whether it was computed at this θ; if not, it now
  /// belongs to θ and the caller fills it.
  Memo& MemoAt(int p, const double* position, bool* current) const {
    Entry& entry = memos_[p];
    const int n = num_joints();
    *current = entry.valid && std::equal(position, position + n, entry.theta.data());
    if (!*current) {
      entry.theta = Eigen::Map<const Eigen::VectorXd>(position, n);
      entry.valid = true;
    }
    return entry.memo;
  }

 private:
  struct Entry {
    JointVector theta;
    bool valid = false;
    Memo memo;
  };
  std::shared_ptr<KinematicsCache> cache_;
  std::vector<int> slots_;
  mutable std::vector<Entry> memos_;
};

}  // namespace manipopt
