// One OMPL search, for the planner in the plane (OmplPlanner) and in flight
// (OmplPlanner3d): the space, the seeded planner and simplifier, the budget
// and the path. Internal to planning/: included from .cc files only.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "planning/internal/ompl_setup.h"

namespace volohm::planning::internal {

struct OmplSearch {
  PlannerKind planner = PlannerKind::kRrtConnect;
  SpaceLayout layout;
  Position bounds_min, bounds_max;  // the sampled box, metres
  double time_limit = 1.0;          // wall seconds, from `start_time`
  long max_iterations = 0;          // 0: none
  double motion_resolution = 0.05;  // metres between checked states
  double range = 0;                 // metres; 0: OMPL's default
  bool simplify = true;
};

struct OmplFound {
  PlanStatus status = PlanStatus::kNoSolution;  // exact, approximate or none
  std::vector<Position> path;
  long iterations = 0;
};

// Searches from `start` to `goal` (both valid) with every state checked by
// `valid`; `seed` seeds every generator of the call.
OmplFound SearchWithOmpl(const OmplSearch& search, uint64_t seed,
                         const Position& start, const Position& goal,
                         const std::function<bool(const Position&)>& valid,
                         std::chrono::steady_clock::time_point start_time);

}  // namespace volohm::planning::internal
