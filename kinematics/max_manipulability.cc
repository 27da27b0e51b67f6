// Sampling plus projected gradient ascent on m(q), with backtracking.
#include <manipopt/kinematics/max_manipulability.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <utility>

#include <manipopt/core/random.h>

namespace manipopt {
namespace {

Eigen::VectorXd Clamp(const RobotModel& model, Eigen::VectorXd q) {
  for (int j = 0; j < model.num_joints(); ++j) {
    q[j] = std::clamp(q[j], model.joints()[j].sampling_lower(), model.joints()[j].sampling_upper());
  }
  return q;
}

double Ascend(const RobotModel& model, ManipulabilityRows rows, Eigen::VectorXd q,
              KinematicsData* data) {
  ComputeForwardKinematics(model, q, data);
  JointVector gradient;
  double m = ManipulabilityWithGradient(*data, rows, &gradient);
  double step = 0.5;
  for (int iteration = 0; iteration < 60 && step > 1e-6; ++iteration) {
    const double norm = gradient.norm();
    if (!(norm > 1e-12)) break;
    const Eigen::VectorXd candidate = Clamp(model, q + (step / norm) * Eigen::VectorXd(gradient));
    ComputeForwardKinematics(model, candidate, data);
    JointVector candidate_gradient;
    const double candidate_m = ManipulabilityWithGradient(*data, rows, &candidate_gradient);
    if (candidate_m > m) {
      q = candidate;
      m = candidate_m;
      gradient = candidate_gradient;
      step *= 1.5;
    } else {
      step *= 0.5;
    }
  }
  return m;
}

// Every number that enters the Jacobian, as its raw bytes (exact, and cheap to build).
std::string KinematicFingerprint(const RobotModel& model) {
  std::string key;
  key.reserve(model.num_joints() * (1 + 17 * sizeof(double)) + 12 * sizeof(double));
  auto add = [&](double value) {
    key.append(reinterpret_cast<const char*>(&value), sizeof(value));
  };
  auto add_pose = [&](const Eigen::Isometry3d& pose) {
    for (int k = 0; k < 12; ++k) add(pose.matrix().data()[k]);
  };
  for (const Joint& joint : model.joints()) {
    key += joint.type == JointType::kPrismatic  ? 'P'
           : joint.type == JointType::kRevolute ? 'R'
                                                : 'C';
    add_pose(joint.origin);
    for (int k = 0; k < 3; ++k) add(joint.axis[k]);
    add(joint.sampling_lower());
    add(joint.sampling_upper());
  }
  add_pose(model.tip().offset);
  return key;
}

}  // namespace

double EstimateMaxManipulability(const RobotModel& model, ManipulabilityRows rows) {
  // Memoised (the planner asks once per solve, benchmarks and replanning loops many times),
  // keyed on everything m depends on, bit for bit: two models that differ in any joint origin,
  // axis, type or limit, or in the tip's offset, never share an entry.
  static std::mutex mutex;
  static std::map<std::string, double> memo;
  const std::string key = std::string(ToString(rows)) + KinematicFingerprint(model);
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = memo.find(key);
    if (it != memo.end()) return it->second;
  }

  KinematicsData data(model);
  std::mt19937 rng(12345);
  std::vector<std::pair<double, Eigen::VectorXd>> samples;
  for (int i = 0; i < 256; ++i) {
    Eigen::VectorXd q(model.num_joints());
    for (int j = 0; j < model.num_joints(); ++j) {
      q[j] =
          UniformReal(model.joints()[j].sampling_lower(), model.joints()[j].sampling_upper())(rng);
    }
    ComputeForwardKinematics(model, q, &data);
    samples.emplace_back(Manipulability(data.jacobian, rows), q);
  }
  std::partial_sort(samples.begin(), samples.begin() + 4, samples.end(),
                    [](const auto& a, const auto& b) { return a.first > b.first; });
  double best = samples.front().first;
  for (int i = 0; i < 4; ++i) best = std::max(best, Ascend(model, rows, samples[i].second, &data));

  std::lock_guard<std::mutex> lock(mutex);
  memo[key] = best;
  return best;
}

}  // namespace manipopt
