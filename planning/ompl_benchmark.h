// OMPL's own benchmarking (ompl::tools::Benchmark) over our checker: its log
// is what OMPL's ompl_benchmark_statistics.py turns into a database for
// Planner Arena.
#pragma once

#include <string>
#include <vector>

#include "planning/ompl_planner.h"
#include "planning/planner.h"
#include "planning/state_validity.h"

namespace volohm::planning {

struct OmplBenchmarkOptions {
  int runs = 10;  // per planner, >= 1
  std::string experiment = "volohm";
  // Print OMPL's progress bar on stdout.
  bool display_progress = false;
  void Validate() const;
};

// Runs every planner of `planners` (A* is not an OMPL planner and is refused)
// `runs` times on `request`, each run limited by `base.time_limit`, and writes
// the log to `log_path` (atomically). Bounds, space, motion resolution and
// range come from `base`.
void RunOmplBenchmark(const StateValidityChecker& checker,
                      const OmplPlannerOptions& base,
                      const std::vector<PlannerKind>& planners,
                      const PlanRequest& request,
                      const OmplBenchmarkOptions& options,
                      const std::string& log_path);

}  // namespace volohm::planning
