// What `volohm compare --out DIR` writes besides its run store:
// summary.json, report.md, recovery_km.png (Kaplan-Meier curves: the share
// of runs not yet recovered against simulated time, per controller) and
// recovery_box.png (box plots of the time to recover).
#pragma once

#include <string>
#include <vector>

#include "learning/compare_summary.h"

namespace volohm::apps {

// Returns the names of the files written.
std::vector<std::string> WriteCompareOutputs(
    const std::string& dir, const learning::CompareSummary& summary);

}  // namespace volohm::apps
