// The manipopt subcommands. Each returns the process exit code and throws manipopt::Error for
// invalid input (main() prints it and exits with 2).
#pragma once

#include <string>
#include <vector>

namespace manipopt::cli {

int RunInspect(const std::vector<std::string>& args);
int RunSolve(const std::vector<std::string>& args);
int RunValidate(const std::vector<std::string>& args);
int RunView(const std::vector<std::string>& args);
extern const char* const kInspectUsage;
extern const char* const kSolveUsage;
extern const char* const kValidateUsage;
extern const char* const kViewUsage;

}  // namespace manipopt::cli
