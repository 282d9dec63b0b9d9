// The summary of a flight run (navigation/run_flight.h): the report
// `volohm navigate` prints for a flight scenario, and its summary.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "navigation/run_flight.h"

namespace volohm::navigation {

std::string FormatFlightReport(const FlightResult& result);
nlohmann::json FlightSummaryJson(const FlightResult& result);

}  // namespace volohm::navigation
