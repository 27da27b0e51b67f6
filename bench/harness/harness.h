// The Table I / Fig. 5 benchmark harness (docs/benchmarks.md): seeded random feasible start
// configurations, the four methods of Table I run on each through the same Planner, and the
// per-problem outcomes summarised into the paper's columns.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt::bench {

/// Table I's rows, in its order.
enum class Method { kGpNoInterp, kGpInterp, kZhangQp, kChiaveriniDls };
const std::vector<Method>& AllMethods();
const char* ToString(Method method);  ///< gp_no_interp, gp_interp, zhang_qp, chiaverini_dls
/// Parses a method name; false if unknown.
bool ParseMethod(const std::string& name, Method* method);
/// The methods' names, comma-separated, for messages.
std::string MethodList();

/// What defines a benchmark run (the paper's Table I settings by default, docs/method.md §9).
struct BenchmarkOptions {
  std::string urdf;                     ///< robot; empty: the bundled UR10
  Eigen::Vector3d goal{0.4, 0.3, 0.4};  ///< tip target [m], base frame
  int problems = 50;
  std::uint64_t seed = 1;             ///< of the start configurations
  int inits = 20;                     ///< IK solutions scored (initialization.ik_solutions)
  int interpolated_per_interval = 2;  ///< of gp_interp (gp_no_interp has none)
  /// Extra `key=value` config overrides applied to every method (as manipopt solve --set).
  std::vector<std::string> overrides;
  /// Problems run at once, on this many threads. Every run stays single-threaded and its
  /// outcome is the same as with 1; only its timings share the machine.
  int jobs = 1;
};

/// \brief The base problem every method plans: the paper's Table I parameters (50 support
/// states, Qc = 1e6·I, Σ_S = 0.0013, Σ_θ = 1e-3, output every 0.02 s, |θ̇| ≤ π/3,
/// duration: auto, a 0.03 rad limit margin) for one method, with a placeholder start. Errors (bad
/// URDF, bad override) are manipopt::Error.
struct BaseProblem {
  ProblemSpec spec;
  std::shared_ptr<const RobotModel> robot;
};
BaseProblem MakeBaseProblem(const BenchmarkOptions& options, Method method);

/// The starts RandomFeasibleStarts kept, and how many draws it took.
struct StartSampling {
  std::vector<Eigen::VectorXd> starts;
  int draws = 0;
};

/// \brief `count` start configurations drawn uniformly within the joint limits (clipped to
/// [−π, π], 0.05 rad inside each limit) from a 64-bit Mersenne Twister seeded with `seed`, keeping
/// a draw only if every joint frame and the tip are at least 5 cm above the base plane (no floor
/// contact), the tip is at least 0.2 m from `goal` and m(q) ≥ 1e-3·m_max (not already at a
/// singularity). The same seed gives the same starts on every platform (no std:: distributions).
/// Throws manipopt::Error if 1000·count draws do not give enough.
StartSampling RandomFeasibleStarts(const RobotModel& robot, const Eigen::Vector3d& goal, int count,
                                   std::uint64_t seed);

/// One method on one problem: the paper's columns and why it failed, if it did.
struct Outcome {
  Method method = Method::kGpInterp;
  int problem = 0;
  bool solved = false;
  std::string failure;  ///< the unmet requirements (or the error), empty when solved
  double m_avg = 0, m_min = 0, m_max = 0;
  double vel_max = 0;  ///< max over samples and joints of |θ̇ⱼ| [rad/s]
  double vel_avg = 0;  ///< time mean over samples of the mean over joints of |θ̇ⱼ| [rad/s]
  double time_total_s = 0, time_opt_s = 0, time_init_s = 0;
  double duration_s = 0;  ///< the trajectory's (or the controller run's) length [s]
  double tip_error = 0;   ///< [m]
  int iterations = 0;     ///< LM iterations, or controller steps
  /// Ours: where time_opt_s went (Report::solve_breakdown): LM steps refused, building the
  /// Ceres problem, evaluating residuals and Jacobians, the linear solves [s]; 0 for baselines.
  int rejected_steps = 0;
  double time_build_s = 0, time_evaluation_s = 0, time_linear_solver_s = 0;
};

/// \brief Runs `spec` (a base problem with its start set) and measures it. A manipopt::Error
/// from planning (e.g. no IK solution) is an unsolved outcome, not a crash.
Outcome RunProblem(const ProblemSpec& spec, std::shared_ptr<const RobotModel> robot, Method method,
                   int problem);

/// A method's row of Table I.
struct Summary {
  Method method = Method::kGpInterp;
  int solved = 0, problems = 0;
  /// Means over the solved problems (NaN when none solved).
  double m_avg = 0, m_min = 0, m_max = 0, vel_max = 0, vel_avg = 0;
  /// Medians over all problems [s].
  double time_total_s = 0, time_opt_s = 0, time_init_s = 0;
  double worst_vel_max = 0;  ///< max over all problems of vel_max
};
Summary Summarise(Method method, const std::vector<Outcome>& outcomes);

/// A CSV field: the number to full precision, or empty when it is not finite (never "nan").
std::string CsvNumber(double value);

/// Median of values (NaN if empty).
double Median(std::vector<double> values);

/// Called after each run with (runs done, runs in all, what ran).
using Progress = std::function<void(int, int, const std::string&)>;

/// \brief Every method of `methods` on every start (same starts for all), in problem-major
/// order, `options.jobs` runs at a time. Outcomes are returned method by method, problem by
/// problem, whatever the number of jobs; `progress` is called from one thread at a time.
std::vector<Outcome> RunBenchmark(const BenchmarkOptions& options,
                                  const std::vector<Method>& methods,
                                  const std::vector<Eigen::VectorXd>& starts,
                                  const Progress& progress);

/// table1.csv: method, m_avg, m_min, m_max, vel_max, vel_avg, time_total_s, time_opt_s,
/// time_init_s, solved, problems.
void WriteSummaryCsv(const std::vector<Summary>& rows, std::ostream& out);
/// problems.csv: one row per method and problem, with the start configuration.
void WriteOutcomesCsv(const std::vector<Outcome>& outcomes,
                      const std::vector<Eigen::VectorXd>& starts, std::ostream& out);
/// Table I as Markdown, with the paper's columns.
void WriteMarkdownTable(const std::vector<Summary>& rows, std::ostream& out);

}  // namespace manipopt::bench
