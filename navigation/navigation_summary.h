// What `volohm navigate` reports: the timeline of each controller's events,
// the recovery table and the compute profile as text, and summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "navigation/run_navigation.h"

namespace volohm::navigation {

// The terminal report (also the body of report.md).
std::string FormatNavigateReport(const NavResult& result);

// summary.json: command, schema, version, config, scenario, the optima,
// every event and each controller's figures and routes.
nlohmann::json NavigateSummaryJson(const NavResult& result);

}  // namespace volohm::navigation
