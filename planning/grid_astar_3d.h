// Grid A* in three dimensions: the reference optimum for flight over a
// layered grid of cells (core::Grid3). 26-connected with costs 1, sqrt(2) and
// sqrt(3) and no corner cutting (every cell of a move's bounding box must be
// free: the 3D form of the Moving AI rule), or 6-connected.
#pragma once

#include <vector>

#include "core/grid3.h"

namespace volohm::planning {

enum class Connectivity3d { kSix, kTwentySix };

struct GridPath3dResult {
  bool found = false;
  double length = 0;  // path cost in cells; 0 when start == goal
  std::vector<core::Cell3>
      path;             // start to goal inclusive; empty when not found
  long expansions = 0;  // nodes taken off the open list
};

// Shortest path on `blocked` (non-zero = blocked). A start or goal that is
// blocked or outside the grid gives found = false.
GridPath3dResult GridAStar3d(
    const core::Grid3<uint8_t>& blocked, core::Cell3 start, core::Cell3 goal,
    Connectivity3d connectivity = Connectivity3d::kTwentySix);

}  // namespace volohm::planning
