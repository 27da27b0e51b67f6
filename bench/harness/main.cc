// manipopt-bench: the paper's Table I and Fig. 5, and the baselines' gain sweeps
// (docs/benchmarks.md). Bad arguments are one stderr line and exit code 2.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/inverse_kinematics.h>
#include <manipopt/solver/backend_logging.h>
#include <manipopt/solver/cli/arguments.h>
#include "harness/bar_chart.h"
#include "harness/clutter.h"
#include "harness/harness.h"

namespace manipopt::bench {
namespace {

// The usage text, with BenchmarkOptions' defaults.
std::string Usage() {
  const BenchmarkOptions d;
  char text[2048];
  std::snprintf(
      text, sizeof(text),
      "usage: manipopt-bench table1 [COMMON] [--inits %d] [--methods m1,m2,...]\n"
      "       manipopt-bench fig5   [COMMON] [--inits 1,5,10,20,50]\n"
      "       manipopt-bench sweep  zhang_qp|chiaverini_dls [COMMON]\n"
      "       manipopt-bench clutter [--per-family 4] [--seed 1] [--robots panda,ur10,iiwa14]\n"
      "                              [--methods m1,...] [--out DIR] [--set key=value]... [--jobs "
      "1]\n"
      "  COMMON: [--robot URDF] [--problems %d] [--seed %llu] [--goal %g,%g,%g] [--interp %d]\n"
      "          [--out DIR] [--set key.path=value]... [--jobs %d]\n",
      d.inits, d.problems, static_cast<unsigned long long>(d.seed), d.goal.x(), d.goal.y(),
      d.goal.z(), d.interpolated_per_interval, d.jobs);
  return std::string(text) +
         "  --jobs N: N problems at once on N threads; the results are those of --jobs 1, the\n"
         "  timings share the machine (compare times at --jobs 1).\n"
         "  table1: the four methods of Table I on the same seeded random starts; prints the "
         "table\n"
         "  and writes DIR/table1.csv and DIR/problems.csv (default DIR out/table1).\n"
         "  fig5: gp_no_interp and gp_interp against the number of IK initialisations; writes\n"
         "  DIR/fig5.csv and DIR/fig5.svg (default DIR out/fig5).\n"
         "  sweep: a baseline over a grid of its gains; writes DIR/sweep_<method>.csv.\n"
         "  clutter: seeded shelf, cubby, bin, cage and table scenes for each robot, planned by\n"
         "  pose_planner, pose_straight_line, joint_planner, path_alone and zhang_qp; prints the\n"
         "  table and writes DIR/clutter.md, DIR/clutter.csv and each problem's YAML under\n"
         "  DIR/scenes (default DIR out/clutter).\n"
         "  Columns and \"solved\" are defined in docs/benchmarks.md.\n";
}

void ShowProgress(int done, int total, const std::string& what) {
  constexpr int kWidth = 30;
  const int filled = total > 0 ? kWidth * done / total : kWidth;
  std::fprintf(stderr, "\r[%s%s] %d/%d %-28s", std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), done, total, what.c_str());
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int PositiveInteger(const cli::Arguments& args, const std::string& flag, int fallback, int max) {
  if (!args.Has(flag)) return fallback;
  const Eigen::VectorXd v = cli::ParseNumberList(args.Get(flag), "", flag);
  if (v.size() != 1 || v[0] != std::floor(v[0]) || v[0] < 1 || v[0] > max) {
    throw Error("must be an integer from 1 to " + std::to_string(max), "", flag);
  }
  return static_cast<int>(v[0]);
}

struct Common {
  BenchmarkOptions options;
  std::string out_dir;
  std::vector<Eigen::VectorXd> starts;
};

// Flags every subcommand shares, and the seeded starts.
Common ParseCommon(std::vector<std::string> argv, const std::vector<std::string>& extra_valued,
                   const std::string& default_out, cli::Arguments* parsed) {
  Common c;
  c.options.overrides = cli::TakeRepeated(&argv, "--set");
  std::vector<std::string> valued = {"--robot",  "--problems", "--seed", "--goal",
                                     "--interp", "--out",      "--jobs"};
  valued.insert(valued.end(), extra_valued.begin(), extra_valued.end());
  *parsed = cli::Arguments(argv, valued, {"--help"});
  const cli::Arguments& args = *parsed;
  c.options.urdf = args.Get("--robot");
  const BenchmarkOptions defaults;
  c.options.problems = PositiveInteger(args, "--problems", defaults.problems, 100000);
  c.options.seed = static_cast<std::uint64_t>(
      PositiveInteger(args, "--seed", static_cast<int>(defaults.seed), 2000000000));
  c.options.interpolated_per_interval =
      PositiveInteger(args, "--interp", defaults.interpolated_per_interval, 100);
  c.options.jobs = PositiveInteger(args, "--jobs", defaults.jobs, 256);
  if (args.Has("--goal")) {
    const Eigen::VectorXd g = cli::ParseNumberList(args.Get("--goal"), "", "--goal");
    if (g.size() != 3) throw Error("needs 3 numbers x,y,z [m]", "", "--goal");
    c.options.goal = g;
  }
  c.out_dir = args.Get("--out", default_out);
  return c;
}

// The goal must be reachable (else every run fails the same way), then the seeded starts.
void SampleStarts(Common* c) {
  const BaseProblem base = MakeBaseProblem(c->options, Method::kGpInterp);
  PositionIkOptions ik;
  ik.solutions = 1;
  if (SolvePositionIk(*base.robot, c->options.goal, ik).solutions.empty()) {
    throw Error("no inverse-kinematics solution within the joint limits: the goal is out of reach",
                "", "--goal");
  }
  c->starts =
      RandomFeasibleStarts(*base.robot, c->options.goal, c->options.problems, c->options.seed)
          .starts;
}

// A figure for stdout: "–" where there is none (nothing solved, a zero time).
std::string Figure(double value, const char* format = "%.4f") {
  if (!std::isfinite(value)) return "–";
  char text[32];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

std::ofstream OpenOutput(const std::string& dir, const std::string& name) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  std::ofstream out(dir + "/" + name);
  if (!out) throw Error("cannot write " + dir + "/" + name, "", "--out");
  return out;
}

const Summary* Find(const std::vector<Summary>& rows, Method method) {
  for (const Summary& s : rows) {
    if (s.method == method) return &s;
  }
  return nullptr;
}

int RunTable1(const std::vector<std::string>& argv) {
  cli::Arguments args({}, {}, {});
  Common c = ParseCommon(argv, {"--inits", "--methods"}, "out/table1", &args);
  if (args.Has("--help")) {
    std::cout << Usage();
    return 0;
  }
  if (!args.positional().empty()) throw Error("unexpected argument " + args.positional()[0]);
  c.options.inits = PositiveInteger(args, "--inits", BenchmarkOptions().inits, 1000);
  std::vector<Method> methods = AllMethods();
  if (args.Has("--methods")) {
    methods.clear();
    std::stringstream list(args.Get("--methods"));
    for (std::string name; std::getline(list, name, ',');) {
      Method m;
      if (!ParseMethod(name, &m)) {
        throw Error("unknown method " + name + " (" + MethodList() + ")", "", "--methods");
      }
      methods.push_back(m);
    }
  }
  std::ofstream table = OpenOutput(c.out_dir, "table1.csv");
  std::ofstream problems = OpenOutput(c.out_dir, "problems.csv");
  SampleStarts(&c);
  const std::vector<Outcome> outcomes = RunBenchmark(c.options, methods, c.starts, ShowProgress);
  std::vector<Summary> rows;
  for (Method m : methods) rows.push_back(Summarise(m, outcomes));

  WriteMarkdownTable(rows, std::cout);
  std::cout << "\nvel max over all problems:";
  for (const Summary& s : rows) std::printf(" %s %.4f", ToString(s.method), s.worst_vel_max);
  std::printf(" (limit %.4f rad/s)\n", M_PI / 3);
  // Quality on the problems every method solved, so that no method gains by failing hard ones.
  std::vector<bool> all_solved(c.starts.size(), true);
  for (const Outcome& o : outcomes) all_solved[o.problem] = all_solved[o.problem] && o.solved;
  int common = 0;
  for (bool b : all_solved) common += b;
  std::printf("m avg on the %d problems all solved:", common);
  for (Method m : methods) {
    double sum = 0;
    for (const Outcome& o : outcomes) {
      if (o.method == m && all_solved[o.problem]) sum += o.m_avg;
    }
    std::printf(" %s %s", ToString(m), Figure(common ? sum / common : NAN).c_str());
  }
  std::printf("\n");
  for (Method ours : {Method::kGpNoInterp, Method::kGpInterp}) {
    const Summary* s = Find(rows, ours);
    if (!s) continue;
    for (Method peer : {Method::kZhangQp, Method::kChiaveriniDls}) {
      const Summary* p = Find(rows, peer);
      if (p) {
        std::printf("median total time %s / %s = %s\n", ToString(peer), ToString(ours),
                    Figure(p->time_total_s / s->time_total_s, "%.3g").c_str());
      }
    }
  }
  // Where our time goes, medians over all problems (docs/results.md, "Where the time goes").
  for (Method ours : {Method::kGpNoInterp, Method::kGpInterp}) {
    std::vector<double> iterations, rejected, init, build, evaluation, linear, total;
    for (const Outcome& o : outcomes) {
      if (o.method != ours) continue;
      iterations.push_back(o.iterations);
      rejected.push_back(o.rejected_steps);
      init.push_back(1e3 * o.time_init_s);
      build.push_back(1e3 * o.time_build_s);
      evaluation.push_back(1e3 * o.time_evaluation_s);
      linear.push_back(1e3 * o.time_linear_solver_s);
      total.push_back(1e3 * o.time_total_s);
    }
    if (iterations.empty()) continue;
    std::printf(
        "%s medians: %s LM iterations (%s refused); init %s, build %s, evaluation %s, linear "
        "solver %s, total %s ms\n",
        ToString(ours), Figure(Median(iterations), "%.4g").c_str(),
        Figure(Median(rejected), "%.4g").c_str(), Figure(Median(init), "%.3g").c_str(),
        Figure(Median(build), "%.3g").c_str(), Figure(Median(evaluation), "%.3g").c_str(),
        Figure(Median(linear), "%.3g").c_str(), Figure(Median(total), "%.3g").c_str());
  }
  WriteSummaryCsv(rows, table);
  WriteOutcomesCsv(outcomes, c.starts, problems);
  std::printf("wrote %s/table1.csv and %s/problems.csv\n", c.out_dir.c_str(), c.out_dir.c_str());
  return 0;
}

int RunFig5(const std::vector<std::string>& argv) {
  cli::Arguments args({}, {}, {});
  Common c = ParseCommon(argv, {"--inits"}, "out/fig5", &args);
  if (args.Has("--help")) {
    std::cout << Usage();
    return 0;
  }
  if (!args.positional().empty()) throw Error("unexpected argument " + args.positional()[0]);
  std::vector<int> inits = {1, 5, 10, 20, 50};
  if (args.Has("--inits")) {
    inits.clear();
    const Eigen::VectorXd list = cli::ParseNumberList(args.Get("--inits"), "", "--inits");
    for (double k : list) {
      if (k != std::floor(k) || k < 1 || k > 1000)
        throw Error("values must be integers from 1 to 1000", "", "--inits");
      inits.push_back(static_cast<int>(k));
    }
    if (inits.empty()) throw Error("needs at least one number", "", "--inits");
  }
  std::ofstream csv = OpenOutput(c.out_dir, "fig5.csv");
  std::ofstream svg = OpenOutput(c.out_dir, "fig5.svg");
  SampleStarts(&c);
  const std::vector<Method> methods = {Method::kGpNoInterp, Method::kGpInterp};
  csv << "inits,method,m_avg,m_min,time_total_s,time_opt_s,time_init_s,solved,problems\n";
  BarChart chart;
  chart.title = "Average manipulability and time against IK initialisations";
  chart.subtitle = MakeBaseProblem(c.options, Method::kGpInterp).robot->name() + ", seed " +
                   std::to_string(c.options.seed) + ", " + std::to_string(c.starts.size()) +
                   " problems";
  chart.x_label = "number of initialisations (IK solutions scored)";
  chart.series = {ToString(Method::kGpNoInterp), ToString(Method::kGpInterp)};
  chart.panels = {{"average manipulability", {{}, {}}},
                  {"median total time per problem [ms]", {{}, {}}}};
  std::cout << "| inits | method | m avg | m min | total s | solved |\n|---|---|---|---|---|---|\n";
  for (int k : inits) {
    c.options.inits = k;
    chart.groups.push_back(std::to_string(k));
    const std::vector<Outcome> outcomes = RunBenchmark(
        c.options, methods, c.starts, [k](int done, int total, const std::string& what) {
          ShowProgress(done, total, "inits " + std::to_string(k) + " " + what);
        });
    for (size_t s = 0; s < methods.size(); ++s) {
      const Summary row = Summarise(methods[s], outcomes);
      chart.panels[0].values[s].push_back(row.m_avg);
      chart.panels[1].values[s].push_back(1e3 * row.time_total_s);
      csv << k << ',' << ToString(row.method) << ',' << CsvNumber(row.m_avg) << ','
          << CsvNumber(row.m_min) << ',' << CsvNumber(row.time_total_s) << ','
          << CsvNumber(row.time_opt_s) << ',' << CsvNumber(row.time_init_s) << ',' << row.solved
          << ',' << row.problems << '\n';
      std::printf("| %d | %s | %s | %s | %s | %d/%d |\n", k, ToString(row.method),
                  Figure(row.m_avg).c_str(), Figure(row.m_min).c_str(),
                  Figure(row.time_total_s).c_str(), row.solved, row.problems);
    }
  }
  WriteBarChartSvg(chart, svg);
  std::printf("wrote %s/fig5.csv and %s/fig5.svg\n", c.out_dir.c_str(), c.out_dir.c_str());
  return 0;
}

// The gain grids (docs/baselines.md records the outcome).
std::vector<std::map<std::string, double>> Grid(Method method) {
  std::vector<std::map<std::string, double>> grid;
  if (method == Method::kZhangQp) {
    for (double kappa : {0.0, 1.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0}) {
      for (double beta : {0.25, 0.5, 1.0, 2.0}) {
        for (double mu : {1.0, 5.0}) grid.push_back({{"kappa", kappa}, {"beta", beta}, {"mu", mu}});
      }
    }
  } else {
    for (double gain : {0.25, 0.5, 1.0, 2.0}) {
      for (double epsilon : {0.05, 0.1, 0.2, 0.4}) {
        for (double lambda_max : {0.05, 0.1, 0.2, 0.4}) {
          grid.push_back({{"gain", gain}, {"epsilon", epsilon}, {"lambda_max", lambda_max}});
        }
      }
    }
  }
  return grid;
}

int RunSweep(const std::vector<std::string>& argv) {
  cli::Arguments args({}, {}, {});
  Common c = ParseCommon(argv, {}, "out/sweep", &args);
  if (args.Has("--help")) {
    std::cout << Usage();
    return 0;
  }
  Method method;
  if (args.positional().size() != 1 || !ParseMethod(args.positional()[0], &method) ||
      (method != Method::kZhangQp && method != Method::kChiaveriniDls)) {
    throw Error("give one baseline to sweep: zhang_qp or chiaverini_dls");
  }
  std::ofstream csv = OpenOutput(c.out_dir, std::string("sweep_") + ToString(method) + ".csv");
  SampleStarts(&c);
  const std::vector<std::map<std::string, double>> grid = Grid(method);
  std::string header;
  for (const auto& [name, value] : grid.front()) header += name + ",";
  csv << header << "m_avg,m_min,vel_max,time_total_s,solved,problems\n";
  const BenchmarkOptions base_options = c.options;
  std::map<std::string, double> best;
  Summary best_row;
  best_row.solved = -1;
  for (size_t g = 0; g < grid.size(); ++g) {
    BenchmarkOptions options = base_options;
    std::string setting;
    for (const auto& [name, value] : grid[g]) {
      char text[64];
      std::snprintf(text, sizeof(text), "%g", value);
      options.overrides.push_back("baselines." + std::string(ToString(method)) + "." + name + "=" +
                                  text);
      setting += name + "=" + text + " ";
    }
    const std::vector<Outcome> outcomes = RunBenchmark(options, {method}, c.starts, nullptr);
    const Summary row = Summarise(method, outcomes);
    ShowProgress(static_cast<int>(g + 1), static_cast<int>(grid.size()), setting);
    for (const auto& entry : grid[g]) csv << Figure(entry.second, "%g") << ',';  // as set
    csv << CsvNumber(row.m_avg) << ',' << CsvNumber(row.m_min) << ','
        << CsvNumber(row.worst_vel_max) << ',' << CsvNumber(row.time_total_s) << ',' << row.solved
        << ',' << row.problems << '\n';
    // Most problems solved first, then the highest average manipulability.
    if (row.solved > best_row.solved ||
        (row.solved == best_row.solved && row.m_avg > best_row.m_avg)) {
      best_row = row;
      best = grid[g];
    }
  }
  std::printf("best %s:", ToString(method));
  for (const auto& [name, value] : best) std::printf(" %s=%g", name.c_str(), value);
  std::printf(" -> m avg %s, m min %s, solved %d/%d\n", Figure(best_row.m_avg).c_str(),
              Figure(best_row.m_min).c_str(), best_row.solved, best_row.problems);
  std::printf("wrote %s/sweep_%s.csv\n", c.out_dir.c_str(), ToString(method));
  return 0;
}

int RunClutter(std::vector<std::string> argv) {
  ClutterOptions options;
  options.overrides = cli::TakeRepeated(&argv, "--set");
  const cli::Arguments args(
      argv, {"--per-family", "--seed", "--robots", "--methods", "--out", "--jobs"}, {"--help"});
  if (args.Has("--help")) {
    std::cout << Usage();
    return 0;
  }
  options.per_family = PositiveInteger(args, "--per-family", 4, 10000);
  options.seed = static_cast<std::uint64_t>(PositiveInteger(args, "--seed", 1, 2000000000));
  options.jobs = PositiveInteger(args, "--jobs", 1, 256);
  auto split = [](const std::string& text) {
    std::vector<std::string> items;
    std::stringstream in(text);
    for (std::string item; std::getline(in, item, ',');) items.push_back(item);
    return items;
  };
  if (args.Has("--robots")) options.robots = split(args.Get("--robots"));
  std::vector<ClutterMethod> methods = AllClutterMethods();
  if (args.Has("--methods")) {
    methods.clear();
    for (const std::string& name : split(args.Get("--methods"))) {
      ClutterMethod method;
      if (!ParseClutterMethod(name, &method)) {
        throw Error("unknown method '" + name +
                        "' (pose_planner, pose_straight_line, joint_planner, path_alone, "
                        "zhang_qp)",
                    "", "--methods");
      }
      methods.push_back(method);
    }
  }
  const std::string out_dir = args.Get("--out", "out/clutter");
  std::vector<std::string> skipped;
  const std::vector<ClutterProblem> problems = MakeClutterProblems(options, &skipped);
  for (const std::string& note : skipped) std::fprintf(stderr, "skipped: %s\n", note.c_str());
  for (const ClutterProblem& p : problems) {
    OpenOutput(out_dir + "/scenes", p.name + "_pose.yaml") << p.pose_yaml;
    OpenOutput(out_dir + "/scenes", p.name + "_joint.yaml") << p.joint_yaml;
  }
  const std::vector<ClutterOutcome> outcomes = RunClutter(problems, methods, options, ShowProgress);
  std::ostringstream table;
  WriteClutterTable(problems, methods, outcomes, table);
  for (const std::string& note : skipped) table << "\nLeft out: " << note << ".\n";
  std::cout << table.str();
  OpenOutput(out_dir, "clutter.md") << table.str();
  std::ofstream csv = OpenOutput(out_dir, "clutter.csv");
  WriteClutterCsv(problems, outcomes, csv);
  std::printf("wrote %s/{clutter.md, clutter.csv, scenes/}\n", out_dir.c_str());
  return 0;
}

}  // namespace
}  // namespace manipopt::bench

int main(int argc, char** argv) {
  using namespace manipopt::bench;
  manipopt::SilenceBackendLogging();
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << Usage();
    return args.empty() ? 2 : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (args[0] == "table1") return RunTable1(rest);
    if (args[0] == "fig5") return RunFig5(rest);
    if (args[0] == "sweep") return RunSweep(rest);
    if (args[0] == "clutter") return RunClutter(rest);
    std::cerr << "manipopt-bench: unknown command " << args[0]
              << " (table1, fig5, sweep, clutter)\n";
    return 2;
  } catch (const manipopt::Error& e) {
    std::cerr << "manipopt-bench " << args[0] << ": " << manipopt::cli::InCommandLineTerms(e).what()
              << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "manipopt-bench " << args[0] << ": internal error: " << e.what() << '\n';
    return 3;
  }
}
