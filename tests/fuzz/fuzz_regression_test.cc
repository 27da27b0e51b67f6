// Replays the fuzz seed corpus and every saved crash input (tests/fuzz/regressions/) through
// the fuzzers' entry points in the ordinary test build, so a fixed crash stays fixed.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_entry_points.h"

namespace manipopt {
namespace {

const std::filesystem::path kFuzzDir = std::filesystem::path(MANIPOPT_SOURCE_DIR) / "tests/fuzz";

std::vector<std::filesystem::path> Inputs(const std::string& kind) {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"corpus", "regressions"}) {
    const std::filesystem::path dir = kFuzzDir / folder / kind;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.is_regular_file()) files.push_back(entry.path());
    }
  }
  return files;
}

std::vector<uint8_t> Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST(FuzzRegressionTest, ConfigInputs) {
  const auto files = Inputs("config");
  EXPECT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<uint8_t> data = Read(file);
    fuzz::LoadConfig(data.data(), data.size(), MANIPOPT_SOURCE_DIR "/configs/robots");
  }
}

TEST(FuzzRegressionTest, UrdfInputs) {
  const auto files = Inputs("urdf");
  EXPECT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<uint8_t> data = Read(file);
    fuzz::LoadUrdf(data.data(), data.size());
  }
}

TEST(FuzzRegressionTest, GeometryFileInputs) {
  const auto files = Inputs("geometry");
  EXPECT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::vector<uint8_t> data = Read(file);
    fuzz::LoadGeometryFile(data.data(), data.size());
  }
}

}  // namespace
}  // namespace manipopt
