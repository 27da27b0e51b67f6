// libFuzzer target: URDF loading (urdfdom parse, chain extraction, validation).
#include "fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  manipopt::fuzz::LoadUrdf(data, size);
  return 0;
}
