// What `volohm navigate --out` writes for a flight scenario: summary.json,
// trajectory.csv (x, y, z) and episodes.csv.
#pragma once

#include <string>
#include <vector>

#include "navigation/run_flight.h"

namespace volohm::apps {

// Returns the files written.
std::vector<std::string> WriteFlightOutputs(
    const std::string& dir, const navigation::FlightResult& result);

}  // namespace volohm::apps
