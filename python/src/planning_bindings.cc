// Problems, plans and results: manipopt._manipopt's LoadedProblem, Trajectory, Result, plan and
// plan_many. Planning releases the GIL; plan_many runs its problems on worker threads.
#include <atomic>
#include <exception>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <manipopt/core/error.h>
#include <manipopt/core/trajectory.h>
#include <manipopt/kinematics/robot_cache.h>
#include <manipopt/solver/io/output_writers.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>
#include <manipopt/solver/spec/config_schema.h>

#include "arrays.h"
#include "bindings.h"

namespace manipopt::python {
namespace {

// A loaded problem with its Planner, made once (the collision scene: obstacle tree, meshes) and
// shared by every plan of it; Plan() is const, so threads may plan it at once.
struct ProblemHandle {
  LoadedProblem loaded;
  std::shared_ptr<const Planner> planner;
  /// From a dict: its text is ours, not the user's, so errors name no line of it.
  bool text_is_internal = false;

  ProblemHandle(LoadedProblem problem, bool internal_text)
      : loaded(std::move(problem)), text_is_internal(internal_text) {
    try {
      planner = std::make_shared<const Planner>(loaded.spec, loaded.robot, loaded.geometry);
    } catch (const Error& e) {
      throw Locate(e);
    }
  }

  Error Locate(const Error& e) const {
    if (!text_is_internal) return LocateError(loaded, e);
    if (e.file().empty() && !e.key().empty()) return Error(e.message(), loaded.source, e.key());
    return WithoutLine(e, loaded.source);
  }

  /// `e` without a line when it is about `source` (other files, e.g. a URDF, keep theirs).
  static Error WithoutLine(const Error& e, const std::string& source) {
    if (e.file() != source) return e;
    return Error(e.message(), e.file(), e.key(), 0);
  }
};

struct ResultHandle {
  PlanResult result;
  std::shared_ptr<const RobotModel> robot;
  std::shared_ptr<const RobotGeometry> geometry;
  std::string title;
  ProblemSpec spec;  ///< the plan's (the viewer draws its obstacles and limits)
};

// A YAML scalar as Python reads it: null, bool, int, float, else the string.
py::object ScalarToPython(const YAML::Node& node) {
  const std::string& text = node.Scalar();
  if (node.Tag() == "!") return py::str(text);  // quoted
  bool flag;
  long long integer;
  double number;
  if (YAML::convert<bool>::decode(node, flag)) return py::bool_(flag);
  if (text.find_first_of(".eEnN") == std::string::npos &&
      YAML::convert<long long>::decode(node, integer)) {
    return py::int_(integer);
  }
  if (YAML::convert<double>::decode(node, number)) return py::float_(number);
  return py::str(text);
}

py::object YamlToPython(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict out;
      for (const auto& item : node) out[py::str(item.first.Scalar())] = YamlToPython(item.second);
      return std::move(out);
    }
    case YAML::NodeType::Sequence: {
      py::list out;
      for (const auto& item : node) out.append(YamlToPython(item));
      return std::move(out);
    }
    case YAML::NodeType::Scalar:
      return ScalarToPython(node);
    default:
      return py::none();
  }
}

py::object ParseYaml(const std::string& text, const std::string& source) {
  try {
    return YamlToPython(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw Error(e.msg, source, "", e.mark.line + 1);
  }
}

// (rows, n) from n-vectors (VectorXd or the fixed-capacity JointVector).
template <typename Vector>
py::array_t<double> RowsOf(const std::vector<Vector>& rows, int n) {
  py::array_t<double> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(rows.size()), n});
  for (size_t i = 0; i < rows.size(); ++i) {
    Eigen::Map<Eigen::VectorXd>(out.mutable_data() + i * n, n) = rows[i];
  }
  return out;
}

py::array_t<double> Values(const std::vector<double>& values) {
  return ToArray(Eigen::Map<const Eigen::VectorXd>(values.data(), values.size()));
}

py::dict SamplesDict(const DenseSamples& s, int n) {
  py::dict out;
  out["t"] = Values(s.times);
  out["q"] = RowsOf(s.positions, n);
  out["qd"] = RowsOf(s.velocities, n);
  out["qdd"] = RowsOf(s.accelerations, n);
  out["manipulability"] = Values(s.manipulability);
  out["sigma_min"] = Values(s.sigma_min);
  out["joint_speed_for_tip"] = Values(s.joint_speed_for_tip);
  out["clearance"] = Values(s.clearance);
  return out;
}

py::tuple Sample(const Trajectory& trajectory, const py::handle& times_in) {
  if (trajectory.num_support_states() == 0) throw Error("the trajectory is empty", "", "times");
  const int n = trajectory.num_joints();
  const bool scalar = py::isinstance<py::float_>(times_in) || py::isinstance<py::int_>(times_in);
  py::list wrapped;
  if (scalar) wrapped.append(times_in);
  const py::handle source = scalar ? py::handle(wrapped) : times_in;
  const ConfigurationArray times = [&] {
    py::array_t<double> a = py::array_t<double, py::array::forcecast>::ensure(source);
    if (!a || a.ndim() != 1) throw Error("expected a time or a 1-D array of times", "", "times");
    return CheckVector(source, static_cast<int>(a.shape(0)), "times");
  }();
  const py::ssize_t count = times.columns;
  std::vector<py::ssize_t> shape =
      scalar ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{count, n};
  py::array_t<double> q(shape), qd(shape), qdd(shape);
  {
    double *q_out = q.mutable_data(), *qd_out = qd.mutable_data(), *qdd_out = qdd.mutable_data();
    py::gil_scoped_release release;
    Eigen::VectorXd position(n), velocity(n), acceleration(n);
    for (py::ssize_t i = 0; i < count; ++i) {
      trajectory.Evaluate(times.row(0)[i], &position, &velocity, &acceleration);
      Eigen::Map<Eigen::VectorXd>(q_out + i * n, n) = position;
      Eigen::Map<Eigen::VectorXd>(qd_out + i * n, n) = velocity;
      Eigen::Map<Eigen::VectorXd>(qdd_out + i * n, n) = acceleration;
    }
  }
  return py::make_tuple(q, qd, qdd);
}

Trajectory MakeTrajectory(const py::handle& times_in, const py::handle& positions_in,
                          const py::handle& velocities_in) {
  py::array_t<double> t = py::array_t<double, py::array::forcecast>::ensure(times_in);
  if (!t || t.ndim() != 1) throw Error("expected a 1-D array of times", "", "times");
  const int count = static_cast<int>(t.shape(0));
  const ConfigurationArray times = CheckVector(times_in, count, "times");
  py::array_t<double> p = py::array_t<double, py::array::forcecast>::ensure(positions_in);
  if (!p || p.ndim() != 2 || p.shape(0) != count) {
    throw Error("expected shape (" + std::to_string(count) + ", n)", "", "positions");
  }
  const int n = static_cast<int>(p.shape(1));
  const ConfigurationArray positions = CheckConfigurations(positions_in, n, "positions");
  const ConfigurationArray velocities = CheckConfigurations(velocities_in, n, "velocities");
  if (positions.count != count || velocities.count != count) {
    throw Error("positions and velocities need one row per time", "", "velocities");
  }
  std::vector<double> ts(times.row(0), times.row(0) + count);
  std::vector<Eigen::VectorXd> ps, vs;
  for (int i = 0; i < count; ++i) {
    ps.emplace_back(Eigen::Map<const Eigen::VectorXd>(positions.row(i), n));
    vs.emplace_back(Eigen::Map<const Eigen::VectorXd>(velocities.row(i), n));
  }
  return Trajectory(std::move(ts), std::move(ps), std::move(vs));
}

py::object ReportDict(const Report& report) {
  std::ostringstream json;
  WriteReportJson(report, json);
  return py::module_::import("json").attr("loads")(json.str());
}

PlanResult PlanOne(const ProblemHandle& problem, const Trajectory* initial) {
  try {
    return initial ? problem.planner->Plan(*initial) : problem.planner->Plan();
  } catch (const Error& e) {
    throw problem.Locate(e);
  }
}

// The chart title manipopt solve gives, so that write() produces the CLI's files.
ResultHandle MakeResult(const ProblemHandle& handle, PlanResult result) {
  const LoadedProblem& problem = handle.loaded;
  std::string title = ChartTitle(problem.source, result.report);
  return ResultHandle{std::move(result), problem.robot, problem.geometry, std::move(title),
                      problem.spec};
}

// manipopt.Trajectory: a plan's support states, sampled at any times.
void BindTrajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", R"doc(
A continuous-time trajectory: support states [θ; θ̇] at increasing times, queried at any time
by the GP's cubic Hermite interpolation.)doc")
      .def(py::init(&MakeTrajectory), py::arg("times"), py::arg("positions"), py::arg("velocities"),
           "From support times (S,), positions (S, n) and velocities (S, n).")
      .def("sample", &Sample, py::arg("times"),
           "(q, qd, qdd) at the given times: (N, n) arrays each, or (n,) for one time.")
      .def_property_readonly(
          "duration", [](const Trajectory& t) { return t.end_time() - t.start_time(); },
          "End time minus start time [s].")
      .def_property_readonly("start_time", &Trajectory::start_time, "First support time [s].")
      .def_property_readonly("end_time", &Trajectory::end_time, "Last support time [s].")
      .def_property_readonly("dof", &Trajectory::num_joints, "Number of joints.")
      .def_property_readonly("num_support_states", &Trajectory::num_support_states,
                             "Number of support states S.")
      .def_property_readonly(
          "support_states",
          [](const Trajectory& t) {
            return py::make_tuple(Values(t.times()), RowsOf(t.positions(), t.num_joints()),
                                  RowsOf(t.velocities(), t.num_joints()));
          },
          "(times (S,), positions (S, n), velocities (S, n)).")
      .def_property_readonly(
          "times", [](const Trajectory& t) { return Values(t.times()); }, "Support times (S,).")
      .def_property_readonly(
          "positions", [](const Trajectory& t) { return RowsOf(t.positions(), t.num_joints()); },
          "Support positions (S, n).")
      .def_property_readonly(
          "velocities", [](const Trajectory& t) { return RowsOf(t.velocities(), t.num_joints()); },
          "Support velocities (S, n).")
      .def("__repr__", [](const Trajectory& t) {
        return "<manipopt.Trajectory: " + std::to_string(t.num_support_states()) +
               " support states, " + std::to_string(t.num_joints()) + " joints, " +
               std::to_string(t.end_time() - t.start_time()) + " s>";
      });
}

// manipopt._manipopt.LoadedProblem: a validated problem with its robot.
void BindLoadedProblem(py::module_& m) {
  py::class_<ProblemHandle>(m, "LoadedProblem", "A validated problem, its robot and planner.")
      .def_static(
          "from_yaml",
          [](const std::string& path, const std::vector<std::string>& overrides,
             const std::vector<std::string>& package_paths) {
            return ProblemHandle(LoadProblem(path, overrides, package_paths), false);
          },
          py::arg("path"), py::arg("overrides"), py::arg("package_paths"))
      .def_static(
          "from_text",
          [](const std::string& text, const std::string& source, const std::string& base_dir,
             const std::vector<std::string>& overrides,
             const std::vector<std::string>& package_paths, bool text_is_internal) {
            try {
              return ProblemHandle(
                  LoadProblemFromString(text, source, base_dir, overrides, package_paths),
                  text_is_internal);
            } catch (const Error& e) {
              if (text_is_internal) throw ProblemHandle::WithoutLine(e, source);
              throw;
            }
          },
          py::arg("text"), py::arg("source"), py::arg("base_dir"), py::arg("overrides"),
          py::arg("package_paths"), py::arg("text_is_internal"))
      .def_property_readonly("robot",
                             [](const ProblemHandle& p) {
                               return RobotHandle{p.loaded.robot, p.loaded.geometry};
                             })
      .def_property_readonly("source", [](const ProblemHandle& p) { return p.loaded.source; })
      .def_property_readonly(
          "support_states",
          [](const ProblemHandle& p) { return p.loaded.spec.trajectory.support_states; })
      .def_property_readonly("warnings", [](const ProblemHandle& p) {
        return p.loaded.spec.Warnings(*p.loaded.robot);
      });
}

// manipopt.Result: a plan's trajectories, samples and report.
void BindResult(py::module_& m) {
  py::class_<ResultHandle>(m, "Result", R"doc(
A plan: its report (the keys of report.json), the optimised and initial trajectories, their
dense samples, and write() for the CLI's output files.)doc")
      .def_property_readonly(
          "report", [](const ResultHandle& r) { return ReportDict(r.result.report); },
          "report.json as a dict.")
      .def_property_readonly(
          "status",
          [](const ResultHandle& r) { return std::string(ToString(r.result.report.status)); },
          "solved, not_converged, requirements_not_met or failed.")
      .def_property_readonly(
          "ok", [](const ResultHandle& r) { return r.result.report.status == PlanStatus::kSolved; },
          "True when every requirement is met (status 'solved'): safe to send.")
      .def_property_readonly(
          "trajectory", [](const ResultHandle& r) { return r.result.optimized; },
          "The optimised (and, if needed, retimed) trajectory.")
      .def_property_readonly(
          "initial_trajectory", [](const ResultHandle& r) { return r.result.initial; },
          "The initial trajectory the solver started from.")
      .def_property_readonly(
          "samples",
          [](const ResultHandle& r) {
            return SamplesDict(r.result.optimized_samples, r.robot->num_joints());
          },
          "The optimised trajectory every output.dt: t, q, qd, qdd, manipulability, sigma_min, "
          "joint_speed_for_tip and clearance (empty without obstacles), as arrays.")
      .def_property_readonly(
          "initial_samples",
          [](const ResultHandle& r) {
            return SamplesDict(r.result.initial_samples, r.robot->num_joints());
          },
          "The same for the initial trajectory.")
      .def_property_readonly(
          "joint_names", [](const ResultHandle& r) { return r.robot->joint_names(); },
          "The robot's moving joints: the columns of the q, qd and qdd arrays.")
      .def(
          "write",
          [](const ResultHandle& r, const py::object& out_dir_in, const py::object& title) {
            const std::string out_dir = PathArgument(out_dir_in, "out_dir");
            const std::string text = title.is_none() ? r.title : TextArgument(title, "title");
            py::gil_scoped_release release;
            WriteOutputs(r.result, r.spec, *r.robot, *r.geometry, text, out_dir);
          },
          py::arg("out_dir"), py::arg("title") = py::none(),
          "Writes trajectory.csv, trajectory.json, report.json, manipulability.svg and, unless "
          "the config sets output.viewer: false, scene.json and viewer.html into out_dir "
          "(created if missing), as manipopt solve does.")
      .def("__repr__", [](const ResultHandle& r) {
        const Report& report = r.result.report;
        return "<manipopt.Result " + std::string(ToString(report.status)) + ": " +
               std::to_string(report.iterations) + " iterations, m avg " +
               std::to_string(report.manipulability_optimized.avg) + ">";
      });
}

// _plan and _plan_many, the GIL released while planning.
void BindPlanFunctions(py::module_& m) {
  m.def(
      "_plan",
      [](const ProblemHandle& problem, const Trajectory* initial) {
        PlanResult result;
        {
          py::gil_scoped_release release;
          result = PlanOne(problem, initial);
        }
        return MakeResult(problem, std::move(result));
      },
      py::arg("problem"), py::arg("initial") = py::none());

  m.def(
      "_plan_many",
      [](const std::vector<const ProblemHandle*>& problems, int threads) {
        const int count = static_cast<int>(problems.size());
        std::vector<PlanResult> results(count);
        std::vector<std::exception_ptr> errors(count);
        {
          py::gil_scoped_release release;
          std::atomic<int> next{0};
          auto work = [&] {
            for (int i = next++; i < count; i = next++) {
              try {
                results[i] = PlanOne(*problems[i], nullptr);
              } catch (...) {
                errors[i] = std::current_exception();
              }
            }
          };
          std::vector<std::thread> pool;
          for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(work);
          work();
          for (std::thread& thread : pool) thread.join();
        }
        for (int i = 0; i < count; ++i) {
          if (errors[i]) std::rethrow_exception(errors[i]);
        }
        std::vector<ResultHandle> out;
        for (int i = 0; i < count; ++i)
          out.push_back(MakeResult(*problems[i], std::move(results[i])));
        return out;
      },
      py::arg("problems"), py::arg("threads"));
}

// The config's YAML, schema, overrides and robot cache, for manipopt.Problem.
void BindConfigHelpers(py::module_& m) {
  m.def("_parse_yaml", &ParseYaml, py::arg("text"), py::arg("source"),
        "The YAML text as Python values, scalars read as the loader reads them.");

  m.def(
      "_config_schema",
      [] {
        py::list out;
        const py::object loads = py::module_::import("json").attr("loads");
        for (const ConfigKey& key : ConfigSchema()) {
          if (key.kind == ConfigKey::Kind::kSameAs) continue;
          out.append(py::make_tuple(key.path, key.default_text, key.doc,
                                    key.kind == ConfigKey::Kind::kSection, loads(key.value_json)));
        }
        return out;
      },
      "(path, default text, doc, is_section, default value) for every key of the config "
      "schema; the value is the default-constructed spec's (None where it is not a plain "
      "value).");
  m.def(
      "_config_tree",
      [](const std::string& text, const std::string& source,
         const std::vector<std::string>& overrides) {
        return ParseYaml(ApplyOverrides(text, source, overrides), source);
      },
      py::arg("text"), py::arg("source"), py::arg("overrides"),
      "The config as Python values with the overrides applied as the loader applies them.");
  m.def("_robot_load_count", &RobotLoadCount,
        "How many robot models were read from their URDF in this process (the rest were shared).");
  m.def("_geometry_load_count", &GeometryLoadCount,
        "How many robot geometries were read (meshes loaded and fitted) in this process.");
  m.def("_allowed_keys", &AllowedKeys, py::arg("section"));
}

}  // namespace

void BindPlanning(py::module_& m) {
  BindTrajectory(m);
  BindLoadedProblem(m);
  BindResult(m);
  BindPlanFunctions(m);
  BindConfigHelpers(m);
}

}  // namespace manipopt::python
