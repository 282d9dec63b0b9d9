// One OMPL search, for the planner in the plane (OmplPlanner) and in flight
// (OmplPlanner3d): the space, the seeded planner and simplifier, the budget
// and the path. Internal to planning/: included from .cc files only.
#pragma once

#include <atomic>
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

// The search of a planner's options (OmplPlannerOptions, OmplPlanner3dOptions:
// the same fields) in `layout`.
template <class Options>
OmplSearch SearchOf(const Options& options, SpaceLayout layout) {
  OmplSearch search;
  search.planner = options.planner;
  search.layout = layout;
  search.bounds_min = options.bounds_min;
  search.bounds_max = options.bounds_max;
  search.time_limit = options.time_limit;
  search.max_iterations = options.max_iterations;
  search.motion_resolution = options.motion_resolution;
  search.range = options.range;
  search.simplify = options.simplify;
  return search;
}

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

// The checks every OMPL planner's options pass: the planner is OMPL's, the
// box is finite and not empty, the budget and resolutions are sound. Throws
// InputError naming the value.
void ValidateSearch(const OmplSearch& search);

// A whole Plan() call for points of type Point (Vector2d or Vector3d) and
// results of type Result (PlanResult or PlanResult3d): start and goal checked
// (inside the box and valid by `is_valid`), the search, the path, its length,
// the counts and the wall time. `next_seed` is called once a search begins
// (not for an invalid start or goal).
template <class Result, class Point>
Result PlanThroughOmpl(const OmplSearch& search,
                       const std::function<uint64_t()>& next_seed,
                       const Point& start, const Point& goal,
                       const std::function<bool(const Point&)>& is_valid) {
  const auto t0 = std::chrono::steady_clock::now();
  Result result;
  result.stats.repeatable = IsRepeatable(search.planner);
  std::atomic<long> checks{0};
  const auto valid = [&](const Point& p) {
    ++checks;
    return InsideBox(search.bounds_min, search.bounds_max, p) && is_valid(p);
  };
  if (!valid(start)) {
    result.status = PlanStatus::kInvalidStart;
  } else if (!valid(goal)) {
    result.status = PlanStatus::kInvalidGoal;
  } else {
    const OmplFound found = SearchWithOmpl(
        search, next_seed(), start, goal,
        [&](const Position& p) { return valid(Point(p)); }, t0);
    result.status = found.status;
    result.stats.iterations = found.iterations;
    for (const Position& p : found.path) result.path.push_back(Point(p));
  }
  result.stats.validity_checks = checks;
  result.length = PathLength(result.path);
  result.stats.plan_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - t0)
                             .count();
  return result;
}

}  // namespace volohm::planning::internal
