// Output files written whole or not at all, and text made safe for SVG and XML: what every
// writer of the outputs and charts shares.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace manipopt {

/// \brief Writes `path` whole or not at all: into a temporary file in the same folder, renamed
/// over `path` (atomic on POSIX), so that a reader, a concurrent run or a full disk never sees
/// half a file. Throws manipopt::Error naming `path` if it cannot be written.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Text safe inside SVG/XML elements and single-quoted attributes.
std::string XmlEscape(const std::string& text);

}  // namespace manipopt
