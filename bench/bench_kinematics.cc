// Kinematics hot path per robot: FK+J, FK+J+index, and the full gradient evaluation
// (FK, J, index, gradient) that every manipulability factor performs once per point; the dense
// report's per-sample figures against an SVD; and the
// obstacle factor's clearance query in a cluttered scene, scanning every obstacle or through
// the ObstacleTree broadphase.
// Run: build/bin/manipopt_bench_kinematics --benchmark_repetitions=10
//        --benchmark_report_aggregates_only=true   (medians are the reported figures)
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <manipopt/core/random.h>
#include <manipopt/kinematics/collision_model.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/obstacle_geometry.h>
#include <manipopt/kinematics/robot_model.h>

namespace manipopt {
namespace {

// A fixed, seeded set of configurations within the limits, cycled through so that neither the
// branch predictor nor the cache sees one point only.
std::vector<Eigen::VectorXd> Configurations(const RobotModel& model) {
  std::mt19937 rng(42);
  std::vector<Eigen::VectorXd> out;
  for (int i = 0; i < 64; ++i) {
    Eigen::VectorXd q(model.num_joints());
    for (int j = 0; j < model.num_joints(); ++j) {
      q[j] = UniformReal(model.joints()[j].lower, model.joints()[j].upper)(rng);
    }
    out.push_back(q);
  }
  return out;
}

std::string UrdfPath(const std::string& stem) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/" + stem + ".urdf";
}

RobotModel Load(const std::string& stem) { return RobotModel::FromUrdfFile(UrdfPath(stem)); }

RobotGeometry LoadGeometry(const RobotModel& model, const std::string& stem) {
  return RobotGeometry::FromUrdfFile(model, UrdfPath(stem));
}

// kSample: what the dense report evaluates per output sample (FK, J, index, σ_min and the joint
// speed for a tip twist); kSvd: FK, J and all singular values, its peer.
enum class Measure { kJacobian, kIndex, kGradient, kSample, kSvd };

void Run(benchmark::State& state, const std::string& stem, Measure measure) {
  const RobotModel model = Load(stem);
  const std::vector<Eigen::VectorXd> configurations = Configurations(model);
  KinematicsData data(model);
  JointVector gradient(model.num_joints());
  const Twist twist = (Twist() << 0.01, 0, 0, 0, 0, 0).finished();
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::VectorXd& q = configurations[i++ % configurations.size()];
    ComputeForwardKinematics(model, q, &data);
    if (measure == Measure::kIndex) {
      benchmark::DoNotOptimize(Manipulability(data.jacobian, ManipulabilityRows::kAll));
    } else if (measure == Measure::kGradient) {
      benchmark::DoNotOptimize(
          ManipulabilityWithGradient(data, ManipulabilityRows::kAll, &gradient));
    } else if (measure == Measure::kSample) {
      benchmark::DoNotOptimize(Manipulability(data.jacobian, ManipulabilityRows::kAll));
      benchmark::DoNotOptimize(ComputeSigmaMinAndJointSpeed(data.jacobian, twist));
    } else if (measure == Measure::kSvd) {
      benchmark::DoNotOptimize(ComputeSingularValues(data.jacobian, ManipulabilityRows::kAll));
    }
    benchmark::DoNotOptimize(data.jacobian.data());
    benchmark::ClobberMemory();
  }
}

void BM_ur10_FkJacobian(benchmark::State& s) { Run(s, "ur10", Measure::kJacobian); }
void BM_ur10_FkJacobianIndex(benchmark::State& s) { Run(s, "ur10", Measure::kIndex); }
void BM_ur10_FullGradient(benchmark::State& s) { Run(s, "ur10", Measure::kGradient); }
void BM_panda_FkJacobian(benchmark::State& s) { Run(s, "panda", Measure::kJacobian); }
void BM_panda_FkJacobianIndex(benchmark::State& s) { Run(s, "panda", Measure::kIndex); }
void BM_panda_FullGradient(benchmark::State& s) { Run(s, "panda", Measure::kGradient); }
void BM_ur10_DenseSample(benchmark::State& s) { Run(s, "ur10", Measure::kSample); }
void BM_ur10_Svd(benchmark::State& s) { Run(s, "ur10", Measure::kSvd); }
void BM_panda_DenseSample(benchmark::State& s) { Run(s, "panda", Measure::kSample); }

// 20 distinct position-IK solutions (the reaching initialisation; the paper's MATLAB quadprog
// IK took 0.23 s for 20). A different seeded target each run, within reach.
void PositionIk(benchmark::State& state, const std::string& stem) {
  const RobotModel model = Load(stem);
  std::mt19937 rng(7);
  UniformReal u(-0.6, 0.6);
  PositionIkOptions options;
  int attempts = 0, solutions = 0;
  for (auto _ : state) {
    const Eigen::Vector3d target(u(rng), u(rng), 0.2 + 0.5 * std::abs(u(rng)));
    const PositionIkResult result = SolvePositionIk(model, target, options);
    attempts += result.attempts;
    solutions += static_cast<int>(result.solutions.size());
    benchmark::ClobberMemory();
  }
  state.counters["attempts_per_run"] =
      benchmark::Counter(attempts, benchmark::Counter::kAvgIterations);
  state.counters["solutions_per_run"] =
      benchmark::Counter(solutions, benchmark::Counter::kAvgIterations);
}
void BM_ur10_PositionIk20(benchmark::State& s) { PositionIk(s, "ur10"); }
void BM_panda_PositionIk20(benchmark::State& s) { PositionIk(s, "panda"); }

// FK and the clearances at the factors' range ε = 0.05 m, per configuration, with or without
// the obstacle tree.
void TimeClearances(benchmark::State& state, const RobotModel& model,
                    const std::vector<RobotBody>& bodies, const std::vector<Obstacle>& obstacles,
                    bool indexed) {
  const ObstacleTree tree(obstacles);
  const std::vector<Eigen::VectorXd> configurations = Configurations(model);
  KinematicsData data(model);
  std::vector<BodyClearance> clearances;
  size_t i = 0;
  for (auto _ : state) {
    ComputeForwardKinematics(model, configurations[i++ % configurations.size()], &data);
    ComputeClearances(model, data, bodies, obstacles, 0.05, &clearances, indexed ? &tree : nullptr);
    benchmark::DoNotOptimize(clearances.data());
    benchmark::ClobberMemory();
  }
}

// The UR10's bodies against a table (the Fig. 4 scene's top) and `state.range(0)` − 1 spheres of
// 5–15 cm scattered 1.5–4 m from the base, at the factors' range ε = 0.05 m.
void Clearances(benchmark::State& state, bool indexed) {
  const RobotModel model = Load("ur10");
  const std::vector<RobotBody> bodies = BodiesFromUrdf(model, LoadGeometry(model, "ur10"));
  std::vector<Obstacle> obstacles;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.95, 0.0, 0.15);
  obstacles.emplace_back("table_top", Shape::Box(Eigen::Vector3d(0.7, 1.2, 0.05)), pose);
  std::mt19937 rng(3);
  UniformReal unit(0.0, 1.0);
  for (int k = 1; k < state.range(0); ++k) {
    const double r = 1.5 + 2.5 * unit(rng), angle = 6.283185307 * unit(rng);
    pose.translation() = Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 2.0 * unit(rng));
    obstacles.emplace_back("s", Shape::Sphere(0.05 + 0.1 * unit(rng)), pose);
  }
  TimeClearances(state, model, bodies, obstacles, indexed);
}
void BM_ur10_Clearances_Scan(benchmark::State& s) { Clearances(s, false); }
// (Below 100 obstacles ComputeClearances scans even when handed the tree.)
void BM_ur10_Clearances_Tree(benchmark::State& s) { Clearances(s, true); }

// A depth camera's view of the Fig. 4 table: `points` on the table top (1.2 × 0.7 m at
// z = 0.175) and on a 0.3 m box standing on it, seeded.
std::vector<Eigen::Vector3d> TableCloud(int points) {
  std::mt19937 rng(5);
  UniformReal unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> cloud;
  for (int k = 0; k < points; ++k) {
    if (k % 4) {
      cloud.emplace_back(0.6 + 0.7 * unit(rng), -0.6 + 1.2 * unit(rng), 0.175);
    } else {  // a face of the box, chosen at random
      const int face = static_cast<int>(6 * unit(rng)) % 6;
      Eigen::Vector3d p(unit(rng), unit(rng), unit(rng));
      p[face / 2] = face % 2;
      cloud.push_back(Eigen::Vector3d(0.8, -0.15, 0.175) + 0.3 * p);
    }
  }
  return cloud;
}

// The cloud made into voxel boxes (0.02 m) and their obstacle tree: what loading it costs.
void BM_CloudToObstacles(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> cloud = TableCloud(static_cast<int>(state.range(0)));
  size_t boxes = 0;
  for (auto _ : state) {
    const std::vector<ObstaclePart> parts = VoxelObstacleParts(cloud, 0.02);
    std::vector<Obstacle> obstacles;
    obstacles.reserve(parts.size());
    for (const ObstaclePart& part : parts) obstacles.emplace_back("cloud", part.shape, part.offset);
    const ObstacleTree tree(obstacles);
    boxes = parts.size();
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["boxes"] = static_cast<double>(boxes);
}

// The UR10's clearances at ε = 0.05 m against that cloud's boxes, per configuration (FK too).
void BM_ur10_Clearances_Cloud(benchmark::State& state) {
  const RobotModel model = Load("ur10");
  const std::vector<RobotBody> bodies = BodiesFromUrdf(model, LoadGeometry(model, "ur10"));
  std::vector<Obstacle> obstacles;
  for (const ObstaclePart& part :
       VoxelObstacleParts(TableCloud(static_cast<int>(state.range(0))), 0.02)) {
    obstacles.emplace_back("cloud", part.shape, part.offset);
  }
  TimeClearances(state, model, bodies, obstacles, /*indexed=*/true);
  state.counters["boxes"] = static_cast<double>(obstacles.size());
}

BENCHMARK(BM_ur10_FkJacobian);
BENCHMARK(BM_ur10_FkJacobianIndex);
BENCHMARK(BM_ur10_FullGradient);
BENCHMARK(BM_panda_FkJacobian);
BENCHMARK(BM_panda_FkJacobianIndex);
BENCHMARK(BM_panda_FullGradient);
BENCHMARK(BM_ur10_DenseSample);
BENCHMARK(BM_ur10_Svd);
BENCHMARK(BM_panda_DenseSample);
BENCHMARK(BM_ur10_PositionIk20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_panda_PositionIk20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ur10_Clearances_Scan)->Arg(5)->Arg(40)->Arg(300)->Arg(3000);
BENCHMARK(BM_ur10_Clearances_Tree)->Arg(5)->Arg(40)->Arg(300)->Arg(3000);
BENCHMARK(BM_CloudToObstacles)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ur10_Clearances_Cloud)->Arg(1000)->Arg(10000)->Arg(100000);

}  // namespace
}  // namespace manipopt

BENCHMARK_MAIN();
