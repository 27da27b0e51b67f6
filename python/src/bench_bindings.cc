// manipopt.bench's C++ half: the Table I harness (bench/harness), so that a notebook reruns the
// paper's comparison with the same starts, settings and summaries as `manipopt-bench table1`.
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/robot_model.h>

#include "arrays.h"
#include "bindings.h"
#include "harness/harness.h"

namespace manipopt::python {
namespace {

using bench::Method;

bench::BenchmarkOptions Options(const std::string& urdf, const py::handle& goal, int problems,
                                std::uint64_t seed, int inits, int interpolated,
                                const std::vector<std::string>& overrides) {
  bench::BenchmarkOptions options;
  options.urdf = urdf;
  const ConfigurationArray g = CheckVector(goal, 3, "goal");
  options.goal = Eigen::Map<const Eigen::Vector3d>(g.row(0));
  if (problems < 1) throw Error("must be at least 1", "", "problems");
  options.problems = problems;
  options.seed = seed;
  options.inits = inits;
  options.interpolated_per_interval = interpolated;
  options.overrides = overrides;
  return options;
}

std::vector<Method> Methods(const std::vector<std::string>& names) {
  if (names.empty()) return bench::AllMethods();
  std::vector<Method> methods;
  for (const std::string& name : names) {
    Method method;
    if (!bench::ParseMethod(name, &method)) {
      throw Error("unknown method '" + name + "' (" + bench::MethodList() + ")", "", "methods");
    }
    methods.push_back(method);
  }
  return methods;
}

py::dict OutcomeDict(const bench::Outcome& o) {
  py::dict d;
  d["method"] = std::string(bench::ToString(o.method));
  d["problem"] = o.problem;
  d["solved"] = o.solved;
  d["failure"] = o.failure;
  d["m_avg"] = o.m_avg;
  d["m_min"] = o.m_min;
  d["m_max"] = o.m_max;
  d["vel_max"] = o.vel_max;
  d["vel_avg"] = o.vel_avg;
  d["time_total_s"] = o.time_total_s;
  d["time_opt_s"] = o.time_opt_s;
  d["time_init_s"] = o.time_init_s;
  d["duration_s"] = o.duration_s;
  d["tip_error"] = o.tip_error;
  d["iterations"] = o.iterations;
  d["rejected_steps"] = o.rejected_steps;
  d["time_build_s"] = o.time_build_s;
  d["time_evaluation_s"] = o.time_evaluation_s;
  d["time_linear_solver_s"] = o.time_linear_solver_s;
  return d;
}

// NaN (no problem solved) becomes None, so that no NaN reaches an output.
py::object Finite(double value) {
  return std::isfinite(value) ? py::object(py::float_(value)) : py::object(py::none());
}

py::dict SummaryDict(const bench::Summary& s) {
  py::dict d;
  d["method"] = std::string(bench::ToString(s.method));
  d["solved"] = s.solved;
  d["problems"] = s.problems;
  d["m_avg"] = Finite(s.m_avg);
  d["m_min"] = Finite(s.m_min);
  d["m_max"] = Finite(s.m_max);
  d["vel_max"] = Finite(s.vel_max);
  d["vel_avg"] = Finite(s.vel_avg);
  d["time_total_s"] = Finite(s.time_total_s);
  d["time_opt_s"] = Finite(s.time_opt_s);
  d["time_init_s"] = Finite(s.time_init_s);
  return d;
}

}  // namespace

void BindBench(py::module_& m) {
  py::module_ b = m.def_submodule("_bench", "The Table I harness (manipopt.bench wraps it).");
  b.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (Method method : bench::AllMethods()) names.emplace_back(bench::ToString(method));
        return names;
      },
      "Table I's methods by name, in its order.");
  b.def(
      "defaults",
      [] {
        const bench::BenchmarkOptions d;
        py::dict out;
        out["problems"] = d.problems;
        out["seed"] = d.seed;
        out["goal"] = py::make_tuple(d.goal.x(), d.goal.y(), d.goal.z());
        out["inits"] = d.inits;
        out["interpolated_per_interval"] = d.interpolated_per_interval;
        out["jobs"] = d.jobs;
        return out;
      },
      "The harness's defaults (manipopt-bench's), by table1's argument names.");
  b.def(
      "random_starts",
      [](const RobotHandle& robot, const py::handle& goal, int count, std::uint64_t seed) {
        const ConfigurationArray g = CheckVector(goal, 3, "goal");
        if (count < 1) throw Error("must be at least 1", "", "count");
        bench::StartSampling sampling;
        {
          py::gil_scoped_release release;
          sampling = bench::RandomFeasibleStarts(
              *robot.model, Eigen::Map<const Eigen::Vector3d>(g.row(0)), count, seed);
        }
        const int n = robot.model->num_joints();
        py::array_t<double> out(std::vector<py::ssize_t>{count, n});
        for (int i = 0; i < count; ++i) {
          Eigen::Map<Eigen::VectorXd>(out.mutable_data() + i * n, n) = sampling.starts[i];
        }
        return out;
      },
      py::arg("robot"), py::arg("goal"), py::arg("count"), py::arg("seed"));
  b.def(
      "table1",
      [](const std::string& urdf, const py::handle& goal, int problems, std::uint64_t seed,
         int inits, int interpolated, const std::vector<std::string>& overrides,
         const std::vector<std::string>& method_names, int jobs) {
        bench::BenchmarkOptions options =
            Options(urdf, goal, problems, seed, inits, interpolated, overrides);
        if (jobs < 1 || jobs > 256) throw Error("must be from 1 to 256", "", "jobs");
        options.jobs = jobs;
        const std::vector<Method> methods = Methods(method_names);
        std::vector<bench::Outcome> outcomes;
        std::vector<Eigen::VectorXd> starts;
        {
          py::gil_scoped_release release;
          const bench::BaseProblem base = bench::MakeBaseProblem(options, methods.front());
          starts =
              bench::RandomFeasibleStarts(*base.robot, options.goal, options.problems, options.seed)
                  .starts;
          outcomes = bench::RunBenchmark(options, methods, starts, nullptr);
        }
        py::list summary, rows;
        std::vector<bench::Summary> summaries;
        for (Method method : methods) {
          std::vector<bench::Outcome> mine;
          for (const bench::Outcome& o : outcomes) {
            if (o.method == method) mine.push_back(o);
          }
          summaries.push_back(bench::Summarise(method, mine));
          summary.append(SummaryDict(summaries.back()));
        }
        for (const bench::Outcome& o : outcomes) rows.append(OutcomeDict(o));
        std::ostringstream markdown, csv;
        bench::WriteMarkdownTable(summaries, markdown);
        bench::WriteSummaryCsv(summaries, csv);
        py::dict out;
        out["summary"] = summary;
        out["outcomes"] = rows;
        out["markdown"] = markdown.str();
        out["csv"] = csv.str();
        return out;
      },
      py::arg("urdf"), py::arg("goal"), py::arg("problems"), py::arg("seed"), py::arg("inits"),
      py::arg("interpolated_per_interval"), py::arg("overrides"), py::arg("methods"),
      py::arg("jobs") = 1);
}

}  // namespace manipopt::python
