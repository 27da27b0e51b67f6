// Shared by the solver tests: bundled scenario paths and a report's requirements by name.
#pragma once

#include <stdexcept>
#include <string>

#include <manipopt/solver/planner.h>

namespace manipopt::test {

/// configs/scenarios/<name>.yaml of the source tree.
inline std::string ScenarioPath(const std::string& name) {
  return std::string(MANIPOPT_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

/// The requirement `name` of a report; throws if the report has none of that name.
inline const Requirement& FindRequirement(const Report& report, const std::string& name) {
  for (const Requirement& r : report.requirements) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no requirement " + name);
}

}  // namespace manipopt::test
