// `volohm plan` as one library call: the map (and the Moving AI scenario that
// names it), the problems (the scenario's, or one start and goal), every
// chosen planner on each, and optionally OMPL's own benchmark on the first
// problem.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planning/plan_job.h"

namespace volohm::planning {

struct PlanRunOptions {
  // A grid, an OctoMap file, or a .scen (its map is then found beside it).
  std::string map;
  std::string scenario;  // a Moving AI .scen; exclusive with start and goal
  std::optional<Eigen::Vector2d> start, goal;  // in the world's units
  int problems = 0;  // with a scenario: spread evenly (0: all)
  PlanJobOptions job;
  // With runs > 0: ompl::tools::Benchmark, `benchmark_runs` runs of each OMPL
  // planner on the first problem, its log at `benchmark_log` (a path).
  int benchmark_runs = 0;
  std::string benchmark_log;

  // What needs no file: the job's options, and a benchmark's log path and
  // OMPL planner. Throws InputError naming the flag.
  void Validate() const;
};

struct PlanRun {
  std::string map;
  std::string scenario;  // empty without one
  PlanJobOptions options;
  double motion_resolution = 0;  // as used, metres
  std::vector<PlanProblem> problems;
  std::vector<PlanRow> rows;
  std::string benchmark_log;  // empty without a benchmark
  std::unique_ptr<PlanningWorld> world;
};

struct PlanHooks {
  // Once, before the first row: how many rows there will be.
  std::function<void(long rows)> start;
  std::function<void()> row_finished;
  // Before the benchmark: what it is about to run.
  std::function<void(const std::string&)> notice;
};

// Checks the inputs (throws InputError naming the flag or the file), then
// runs every planner on every problem.
PlanRun RunPlan(const PlanRunOptions& options, const PlanHooks& hooks = {});

}  // namespace volohm::planning
