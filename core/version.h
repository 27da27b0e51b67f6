// The library's version, from the CMake project version.
#pragma once

namespace manipopt {

/// "MAJOR.MINOR.PATCH", as CMake's project(VERSION) gives it.
const char* Version();

}  // namespace manipopt
