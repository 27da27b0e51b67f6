// libFuzzer target: the YAML config loader (parse, --set-free load, robot, validation).
#include "fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  manipopt::fuzz::LoadConfig(data, size, MANIPOPT_SOURCE_DIR "/configs/robots");
  return 0;
}
