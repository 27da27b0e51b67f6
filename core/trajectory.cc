// Trajectory evaluation and sampling.
#include <manipopt/core/trajectory.h>

#include <algorithm>
#include <cmath>

#include <manipopt/core/error.h>
#include <manipopt/core/gp_prior.h>

namespace manipopt {

Trajectory::Trajectory(std::vector<double> times, std::vector<Eigen::VectorXd> positions,
                       std::vector<Eigen::VectorXd> velocities)
    : times_(std::move(times)),
      positions_(std::move(positions)),
      velocities_(std::move(velocities)) {
  if (times_.size() < 2) throw Error("a trajectory needs at least two support states");
  if (positions_.size() != times_.size() || velocities_.size() != times_.size()) {
    throw Error("a trajectory needs one position and one velocity per support time");
  }
  const Eigen::Index n = positions_[0].size();
  for (size_t i = 0; i < times_.size(); ++i) {
    if (positions_[i].size() != n || velocities_[i].size() != n) {
      throw Error("support states of a trajectory must all have the same size");
    }
    if (i > 0 && !(times_[i] > times_[i - 1])) {
      throw Error("support times of a trajectory must increase strictly");
    }
  }
  const double step = (times_.back() - times_.front()) / (times_.size() - 1);
  uniform_ = true;
  for (size_t i = 1; i < times_.size(); ++i) {
    uniform_ = uniform_ && std::abs(times_[i] - times_[i - 1] - step) <= 1e-12 * std::abs(step);
  }
}

int Trajectory::IntervalAt(double t) const {
  const int last = num_support_states() - 2;
  if (uniform_) {
    const double step = (times_.back() - times_.front()) / (last + 1);
    const int i = static_cast<int>(std::floor((t - times_.front()) / step));
    return std::clamp(i, 0, last);
  }
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  return std::clamp(static_cast<int>(it - times_.begin()) - 1, 0, last);
}

void Trajectory::Evaluate(double t, Eigen::VectorXd* position, Eigen::VectorXd* velocity,
                          Eigen::VectorXd* acceleration) const {
  if (times_.empty()) throw Error("cannot evaluate an empty trajectory");
  if (!std::isfinite(t)) throw Error("a trajectory is evaluated at a finite time only");
  t = std::clamp(t, start_time(), end_time());
  const int i = IntervalAt(t);
  const double dt = times_[i + 1] - times_[i];
  const HermiteWeights w = ComputeHermiteWeights(t - times_[i], dt);
  const Eigen::VectorXd& q0 = positions_[i];
  const Eigen::VectorXd& v0 = velocities_[i];
  const Eigen::VectorXd& q1 = positions_[i + 1];
  const Eigen::VectorXd& v1 = velocities_[i + 1];
  if (position) {
    *position = w.lambda(0, 0) * q0 + w.lambda(0, 1) * v0 + w.psi(0, 0) * q1 + w.psi(0, 1) * v1;
  }
  if (velocity) {
    *velocity = w.lambda(1, 0) * q0 + w.lambda(1, 1) * v0 + w.psi(1, 0) * q1 + w.psi(1, 1) * v1;
  }
  if (acceleration) {
    *acceleration = w.lambda_acceleration[0] * q0 + w.lambda_acceleration[1] * v0 +
                    w.psi_acceleration[0] * q1 + w.psi_acceleration[1] * v1;
  }
}

Trajectory Trajectory::From(double t) const {
  if (times_.empty() || !(t >= start_time() && t < end_time())) {
    throw Error("the rest of a trajectory starts at a time within [start, end)");
  }
  constexpr double kMergeWindow = 1e-9;  // [s]: closer support states would make Δ ≈ 0
  std::vector<double> times{0.0};
  std::vector<Eigen::VectorXd> positions(1), velocities(1);
  Evaluate(t, &positions[0], &velocities[0]);
  for (size_t i = 0; i < times_.size(); ++i) {
    if (times_[i] <= t + kMergeWindow) continue;
    times.push_back(times_[i] - t);
    positions.push_back(positions_[i]);
    velocities.push_back(velocities_[i]);
  }
  if (times.size() < 2) {  // t within the merge window before the end: the last state only
    times.push_back(end_time() - t);
    positions.push_back(positions_.back());
    velocities.push_back(velocities_.back());
  }
  return Trajectory(times, positions, velocities);
}

std::vector<double> Trajectory::SampleTimes(double dt) const {
  std::vector<double> out;
  if (times_.empty()) throw Error("cannot sample an empty trajectory");
  const double duration = end_time() - start_time();
  if (!(dt > 0.0) || !(duration / dt <= 1e7)) {
    throw Error("the sampling step must be > 0 and give at most 1e7 samples", "", "dt");
  }
  const long count = static_cast<long>(std::floor(duration / dt + 1e-9));
  for (long k = 0; k <= count; ++k) out.push_back(start_time() + k * dt);
  if (end_time() - out.back() > 1e-9 * std::max(1.0, duration))
    out.push_back(end_time());
  else
    out.back() = end_time();
  return out;
}

double Trajectory::SmoothnessCost(const Eigen::MatrixXd& qc) const {
  const int n = num_joints();
  if (qc.rows() != n || qc.cols() != n) {
    throw Error("Qc must be " + std::to_string(n) + "×" + std::to_string(n), "", "trajectory.qc");
  }
  double cost = 0.0;
  Eigen::VectorXd e(2 * n);
  for (int i = 0; i + 1 < num_support_states(); ++i) {
    const double dt = times_[i + 1] - times_[i];
    e.head(n) = positions_[i] + dt * velocities_[i] - positions_[i + 1];
    e.tail(n) = velocities_[i] - velocities_[i + 1];
    cost += 0.5 * e.dot(GpInverseCovariance(dt, qc) * e);
  }
  return cost;
}

}  // namespace manipopt
