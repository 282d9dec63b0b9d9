// `volohm navigate --out`'s replay.html: the run to watch in a browser, one
// file with no network access. Per controller it plays the ground truth, the
// belief as it fills in, the robot, its route and subgoals, the change and
// each Om event, epsilon and the episode counter, with play, pause and a
// time slider. A flight's page shows the cubes in an orbit view (drag to
// turn it; top, side and isometric presets).
#pragma once

#include <string>

#include "navigation/run_flight.h"
#include "navigation/run_navigation.h"

namespace volohm::apps {

// The page with `result` in its data block (JSON; see ReplayJson).
std::string FormatReplay(const navigation::NavResult& result);

void WriteReplay(const std::string& path, const navigation::NavResult& result);

std::string FormatReplay(const navigation::FlightResult& result);

void WriteReplay(const std::string& path,
                 const navigation::FlightResult& result);

}  // namespace volohm::apps
