// Shared by the solver tests: bundled scenario paths, a report's requirements by name, and
// the check that bad overrides are refused naming their key.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <manipopt/core/error.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_loader.h>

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

/// Loads the scenario at `path` with each {override, key} of `bad` in turn: each must be refused
/// with a manipopt::Error naming that key.
inline void ExpectEachOverrideRefused(const std::string& path,
                                      const std::vector<std::pair<std::string, std::string>>& bad) {
  for (const auto& [override_text, key] : bad) {
    try {
      LoadProblem(path, {override_text});
      ADD_FAILURE() << "accepted " << override_text;
    } catch (const Error& e) {
      EXPECT_EQ(e.key(), key) << override_text << ": " << e.what();
    }
  }
}

}  // namespace manipopt::test
