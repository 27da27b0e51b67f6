// The code paths the fuzzers drive, shared with the regression test that replays the corpus
// and every input a fuzzer ever crashed on. Each returns normally for any input: invalid input
// must end in manipopt::Error, which is caught here; anything else escapes and fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "kinematics/robot_model.h"
#include "solver/config_loader.h"

namespace manipopt::fuzz {

/// A config as YAML text; relative URDF paths resolve against `robots_dir`.
inline void LoadConfig(const uint8_t* data, size_t size, const std::string& robots_dir) {
  try {
    LoadProblemFromString(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml",
                          robots_dir);
  } catch (const Error&) {
  }
}

/// A URDF as XML text, with the default and with explicit base and tip links.
inline void LoadUrdf(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  for (const char* tip : {"", "tool0", "b"}) {
    try {
      RobotModel::FromUrdfString(xml, "", tip, "fuzz.urdf");
    } catch (const Error&) {
    }
  }
}

}  // namespace manipopt::fuzz
