// Grid A*: the exact optimum that planner paths and learner routes are measured
// against. 8-connected with octile costs (diagonal sqrt(2)) and no corner
// cutting, the Moving AI convention; 4-connected as an option. Cells are (row,
// col) = (y, x).
#pragma once

#include <vector>

#include "core/grid.h"

namespace volohm::planning {

enum class Connectivity { kFour, kEight };

struct GridPathResult {
  bool found = false;
  double length = 0;  // path cost; 0 when start == goal
  std::vector<core::Cell>
      path;             // start to goal inclusive; empty when not found
  long expansions = 0;  // nodes taken off the open list
};

// Shortest path on `blocked` (non-zero = blocked). A start or goal that is
// blocked or outside the grid gives found = false.
GridPathResult GridAStar(const core::Grid<uint8_t>& blocked, core::Cell start,
                         core::Cell goal,
                         Connectivity connectivity = Connectivity::kEight);

}  // namespace volohm::planning
