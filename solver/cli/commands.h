// The manipopt subcommands. Each returns the process exit code and throws manipopt::Error for
// invalid input (main() prints it and exits with 2).
#pragma once

#include <string>
#include <vector>

namespace manipopt::cli {

int RunInspect(const std::vector<std::string>& args);
extern const char* const kInspectUsage;

}  // namespace manipopt::cli
