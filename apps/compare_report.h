// What `volohm compare --out DIR` writes besides its run store. Navigation
// suites:
// summary.json, report.md, recovery_km.png (Kaplan-Meier curves: the share
// of runs not yet recovered against simulated time, per controller) and
// recovery_box.png (box plots of the time to recover).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/compare/compare_summary.h"
#include "experiments/compare/sutton_barto_suite.h"

namespace volohm::apps {

// Returns the names of the files written.
// `config` (the sweep's manifest) goes into summary.json as it is.
std::vector<std::string> WriteCompareOutputs(
    const std::string& dir, const compare::CompareSummary& summary,
    const nlohmann::json& config);

// The sutton-barto suite: summary.json, report.md and, per maze,
// cumulative_<maze>.png (mean cumulative reward against steps, the change
// marked), the shape of the book's figures 8.4 and 8.5.
std::vector<std::string> WriteSuttonBartoOutputs(
    const std::string& dir, const compare::SuttonBartoSummary& summary,
    const nlohmann::json& config);

}  // namespace volohm::apps
