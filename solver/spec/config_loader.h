// YAML → ProblemSpec. Everything is checked: unknown keys, wrong types, out-of-range values,
// wrong vector lengths and missing files are manipopt::Error naming the file, the key path and
// the line. Relative paths are resolved against the YAML file's folder. docs/config.md lists
// every key.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/kinematics/robot_geometry.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/solver/spec/problem_spec.h>

namespace manipopt {

/// A validated spec together with the robot it was checked against.
struct LoadedProblem {
  ProblemSpec spec;
  std::shared_ptr<const RobotModel> robot;
  /// The robot's geometry, read as the spec asks (GeometryOptionsFor).
  std::shared_ptr<const RobotGeometry> geometry;
  /// Where the spec came from, so that an error found later (e.g. while planning: no inverse-
  /// kinematics solution for goal.end_effector) can name the file and line of its key.
  std::string source, yaml_text;
  std::vector<std::string> overrides;
};

/// \brief `error` with the config file and the line of its key filled in, when it names a key
/// of this config but no file (errors the planner raises); otherwise `error` unchanged.
Error LocateError(const LoadedProblem& problem, const Error& error);

/// What errors in an override ("key.path=value") name as their source (the CLI says --set).
inline constexpr char kOverrideSource[] = "override";

/// \brief The config text with `overrides` applied as LoadProblem applies them, as YAML text
/// (Python's Problem.config). Throws manipopt::Error for an override that cannot apply.
std::string ApplyOverrides(const std::string& yaml_text, const std::string& source,
                           const std::vector<std::string>& overrides);

/// \brief Reads, overrides, parses, loads the robot and validates.
/// \param[in] overrides "key.path=value" strings (the CLI's --set), applied before parsing;
/// value is YAML ("2e-4", "[0, 1.2, 0]", "auto"). List items are addressed by index
/// ("state_priors.0.index=4").
/// \param[in] package_paths folders searched for package:// URIs before robot.package_paths
/// (the CLI's --package-path; docs/own_robot.md).
LoadedProblem LoadProblem(const std::string& yaml_path,
                          const std::vector<std::string>& overrides = {},
                          const std::vector<std::string>& package_paths = {});

/// \brief The same from YAML text; `source` names it in errors and `base_dir` resolves
/// relative paths.
LoadedProblem LoadProblemFromString(const std::string& yaml_text, const std::string& source,
                                    const std::string& base_dir,
                                    const std::vector<std::string>& overrides = {},
                                    const std::vector<std::string>& package_paths = {});

}  // namespace manipopt
