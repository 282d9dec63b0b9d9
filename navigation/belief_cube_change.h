// One cube of a flight's belief abstraction taking a new state: the log a
// replay draws the belief from (FlightWorld::belief_log, FlightResult).
#pragma once

#include "core/grid3.h"
#include "mapping/cell_change_logic.h"

namespace volohm::navigation {

// One cube of the belief's abstraction taking a new state, at a simulated
// time.
struct BeliefCubeChange {
  double time = 0;
  core::Cell3 cube;
  mapping::CellState state = mapping::CellState::kUnknown;
};

}  // namespace volohm::navigation
