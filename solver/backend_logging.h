// The backends' logging (Ceres through glog), kept off stderr.
#pragma once

namespace manipopt {

/// \brief Keeps the backends' own logging (Ceres through glog) off stderr: only fatal messages
/// pass. Process-wide (glog's flags are); the CLI and the benchmark harness call it at start-up,
/// an embedding application decides for itself.
void SilenceBackendLogging();

}  // namespace manipopt
