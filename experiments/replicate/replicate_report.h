// What `volohm replicate` prints (also the body of its report.md): the
// run, the side-by-side table with the paper's figures, the comparisons and
// the claim verdicts.
#pragma once

#include <string>

#include "experiments/replicate/replicate_experiment.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::replicate {

std::string FormatReplicateReport(const ReplicateResult& result,
                                  const ReplicateSummary& summary);

}  // namespace volohm::replicate
