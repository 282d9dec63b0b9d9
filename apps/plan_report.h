// What `volohm plan --out` writes: results.csv, paths.csv, summary.json,
// report.md and the picture of the map and paths (paths.png).
#pragma once

#include <string>

#include "planning/plan_run.h"

namespace volohm::apps {

void WritePlanOutputs(const std::string& dir, const planning::PlanRun& run);

}  // namespace volohm::apps
