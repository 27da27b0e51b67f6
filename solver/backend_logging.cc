// Ceres logs through glog: its flags decide what reaches stderr.
#include <manipopt/solver/backend_logging.h>

#include <glog/logging.h>

namespace manipopt {

void SilenceBackendLogging() {
  FLAGS_minloglevel = google::GLOG_FATAL;
  FLAGS_stderrthreshold = google::GLOG_FATAL;
  FLAGS_logtostderr = false;
}

}  // namespace manipopt
