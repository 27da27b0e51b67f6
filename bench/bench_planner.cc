// The Fig. 3 problem end to end and by phase (initialise, build, solve), and the linear solvers
// side by side on it; the Fig. 4 problem end to end and its solve alone, with and without
// interpolated collision states. Run:
//   build/bin/manipopt_bench_planner --benchmark_repetitions=10
//   --benchmark_report_aggregates_only=true
#include <string>

#include <benchmark/benchmark.h>

#include <ceres/crs_matrix.h>
#include <ceres/solver.h>

#include <manipopt/kinematics/max_manipulability.h>
#include <manipopt/solver/gp/initialization.h>
#include <manipopt/solver/gp/problem_builder.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt {
namespace {

LoadedProblem Fig3(const std::vector<std::string>& overrides = {}) {
  return LoadProblem(std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig3_goal_config.yaml",
                     overrides);
}

// Times ceres::Solve alone: each run builds a fresh problem around `initial`, untimed.
void TimeSolves(benchmark::State& state, const LoadedProblem& loaded, double m_max,
                const Trajectory& initial) {
  int iterations = 0;
  for (auto _ : state) {
    state.PauseTiming();
    ProblemBuilder builder(loaded.spec, loaded.robot, m_max);
    builder.Build(initial);
    const ceres::Solver::Options options =
        MakeSolverOptions(loaded.spec.solver, builder.num_parameters());
    state.ResumeTiming();
    ceres::Solver::Summary summary;
    ceres::Solve(options, &builder.problem(), &summary);
    iterations = static_cast<int>(summary.iterations.size()) - 1;
  }
  state.counters["lm_iterations"] = iterations;
}

// Plan() end to end (m_max memoised after the first call, as in any process that plans twice).
void BM_fig3_Plan(benchmark::State& state, std::vector<std::string> overrides,
                  bool figures = true) {
  const LoadedProblem loaded = Fig3(overrides);
  Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  planner.set_figures(figures);
  PlanTiming timing;
  int iterations = 0;
  for (auto _ : state) {
    const PlanResult result = planner.Plan();
    timing = result.report.timing_ms;
    iterations = result.report.iterations;
    benchmark::ClobberMemory();
  }
  // The phases of the last plan [ms]: the total against the solve is what the report costs.
  state.counters["solve_ms"] = timing.solve;
  state.counters["build_ms"] = timing.build;
  state.counters["report_ms"] = timing.report;
  state.counters["total_per_solve"] = timing.total / timing.solve;
  state.counters["lm_iterations"] = iterations;
}

// The Fig. 3 sweep over Σ_S (docs/results.md): quality figures as counters beside the time.
void BM_fig3_SigmaS(benchmark::State& state, const std::string& covariance) {
  const LoadedProblem loaded = Fig3({"manipulability.covariance=" + covariance});
  const Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  Report report;
  for (auto _ : state) {
    report = planner.Plan().report;
    // Not DoNotOptimize(a double lvalue): with GCC 12 and benchmark 1.7.1 its "+m,r" constraint
    // came back with the value zeroed.
    benchmark::ClobberMemory();
  }
  state.counters["m_avg_optimized"] = report.manipulability_optimized.avg;
  state.counters["m_min"] = report.manipulability_optimized.min;
  state.counters["m_avg_initial"] = report.manipulability_initial.avg;
  state.counters["smoothness"] = report.smoothness_optimized;
  state.counters["lm_iterations"] = report.iterations;
  state.counters["solve_ms"] = report.timing_ms.solve;
}
BENCHMARK_CAPTURE(BM_fig3_SigmaS, 1e-4, std::string("1e-4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_SigmaS, 2e-4, std::string("2e-4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_SigmaS, 3e-4, std::string("3e-4"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_Plan, default, std::vector<std::string>{})->Unit(benchmark::kMillisecond);
// A replanning loop's plan: the trajectory and its requirements, no dense figures.
BENCHMARK_CAPTURE(BM_fig3_Plan, no_figures, std::vector<std::string>{}, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_Plan, dense_normal_cholesky,
                  std::vector<std::string>{"solver.linear_solver=dense_normal_cholesky"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_Plan, sparse_normal_cholesky,
                  std::vector<std::string>{"solver.linear_solver=sparse_normal_cholesky"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_Plan, no_interpolation,
                  std::vector<std::string>{"trajectory.interpolated_per_interval=0"})
    ->Unit(benchmark::kMillisecond);
// The paper's printed Qc (the scenario uses 1e-3; docs/results.md says why).
BENCHMARK_CAPTURE(BM_fig3_Plan, paper_qc, std::vector<std::string>{"trajectory.qc=1e5"})
    ->Unit(benchmark::kMillisecond);

// Fig. 4 (docs/results.md): Plan() end to end, RRT-Connect initialisation included; the counters
// give the phases and the quality figures of the last run.
void BM_fig4_Plan(benchmark::State& state, std::string scenario,
                  std::vector<std::string> overrides) {
  const LoadedProblem loaded = LoadProblem(
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + scenario + ".yaml", overrides);
  const Planner planner(loaded.spec, loaded.robot, loaded.geometry);
  Report report;
  for (auto _ : state) {
    report = planner.Plan().report;
    benchmark::ClobberMemory();
  }
  state.counters["init_ms"] = report.timing_ms.init;
  state.counters["solve_ms"] = report.timing_ms.solve;
  state.counters["lm_iterations"] = report.iterations;
  state.counters["clearance"] = report.min_clearance_optimized;
  state.counters["m_min"] = report.manipulability_optimized.min;
  state.counters["tip_speed_ratio"] =
      report.tip_speed_joint_initial / report.tip_speed_joint_optimized;
  state.counters["solved"] = report.status == PlanStatus::kSolved;
}
BENCHMARK_CAPTURE(BM_fig4_Plan, interpolated, std::string("fig4_table_obstacle"),
                  std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig4_Plan, support_only, std::string("fig4_table_obstacle"),
                  std::vector<std::string>{"collision.interpolated=false"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig4_Plan, waypoints_interpolated,
                  std::string("fig4_table_obstacle_waypoints"), std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig4_Plan, waypoints_support_only,
                  std::string("fig4_table_obstacle_waypoints"),
                  std::vector<std::string>{"collision.interpolated=false"})
    ->Unit(benchmark::kMillisecond);

// The Fig. 4 LM solve alone, from RRT-Connect's path (planned once, outside the timing): the
// figure the speed targets are about. `no_interpolation` drops every interpolated state, the
// paper's "without interpolated states" reading.
void BM_fig4_PhaseSolve(benchmark::State& state, std::vector<std::string> overrides) {
  const LoadedProblem loaded = LoadProblem(
      std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/fig4_table_obstacle.yaml", overrides);
  const PlanResult planned = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  TimeSolves(state, loaded, planned.report.m_max, planned.initial);
}
BENCHMARK_CAPTURE(BM_fig4_PhaseSolve, interpolated, std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig4_PhaseSolve, support_only,
                  std::vector<std::string>{"collision.interpolated=false"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig4_PhaseSolve, no_interpolation,
                  std::vector<std::string>{"trajectory.interpolated_per_interval=0"})
    ->Unit(benchmark::kMillisecond);
// Ceres' default first trust region (1e4) and a stopping rule of 1e-4, for comparison.
BENCHMARK_CAPTURE(BM_fig4_PhaseSolve, ceres_default_radius,
                  std::vector<std::string>{"solver.initial_trust_region_radius=1e4",
                                           "solver.function_tolerance=1e-4"})
    ->Unit(benchmark::kMillisecond);

void BM_fig3_PhaseInit(benchmark::State& state) {
  const LoadedProblem loaded = Fig3();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        EstimateMaxManipulability(*loaded.robot, loaded.spec.manipulability.rows));
    const Trajectory initial = InitialTrajectory(loaded.spec);
    benchmark::DoNotOptimize(initial.positions().data());
  }
}
BENCHMARK(BM_fig3_PhaseInit)->Unit(benchmark::kMicrosecond);

void BM_fig3_PhaseBuild(benchmark::State& state) {
  const LoadedProblem loaded = Fig3();
  const Trajectory initial = InitialTrajectory(loaded.spec);
  for (auto _ : state) {
    ProblemBuilder builder(loaded.spec, loaded.robot, 0.358);
    builder.Build(initial);
    benchmark::DoNotOptimize(builder.num_residual_blocks());
  }
}
BENCHMARK(BM_fig3_PhaseBuild)->Unit(benchmark::kMicrosecond);

// The LM solve alone (build excluded): the figure the ≤ 2 ms target is about. `ftol_1e-3`
// stops LM at a relative cost change of 1e-3 instead of the default 1e-4 (docs/results.md: the
// same trend, m avg 0.4 % lower).
void BM_fig3_PhaseSolve(benchmark::State& state, std::vector<std::string> overrides) {
  const LoadedProblem loaded = Fig3(overrides);
  TimeSolves(state, loaded,
             EstimateMaxManipulability(*loaded.robot, loaded.spec.manipulability.rows),
             InitialTrajectory(loaded.spec));
}
BENCHMARK_CAPTURE(BM_fig3_PhaseSolve, default, std::vector<std::string>{})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_PhaseSolve, ftol_1e - 3,
                  std::vector<std::string>{"solver.function_tolerance=1e-3"})
    ->Unit(benchmark::kMillisecond);

// Replanning after the goal moved by 0.05 rad on two joints: cold (straight line) against warm
// (from the previous plan), in the same process.
void BM_fig3_Replan(benchmark::State& state, bool warm) {
  const LoadedProblem loaded = Fig3();
  const Trajectory previous = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan().optimized;
  const LoadedProblem moved = Fig3({"goal.position=[1.05, -1.4, 0.95, -1.2, -1.5707963, 0.5]"});
  const Planner planner(moved.spec, moved.robot, moved.geometry);
  Report report;
  for (auto _ : state) {
    report = (warm ? planner.Plan(previous) : planner.Plan()).report;
    benchmark::ClobberMemory();
  }
  state.counters["solve_ms"] = report.timing_ms.solve;
  state.counters["lm_iterations"] = report.iterations;
  state.counters["m_avg"] = report.manipulability_optimized.avg;
}
BENCHMARK_CAPTURE(BM_fig3_Replan, cold, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_fig3_Replan, warm, true)->Unit(benchmark::kMillisecond);

// One evaluation of every residual and Jacobian: the per-iteration cost outside the linear
// solver.
void BM_fig3_EvaluateJacobian(benchmark::State& state) {
  const LoadedProblem loaded = Fig3();
  ProblemBuilder builder(loaded.spec, loaded.robot, 0.358);
  builder.Build(InitialTrajectory(loaded.spec));
  ceres::CRSMatrix jacobian;
  double cost = 0.0;
  for (auto _ : state) {
    // The same point every time: the cache serves FK after the first pass, as it does when
    // Ceres evaluates residuals and then Jacobians at one iterate.
    builder.problem().Evaluate(ceres::Problem::EvaluateOptions(), &cost, nullptr, nullptr,
                               &jacobian);
    benchmark::DoNotOptimize(cost);
  }
}
BENCHMARK(BM_fig3_EvaluateJacobian)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace manipopt

BENCHMARK_MAIN();
