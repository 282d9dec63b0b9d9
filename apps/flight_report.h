// What `volohm navigate --out` writes for a flight scenario: summary.json,
// trajectory.csv (x, y, z), episodes.csv, replay.html (the run in an orbit
// view: apps/navigate_replay.h), and top.png and side.png: a
// learner's belief at the end (else the planner's) from above (the frame's
// height) and from the side (along +y, through the slab the routes fly in and
// a cube either side), with every controller's route after the change.
#pragma once

#include <string>
#include <vector>

#include "navigation/run_flight.h"

namespace volohm::apps {

// Returns the files written.
std::vector<std::string> WriteFlightOutputs(
    const std::string& dir, const navigation::FlightResult& result);

// The routes' colours in the pictures: "planner blue, learner orange, ...".
std::string FlightPictureKey(const navigation::FlightResult& result);

}  // namespace volohm::apps
