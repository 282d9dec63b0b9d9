// What `volohm plan` prints and writes: the terminal tables, results.csv,
// summary.json and the picture of map and paths.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planning/plan_job.h"

namespace volohm::apps {

struct PlanRun {
  std::string map;
  std::string scenario;  // empty without one
  planning::PlanJobOptions options;
  double motion_resolution = 0;  // as used, metres
  std::vector<planning::PlanProblem> problems;
  std::vector<planning::PlanRow> rows;
  std::string benchmark_log;  // empty without --benchmark
};

std::string FormatPlanReport(const planning::PlanningWorld& world,
                             const PlanRun& run);
nlohmann::json PlanSummaryJson(const planning::PlanningWorld& world,
                               const PlanRun& run);
// results.csv, summary.json and paths.png into `dir`.
void WritePlanOutputs(const std::string& dir,
                      const planning::PlanningWorld& world, const PlanRun& run);

}  // namespace volohm::apps
