// What `volohm replicate` shows and writes: the terminal report, and the files
// of `--out DIR`.
#pragma once

#include <string>

#include "experiments/replicate/replicate_experiment.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::apps {

// The side-by-side table, the comparisons and the claim verdicts.
std::string FormatReplicateReport(const replicate::ReplicateResult& result,
                                  const replicate::ReplicateSummary& summary);

// Writes summary.json, trials.csv, episodes.csv, report.md and the plots into
// `dir`. Returns the names of the plots that gnuplot rendered (empty without
// gnuplot).
std::vector<std::string> WriteReplicateOutputs(
    const std::string& dir, const replicate::ReplicateResult& result,
    const replicate::ReplicateSummary& summary);

}  // namespace volohm::apps
