// The Table I harness: problems, runs, outcomes and their summaries.
#include "harness/harness.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <manipopt/core/enum_names.h>
#include <manipopt/core/error.h>
#include <manipopt/kinematics/kinematics.h>
#include <manipopt/kinematics/manipulability.h>
#include <manipopt/kinematics/max_manipulability.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt::bench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Start acceptance (RandomFeasibleStarts).
constexpr double kMinHeight = 0.05;       // [m] above the base plane
constexpr double kMinGoalDistance = 0.2;  // [m] tip to goal
constexpr double kMinRelativeManipulability = 1e-3;
constexpr double kLimitClearance = 0.05;  // [rad or m] inside each position limit

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// A double in [0, 1) from the top 53 bits: the same on every platform, unlike
// std::uniform_real_distribution.
double Uniform01(std::mt19937_64* generator) {
  return static_cast<double>((*generator)() >> 11) * 0x1.0p-53;
}

}  // namespace

// Table I's rows in its order: the two GP variants by name, the baselines by the names of the
// config's `planner` key.
const EnumNames<Method>& BenchMethodNames() {
  static const EnumNames<Method> names = {
      {Method::kGpNoInterp, "gp_no_interp"},
      {Method::kGpInterp, "gp_interp"},
      {Method::kZhangQp, ToString(MethodSpec::Kind::kZhangQp)},
      {Method::kChiaveriniDls, ToString(MethodSpec::Kind::kChiaveriniDls)}};
  return names;
}

const std::vector<Method>& AllMethods() {
  static const std::vector<Method> methods = [] {
    std::vector<Method> all;
    for (const auto& [method, name] : BenchMethodNames()) all.push_back(method);
    return all;
  }();
  return methods;
}

const char* ToString(Method method) { return NameOf(BenchMethodNames(), method); }

bool ParseMethod(const std::string& name, Method* method) {
  return ValueNamed(BenchMethodNames(), name, method);
}

std::string MethodList() {
  std::string list;
  for (Method method : AllMethods())
    list += (list.empty() ? "" : ", ") + std::string(ToString(method));
  return list;
}

BaseProblem MakeBaseProblem(const BenchmarkOptions& options, Method method) {
  const std::string urdf = options.urdf.empty()
                               ? std::string(MANIPOPT_SOURCE_DIR) + "/configs/robots/ur10.urdf"
                               : options.urdf;
  // A placeholder start, replaced per problem: the middle of each joint's range (the loader
  // refuses a start outside the limits).
  const RobotModel robot = RobotModel::FromUrdfFile(urdf);
  std::string placeholder;
  for (int j = 0; j < robot.num_joints(); ++j) {
    const Joint& joint = robot.joints()[j];
    const double middle = joint.has_position_limits() ? 0.5 * (joint.lower + joint.upper) : 0.0;
    placeholder += (j ? ", " : "") + Number(middle);
  }
  std::string quoted;  // a YAML single-quoted scalar doubles its quotes
  for (char c : urdf) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  std::ostringstream yaml;
  yaml << "robot: {urdf: '" << quoted << "'}\n"
       << "trajectory:\n  duration: auto\n  support_states: 50\n  qc: 1.0e6\n"
       << "  interpolated_per_interval: " << options.interpolated_per_interval << "\n"
       << "start: {position: [" << placeholder
       << "]"
       // The baselines are velocity controllers: they leave at their first command, not from
       // rest (docs/baselines.md), as in the paper's Table I.
       << (method == Method::kZhangQp || method == Method::kChiaveriniDls ? ", velocity: free" : "")
       << "}\n"
       << "goal:\n  end_effector: [" << Number(options.goal.x()) << ", " << Number(options.goal.y())
       << ", " << Number(options.goal.z())
       << "]\n  covariance: 1.0e-3\n"
       // σ = 10 µm: at Σ_S = 0.0013 the default 0.1 mm let the manipulability pull leave the
       // tip up to 1.3 mm off (the success test allows 1 mm).
       << "  end_effector_covariance: 1.0e-10\n"
       // Without interpolation the manipulability factors sit on the support states only; the
       // speed and joint limits stay on the interpolated states, else nothing bounds the speed
       // between support states (docs/benchmarks.md).
       << "manipulability: {covariance: 0.0013, m_max: auto, interpolated: "
       << (method == Method::kGpNoInterp ? "false" : "true")
       << "}\n"
       // The limit hinges are soft: a small margin keeps their overshoot inside the limits.
       << "limits: {max_velocity: " << Number(M_PI / 3) << ", margin: 0.03}\n"
       << "initialization: {method: straight_line, ik_solutions: " << options.inits
       << "}\n"
       // 200 LM iterations (the library's default) leave 5 of the 50 UR10 problems
       // unconverged; 500 let every one converge (docs/results.md).
       << "solver: {max_iterations: 500}\n"
       << "output: {dt: 0.02}\n";
  if (method == Method::kZhangQp) yaml << "planner: zhang_qp\n";
  if (method == Method::kChiaveriniDls) yaml << "planner: chiaverini_dls\n";
  LoadedProblem loaded =
      LoadProblemFromString(yaml.str(), "<table1 base problem>", ".", options.overrides);
  return {loaded.spec, loaded.robot};
}

StartSampling RandomFeasibleStarts(const RobotModel& robot, const Eigen::Vector3d& goal, int count,
                                   std::uint64_t seed) {
  const int n = robot.num_joints();
  std::mt19937_64 generator(seed);
  const double m_max = EstimateMaxManipulability(robot, ManipulabilityRows::kAll);
  KinematicsData data(robot);
  StartSampling sampling;
  Eigen::VectorXd q(n);
  const long max_draws = 1000L * std::max(count, 1);
  while (static_cast<int>(sampling.starts.size()) < count) {
    if (sampling.draws >= max_draws) {
      throw Error("only " + std::to_string(sampling.starts.size()) + " feasible starts in " +
                      std::to_string(sampling.draws) +
                      " draws: is the goal reachable and the robot upright?",
                  "", "--goal");
    }
    ++sampling.draws;
    for (int j = 0; j < n; ++j) {
      const Joint& joint = robot.joints()[j];
      double lo = joint.sampling_lower();
      double hi = joint.sampling_upper();
      if (joint.is_revolute()) {
        lo = std::max(lo, -M_PI);
        hi = std::min(hi, M_PI);
      }
      if (joint.has_position_limits() && hi - lo > 2 * kLimitClearance) {
        lo += kLimitClearance;
        hi -= kLimitClearance;
      }
      q[j] = lo + (hi - lo) * Uniform01(&generator);
    }
    ComputeForwardKinematics(robot, q, &data);
    bool feasible = data.tip_pose.translation().z() >= kMinHeight &&
                    (data.tip_pose.translation() - goal).norm() >= kMinGoalDistance &&
                    Manipulability(data.jacobian, ManipulabilityRows::kAll) >=
                        kMinRelativeManipulability * m_max;
    // The first joint frame sits on the base; every later one must clear the floor.
    for (int j = 1; feasible && j < n; ++j) {
      feasible = data.joint_frames[j].translation().z() >= kMinHeight;
    }
    if (feasible) sampling.starts.push_back(q);
  }
  return sampling;
}

Outcome RunProblem(const ProblemSpec& spec, std::shared_ptr<const RobotModel> robot, Method method,
                   int problem) {
  Outcome o;
  o.method = method;
  o.problem = problem;
  PlanResult result;
  try {
    result = Planner(spec, std::move(robot)).Plan();
  } catch (const Error& e) {
    o.failure = e.what();
    o.m_avg = o.m_min = o.m_max = o.vel_max = o.vel_avg = kNaN;
    return o;
  }
  const Report& r = result.report;
  const DenseSamples& s = result.optimized_samples;
  o.m_avg = r.manipulability_optimized.avg;
  o.m_min = r.manipulability_optimized.min;
  o.m_max = r.manipulability_optimized.max;
  double speed_sum = 0.0;
  for (const JointVector& v : s.velocities) {
    o.vel_max = std::max(o.vel_max, v.lpNorm<Eigen::Infinity>());
    speed_sum += v.cwiseAbs().mean();
  }
  o.vel_avg = s.velocities.empty() ? 0.0 : speed_sum / s.velocities.size();
  const bool baseline = method == Method::kZhangQp || method == Method::kChiaveriniDls;
  o.time_init_s = baseline ? 0.0 : r.timing_ms.init / 1e3;
  o.time_opt_s = (baseline ? r.timing_ms.solve : r.timing_ms.build + r.timing_ms.solve) / 1e3;
  o.time_total_s = o.time_init_s + o.time_opt_s;
  o.duration_s = r.duration;
  o.tip_error = r.tip_error;
  o.iterations = r.iterations;
  o.rejected_steps = r.solve_breakdown.rejected_steps;
  o.time_build_s = baseline ? 0.0 : r.timing_ms.build / 1e3;
  o.time_evaluation_s = (r.solve_breakdown.residuals + r.solve_breakdown.jacobians) / 1e3;
  o.time_linear_solver_s = r.solve_breakdown.linear_solver / 1e3;
  for (const Requirement& q : r.requirements) {
    if (!q.met) o.failure += (o.failure.empty() ? "" : "; ") + q.name + ": " + q.detail;
  }
  const bool finite = std::isfinite(o.m_avg) && std::isfinite(o.vel_max);
  if (!finite) o.failure += (o.failure.empty() ? "" : "; ") + std::string("non-finite result");
  o.solved = o.failure.empty();
  return o;
}

std::string CsvNumber(double value) { return std::isfinite(value) ? Number(value) : std::string(); }

double Median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t k = values.size() / 2;
  return values.size() % 2 ? values[k] : 0.5 * (values[k - 1] + values[k]);
}

Summary Summarise(Method method, const std::vector<Outcome>& outcomes) {
  Summary s;
  s.method = method;
  std::vector<double> total, opt, init;
  double m_avg = 0, m_min = 0, m_max = 0, vel_max = 0, vel_avg = 0;
  for (const Outcome& o : outcomes) {
    if (o.method != method) continue;
    ++s.problems;
    total.push_back(o.time_total_s);
    opt.push_back(o.time_opt_s);
    init.push_back(o.time_init_s);
    if (std::isfinite(o.vel_max)) s.worst_vel_max = std::max(s.worst_vel_max, o.vel_max);
    if (!o.solved) continue;
    ++s.solved;
    m_avg += o.m_avg;
    m_min += o.m_min;
    m_max += o.m_max;
    vel_max += o.vel_max;
    vel_avg += o.vel_avg;
  }
  const double k = s.solved > 0 ? 1.0 / s.solved : kNaN;
  s.m_avg = m_avg * k;
  s.m_min = m_min * k;
  s.m_max = m_max * k;
  s.vel_max = vel_max * k;
  s.vel_avg = vel_avg * k;
  s.time_total_s = Median(total);
  s.time_opt_s = Median(opt);
  s.time_init_s = Median(init);
  return s;
}

std::vector<Outcome> RunBenchmark(const BenchmarkOptions& options,
                                  const std::vector<Method>& methods,
                                  const std::vector<Eigen::VectorXd>& starts,
                                  const Progress& progress) {
  std::vector<BaseProblem> bases;
  for (Method m : methods) bases.push_back(MakeBaseProblem(options, m));
  // m_max is estimated once per robot and memoised: do it before the clock runs.
  if (!bases.empty()) EstimateMaxManipulability(*bases[0].robot, bases[0].spec.manipulability.rows);
  const int count = static_cast<int>(starts.size());
  const int runs = static_cast<int>(methods.size()) * count;
  // Run r is problem r / methods, method r % methods; its outcome lands at its own index.
  std::vector<Outcome> by_run(runs);
  std::atomic<int> next{0};
  std::mutex progress_mutex;
  int done = 0;
  auto work = [&] {
    for (int r = next++; r < runs; r = next++) {
      const int p = r / static_cast<int>(methods.size());
      const size_t k = static_cast<size_t>(r) % methods.size();
      ProblemSpec spec = bases[k].spec;
      spec.start.position = starts[p];
      by_run[r] = RunProblem(spec, bases[k].robot, methods[k], p);
      if (progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, runs, std::string(ToString(methods[k])) + " #" + std::to_string(p));
      }
    }
  };
  const int jobs = std::clamp(options.jobs, 1, std::max(runs, 1));
  std::vector<std::thread> workers;
  for (int j = 1; j < jobs; ++j) workers.emplace_back(work);
  work();
  for (std::thread& worker : workers) worker.join();
  std::vector<Outcome> outcomes;
  for (size_t k = 0; k < methods.size(); ++k) {
    for (int p = 0; p < count; ++p) outcomes.push_back(by_run[p * methods.size() + k]);
  }
  return outcomes;
}

void WriteSummaryCsv(const std::vector<Summary>& rows, std::ostream& out) {
  out << "method,m_avg,m_min,m_max,vel_max,vel_avg,time_total_s,time_opt_s,time_init_s,solved,"
         "problems\n";
  for (const Summary& s : rows) {
    // A method that solved nothing has no quality figures: empty fields, never "nan".
    const auto field = CsvNumber;
    out << ToString(s.method) << ',' << field(s.m_avg) << ',' << field(s.m_min) << ','
        << field(s.m_max) << ',' << field(s.vel_max) << ',' << field(s.vel_avg) << ','
        << field(s.time_total_s) << ',' << field(s.time_opt_s) << ',' << field(s.time_init_s) << ','
        << s.solved << ',' << s.problems << '\n';
  }
}

void WriteOutcomesCsv(const std::vector<Outcome>& outcomes,
                      const std::vector<Eigen::VectorXd>& starts, std::ostream& out) {
  out << "method,problem,solved,m_avg,m_min,m_max,vel_max,vel_avg,time_total_s,time_opt_s,"
         "time_init_s,duration_s,tip_error_m,iterations,rejected_steps,time_build_s,"
         "time_evaluation_s,time_linear_solver_s,start,failure\n";
  const auto field = CsvNumber;
  for (const Outcome& o : outcomes) {
    std::string start;
    if (o.problem >= 0 && o.problem < static_cast<int>(starts.size())) {
      const Eigen::VectorXd& q = starts[o.problem];
      for (int j = 0; j < q.size(); ++j) start += (j ? " " : "") + Number(q[j]);
    }
    std::string failure = o.failure;
    std::replace(failure.begin(), failure.end(), '"', '\'');
    out << ToString(o.method) << ',' << o.problem << ',' << (o.solved ? 1 : 0) << ','
        << field(o.m_avg) << ',' << field(o.m_min) << ',' << field(o.m_max) << ','
        << field(o.vel_max) << ',' << field(o.vel_avg) << ',' << field(o.time_total_s) << ','
        << field(o.time_opt_s) << ',' << field(o.time_init_s) << ',' << field(o.duration_s) << ','
        << field(o.tip_error) << ',' << o.iterations << ',' << o.rejected_steps << ','
        << field(o.time_build_s) << ',' << field(o.time_evaluation_s) << ','
        << field(o.time_linear_solver_s) << ",\"" << start << "\",\"" << failure << "\"\n";
  }
}

void WriteMarkdownTable(const std::vector<Summary>& rows, std::ostream& out) {
  out << "| method | m avg | m min | m max | vel max | vel avg | total s | opt s | init s | solved "
         "|\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  auto cell = [](double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.4f", v);
    return std::isfinite(v) ? std::string(text) : std::string("–");
  };
  for (const Summary& s : rows) {
    out << "| " << ToString(s.method) << " | " << cell(s.m_avg) << " | " << cell(s.m_min) << " | "
        << cell(s.m_max) << " | " << cell(s.vel_max) << " | " << cell(s.vel_avg) << " | "
        << cell(s.time_total_s) << " | " << cell(s.time_opt_s) << " | " << cell(s.time_init_s)
        << " | " << s.solved << '/' << s.problems << " |\n";
  }
}

}  // namespace manipopt::bench
