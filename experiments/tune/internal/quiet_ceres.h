// Ceres logs through glog to stderr, for example "Covariance matrix is near
// rank deficient" for every flat trace. The fits report such cases in their
// results, so those lines would only interleave with the progress bar.
// Internal to experiments/tune/ (the files that call Ceres).
#pragma once

namespace volohm::tune::internal {

// Raises glog's threshold to FATAL, once per process; safe from any thread.
void QuietCeresLogging();

}  // namespace volohm::tune::internal
