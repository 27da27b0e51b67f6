// Reading a whole input file (URDF, YAML) with the project's error conventions.
#pragma once

#include <string>

namespace manipopt {

/// \brief The contents of a regular file. Devices and FIFOs (/dev/zero, /dev/stdin) are refused:
/// they may never end. A UTF-8 byte-order mark is dropped; a UTF-16/32 one is an error. Throws
/// manipopt::Error "cannot read <what> file" naming the path.
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace manipopt
