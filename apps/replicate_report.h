// The files of `volohm replicate --out DIR`.
#pragma once

#include <string>

#include "experiments/replicate/replicate_experiment.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::apps {

// Writes summary.json, trials.csv, episodes.csv, report.md and the plots into
// `dir`. Returns the names of the plots that gnuplot rendered (empty without
// gnuplot).
std::vector<std::string> WriteReplicateOutputs(
    const std::string& dir, const replicate::ReplicateResult& result,
    const replicate::ReplicateSummary& summary);

}  // namespace volohm::apps
