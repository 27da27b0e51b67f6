// Version: MANIPOPT_VERSION comes from CMake (target_compile_definitions).
#include <manipopt/core/version.h>

namespace manipopt {

const char* Version() { return MANIPOPT_VERSION; }

}  // namespace manipopt
