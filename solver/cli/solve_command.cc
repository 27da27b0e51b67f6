// `manipopt solve` and `manipopt validate`.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <manipopt/core/error.h>
#include <manipopt/solver/cli/arguments.h>
#include <manipopt/solver/cli/commands.h>
#include <manipopt/solver/io/output_writers.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

namespace manipopt::cli {

const char* const kSolveUsage =
    "usage: manipopt solve CONFIG.yaml [--out DIR] [--dt S] [--set key.path=value]...\n"
    "                      [--package-path DIR]... [--json] [--quiet]\n"
    "  Plans the trajectory the config describes and writes DIR (default out/):\n"
    "  trajectory.csv, trajectory.json, report.json, manipulability.svg, and (unless\n"
    "  output.viewer is false) scene.json and viewer.html, a 3-D viewer of the plan.\n"
    "  --dt overrides output.dt; --set overrides any config key (docs/config.md), e.g.\n"
    "  --set manipulability.covariance=2e-4. --json prints report.json instead of the summary.\n"
    "  --package-path DIR: a folder searched for the URDF's package:// meshes\n"
    "  (docs/own_robot.md).\n"
    "  Exit codes: 0 solved with every requirement met, 1 a requirement not met (see the\n"
    "  report; status not_converged: the solver stopped at a limit, e.g. max_iterations),\n"
    "  2 invalid input (nothing solved).\n";

const char* const kValidateUsage =
    "usage: manipopt validate CONFIG.yaml [--set key.path=value]... [--package-path DIR]...\n"
    "  Checks a config (keys, types, ranges, robot, vector lengths) without solving.\n";

namespace {

std::string ConfigPath(const Arguments& args) {
  if (args.positional().size() != 1) throw Error("give exactly one CONFIG.yaml");
  return args.positional()[0];
}

void PrintSummary(const Report& r, const std::string& out_dir, bool viewer) {
  const Statistic& a = r.manipulability_initial;
  const Statistic& b = r.manipulability_optimized;
  if (r.linear_solver == "none") {  // a controller: its steps
    std::printf("status: %s (%s, %d steps)\n", ToString(r.status), r.method.c_str(), r.iterations);
  } else {
    std::printf("status: %s (%d iterations, %s)\n", ToString(r.status), r.iterations,
                r.linear_solver.c_str());
  }
  std::printf("manipulability   avg %.4g -> %.4g (x%.2f)   min %.4g -> %.4g   max %.4g -> %.4g\n",
              a.avg, b.avg, a.avg > 0 ? b.avg / a.avg : 0.0, a.min, b.min, a.max, b.max);
  std::printf("sigma_min        avg %.4g -> %.4g   min %.4g -> %.4g\n", r.sigma_min_initial.avg,
              r.sigma_min_optimized.avg, r.sigma_min_initial.min, r.sigma_min_optimized.min);
  std::printf("smoothness cost  %.4g -> %.4g\n", r.smoothness_initial, r.smoothness_optimized);
  std::printf(
      "max joint speed  %.4g rad/s   start error %.2g   goal error %.2g   duration %.4g s\n",
      r.max_joint_speed, r.start_error, r.goal_error, r.duration);
  if (r.ik_solutions > 0) {
    std::printf(
        "reaching         %d IK solutions scored; best straight line's min m %.4g; tip error %.2g "
        "m\n",
        r.ik_solutions, r.ik_best_min_manipulability, r.tip_error);
  }
  if (!r.candidates.empty()) {
    int solved = 0;
    std::string chosen;
    for (const CandidateOutcome& c : r.candidates) {
      solved += c.status == PlanStatus::kSolved;
      if (c.chosen) chosen = c.start;
    }
    std::printf("candidates       %d of %zu solved; chosen: %s (report.json lists each)\n", solved,
                r.candidates.size(), chosen.c_str());
  }
  if (r.path_tracking_optimized.checked) {
    const PathTracking& a_path = r.path_tracking_initial;
    const PathTracking& b_path = r.path_tracking_optimized;
    std::printf("path tracking    max %.3g -> %.3g mm   RMS %.3g -> %.3g mm",
                1e3 * a_path.max_distance, 1e3 * b_path.max_distance, 1e3 * a_path.rms_distance,
                1e3 * b_path.rms_distance);
    if (b_path.max_angle > 0.0 || a_path.max_angle > 0.0) {
      std::printf("   angle max %.3g -> %.3g mrad", 1e3 * a_path.max_angle, 1e3 * b_path.max_angle);
    }
    std::printf("\n");
  }
  if (r.collision_checked) {
    std::printf("clearance        min %.4g -> %.4g m (%s)\n", r.min_clearance_initial,
                r.min_clearance_optimized, r.min_clearance_where.c_str());
  }
  std::printf(
      "time             %.2f ms (init %.2f, build %.2f, solve %.2f, check %.2f, report %.2f)\n",
      r.timing_ms.total, r.timing_ms.init, r.timing_ms.build, r.timing_ms.solve, r.timing_ms.check,
      r.timing_ms.report);
  for (const Requirement& q : r.requirements) {
    if (!q.met) std::printf("NOT MET: %s: %s\n", q.name.c_str(), q.detail.c_str());
  }
  for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
  std::printf("wrote %s/{trajectory.csv, trajectory.json, report.json, manipulability.svg%s}\n",
              out_dir.c_str(), viewer ? ", scene.json, viewer.html" : "");
}

}  // namespace

int RunSolve(const std::vector<std::string>& argv) {
  std::vector<std::string> rest = argv;
  // --set may repeat: collect every occurrence before the generic parser sees the rest.
  const std::vector<std::string> overrides_in = TakeRepeated(&rest, "--set");
  const std::vector<std::string> package_paths = PackagePaths(&rest);
  const Arguments args(rest, {"--out", "--dt"}, {"--json", "--quiet", "--help"});
  if (args.Has("--help")) {
    std::cout << kSolveUsage;
    return 0;
  }
  std::vector<std::string> overrides = overrides_in;
  if (args.Has("--dt")) {
    const Eigen::VectorXd dt = ParseNumberList(args.Get("--dt"), "", "--dt");
    if (dt.size() != 1 || !(dt[0] > 0)) throw Error("must be one number > 0", "", "--dt");
    overrides.push_back("output.dt=" + args.Get("--dt"));
  }
  const std::string config = ConfigPath(args);
  const LoadedProblem loaded = LoadProblem(config, overrides, package_paths);
  PlanResult result;
  try {
    result = Planner(loaded.spec, loaded.robot, loaded.geometry).Plan();
  } catch (const Error& e) {
    throw LocateError(loaded, e);  // e.g. goal.end_effector out of reach: name its line
  }
  const std::string out_dir = args.Get("--out", "out");
  const std::string title = ChartTitle(config, result.report);
  try {
    WriteOutputs(result, loaded.spec, *loaded.robot, *loaded.geometry, title, out_dir);
  } catch (const Error& e) {
    throw Error(e.message(), e.file(), "--out", e.line());
  }
  if (args.Has("--json")) {
    WriteReportJson(result.report, std::cout);
  } else if (!args.Has("--quiet")) {
    PrintSummary(result.report, out_dir, loaded.spec.output.viewer);
  }
  return result.report.status == PlanStatus::kSolved ? 0 : 1;
}

int RunValidate(const std::vector<std::string>& argv) {
  std::vector<std::string> rest = argv;
  const std::vector<std::string> overrides = TakeRepeated(&rest, "--set");
  const std::vector<std::string> package_paths = PackagePaths(&rest);
  const Arguments args(rest, {}, {"--help"});
  if (args.Has("--help")) {
    std::cout << kValidateUsage;
    return 0;
  }
  const std::string config = ConfigPath(args);
  const LoadedProblem loaded = LoadProblem(config, overrides, package_paths);
  std::printf("%s: valid (%s, %d joints, %d support states)\n", config.c_str(),
              loaded.robot->name().c_str(), loaded.robot->num_joints(),
              loaded.spec.trajectory.support_states);
  for (const std::string& w : loaded.spec.Warnings(*loaded.robot)) {
    std::printf("warning: %s\n", w.c_str());
  }
  return 0;
}

}  // namespace manipopt::cli
