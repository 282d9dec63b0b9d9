// What `volohm replicate` shows and writes: the terminal report, and the files
// of `--out DIR`.
#pragma once

#include <string>

#include "learning/replicate_experiment.h"
#include "learning/replicate_summary.h"

namespace volohm::apps {

// The side-by-side table, the comparisons and the claim verdicts.
std::string FormatReplicateReport(const learning::ReplicateResult& result,
                                  const learning::ReplicateSummary& summary);

// Writes summary.json, trials.csv, episodes.csv, report.md and the plots into
// `dir`. Returns the names of the plots that gnuplot rendered (empty without
// gnuplot).
std::vector<std::string> WriteReplicateOutputs(
    const std::string& dir, const learning::ReplicateResult& result,
    const learning::ReplicateSummary& summary);

}  // namespace volohm::apps
