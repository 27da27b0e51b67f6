// Runs the manipopt binary as a user would, capturing exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_support.h"

namespace manipopt {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

inline std::string TempPath(const std::string& name) { return test::ScratchPath(name); }

inline CliRun RunBinary(const std::string& binary, const std::string& arguments) {
  const std::string out = TempPath("stdout"), err = TempPath("stderr");
  const std::string command = binary + " " + arguments + " > " + out + " 2> " + err;
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = ReadAll(out);
  run.err = ReadAll(err);
  return run;
}

#ifdef MANIPOPT_CLI
inline CliRun Manipopt(const std::string& arguments) { return RunBinary(MANIPOPT_CLI, arguments); }
#endif

inline void ExpectUsageError(const CliRun& run, const std::string& fragment) {
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, ::testing::HasSubstr(fragment));
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_EQ(run.out, "");
}

}  // namespace manipopt
