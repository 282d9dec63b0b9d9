// What `volohm plan` reports: the terminal tables and summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "planning/plan_run.h"

namespace volohm::planning {

// The terminal report (also the body of report.md).
std::string FormatPlanReport(const PlanRun& run);
// summary.json: command, schema, version, the map and its options, each
// planner's figures and every row.
nlohmann::json PlanSummaryJson(const PlanRun& run);

}  // namespace volohm::planning
