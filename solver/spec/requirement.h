// What checking one requirement (requirements.* in the config) gives: its name, whether it is
// met, and the figures that say so. Every plan's report lists them (solver/report.h).
#pragma once

#include <string>

namespace manipopt {

/// A hard requirement on the result; any unmet one makes `manipopt solve` exit with 1.
struct Requirement {
  std::string name;
  bool met = false;
  std::string detail;
};

}  // namespace manipopt
