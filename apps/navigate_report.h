// What `volohm navigate` prints and writes: the timeline, the recovery table,
// summary.json, trajectory.csv, episodes.csv and the pictures.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "navigation/run_navigation.h"

namespace volohm::apps {

std::string FormatNavigateReport(const navigation::NavResult& result);
nlohmann::json NavigateSummaryJson(const navigation::NavResult& result);
// summary.json, trajectory.csv, episodes.csv, report.md, map.png and (with
// gnuplot) traces.png into `dir`; returns the files written.
std::vector<std::string> WriteNavigateOutputs(
    const std::string& dir, const navigation::NavResult& result);

}  // namespace volohm::apps
