// libFuzzer target: the mesh (assimp), point-cloud and tip-path readers, and what is made of
// their output.
#include "fuzz/fuzz_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  manipopt::fuzz::LoadGeometryFile(data, size);
  return 0;
}
