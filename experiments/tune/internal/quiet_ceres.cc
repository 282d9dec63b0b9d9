#include "experiments/tune/internal/quiet_ceres.h"

#include <glog/logging.h>

#include <mutex>

namespace volohm::tune::internal {

void QuietCeresLogging() {
  static std::once_flag once;
  std::call_once(once, [] { FLAGS_minloglevel = google::GLOG_FATAL; });
}

}  // namespace volohm::tune::internal
