// The manipopt command-line tool: a thin layer over the library. Invalid input of any kind ends
// in one line on stderr and exit code 2; nothing reaches a crash.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <manipopt/core/error.h>
#include <manipopt/core/version.h>
#include <manipopt/solver/backend_logging.h>
#include <manipopt/solver/cli/arguments.h>
#include <manipopt/solver/cli/commands.h>
#include <manipopt/solver/planner.h>
#include <manipopt/solver/spec/config_schema.h>

namespace {

constexpr const char* kUsage =
    "usage: manipopt <command> [options]\n"
    "       manipopt --version | help\n"
    "commands:\n"
    "  solve     plan a trajectory from a YAML config and write the results\n"
    "  validate  check a YAML config without solving\n"
    "  inspect   kinematics and manipulability of robot configurations\n"
    "  view      rewrite the 3-D viewer (viewer.html) of a solve's output folder\n"
    "  keys      every config key with its default and meaning (a Markdown table)\n"
    "exit codes: 0 done (solve: every requirement met), 1 a requirement not met, 2 invalid\n"
    "input, 3 internal error.\n"
    "run 'manipopt <command> --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
  manipopt::SilenceBackendLogging();  // stderr carries our one-line errors, nothing else
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? std::cerr : std::cout) << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "manipopt " << manipopt::Version() << '\n';
    return 0;
  }
  if (args[0] == "keys") {
    std::cout << manipopt::ConfigKeyTable();
    return 0;
  }
  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  try {
    if (command == "inspect") return manipopt::cli::RunInspect(rest);
    if (command == "solve") return manipopt::cli::RunSolve(rest);
    if (command == "validate") return manipopt::cli::RunValidate(rest);
    if (command == "view") return manipopt::cli::RunView(rest);
    throw manipopt::Error("unknown command '" + command + "' (see manipopt --help)");
  } catch (const manipopt::Error& e) {
    std::cerr << "manipopt " << command << ": " << manipopt::cli::InCommandLineTerms(e).what()
              << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "manipopt " << command << ": internal error: " << e.what() << '\n';
    return 3;
  }
}
