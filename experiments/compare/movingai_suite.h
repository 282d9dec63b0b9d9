// The `movingai` suite of `volohm compare`: navigation scenarios generated
// from a Moving AI benchmark map and its scenario file. The map is
// abstracted into cells of `cell_size` x `cell_size` map cells (a cell is an
// obstacle when more than half of its map cells are), so that a learner's
// state space stays tractable on 512 x 512 maps; each chosen problem's start
// and goal move to their cells, and an obstacle is dropped on the A* route
// between them at a seeded position that keeps the goal reachable, on the
// route ahead of where the planners stand when the world changes (the
// scenario's timing.route_fraction of this 4-connected A* route; their own
// routes, any-angle or 8-connected, run close to it but not on it): in the
// first third of that stretch (near), the middle one (mid) or the last (far),
// or each problem once per third (all); that is the scenarios' stratum. The
// learners meet the change from the start, where each episode begins. Problems
// whose start or goal lands in an obstacle cell, whose cells are not connected,
// or whose route is too short to block are passed over.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/compare/compare_runs.h"

namespace volohm::compare {

struct MovingAiSuiteOptions {
  std::string map;                // .map
  std::string scen;               // .scen of that map
  int problems = 10;              // spread evenly over the scenario file
  int cell_size = 16;             // map cells per abstract cell side, >= 1
  uint64_t seed = 1;              // where the obstacles go
  std::string change_at = "all";  // near, mid, far, or all three
  void Validate() const;
};

// Throws InputError naming the file (a .scen for another map among them).
std::vector<SuiteScenario> MovingAiScenarios(const MovingAiSuiteOptions& o);

}  // namespace volohm::compare
