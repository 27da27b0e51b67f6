// `manipopt view`: viewer.html again from the outputs of an earlier `manipopt solve`.
#include <filesystem>
#include <iostream>

#include <manipopt/core/error.h>
#include <manipopt/solver/cli/arguments.h>
#include <manipopt/solver/cli/commands.h>
#include <manipopt/solver/io/viewer_writer.h>

namespace manipopt::cli {

const char* const kViewUsage =
    "usage: manipopt view OUT_DIR\n"
    "  Rewrites OUT_DIR/viewer.html from the scene.json, report.json and trajectory.csv that\n"
    "  manipopt solve wrote there, and prints its path. The page is self-contained: open it in\n"
    "  a browser, offline; #t=SECONDS after its address opens it at that time (docs/viewer.md).\n";

int RunView(const std::vector<std::string>& argv) {
  const Arguments args(argv, {}, {"--help"});
  if (args.Has("--help")) {
    std::cout << kViewUsage;
    return 0;
  }
  if (args.positional().size() != 1) throw Error("give exactly one OUT_DIR");
  const std::string directory = args.positional()[0];
  if (!std::filesystem::is_directory(directory)) {
    throw Error("not a folder (give the --out folder of manipopt solve)", directory);
  }
  RewriteViewer(directory);
  std::cout << (std::filesystem::path(directory) / "viewer.html").string() << '\n';
  return 0;
}

}  // namespace manipopt::cli
