#include "planning/plan_summary.h"

#include <cmath>
#include <sstream>

#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"

namespace volohm::planning {
namespace {

// Runs with more rows than this print the summary table only.
constexpr size_t kMaxPrintedRows = 20;

std::string Number(double value, int decimals) {
  return std::isfinite(value) ? core::Fixed(value, decimals) : "-";
}

}  // namespace

std::string FormatPlanReport(const PlanRun& run) {
  const PlanningWorld& world = *run.world;
  std::ostringstream out;
  const RobotShape& robot = run.options.world.robot;
  out << "volohm plan " << run.map << ": " << world.astar_grid().cols() << " x "
      << world.astar_grid().rows()
      << (world.grid_units() ? " cells" : " columns") << ", voxel "
      << world.resolution() << " m; robot radius " << robot.radius
      << " m, band [" << robot.z_min << ", " << robot.z_max
      << "] m; motion checks every " << run.motion_resolution << " m\n";
  out << run.problems.size() << " problem(s)"
      << (run.scenario.empty() ? "" : " from " + run.scenario)
      << "; lengths in " << world.units() << "\n\n";
  if (run.rows.size() <= kMaxPrintedRows) {
    core::TextTable table({"planner", "id", "start", "goal", "status", "length",
                           "optimum", "ratio", "plan ms"});
    for (const PlanRow& row : run.rows) {
      const auto point = [](const Eigen::Vector2d& p) {
        return Number(p.x(), 2) + "," + Number(p.y(), 2);
      };
      table.AddRow({PlannerKindName(row.planner),
                    std::to_string(row.problem.id), point(row.problem.start),
                    point(row.problem.goal), PlanStatusName(row.result.status),
                    Number(row.length, 3), Number(row.optimum(), 3),
                    Number(row.ratio(), 3),
                    Number(row.result.stats.plan_ms, 2)});
    }
    out << table.Render() << "\n";
  }
  core::TextTable summary({"planner", "solved", "median ms", "median ratio",
                           "max ratio", "checks/s"});
  for (const PlannerSummary& s : SummarizePlanJob(run.rows)) {
    summary.AddRow({PlannerKindName(s.planner),
                    std::to_string(s.solved) + "/" + std::to_string(s.problems),
                    Number(s.median_plan_ms, 2), Number(s.median_ratio, 3),
                    Number(s.max_ratio, 3), Number(s.checks_per_second, 0)});
  }
  out << summary.Render()
      << "ratio: length over the optimum (the scenario's, else A* on the "
         "grid); checks/s: validity checks per second of planning.\n";
  return out.str();
}

nlohmann::json PlanSummaryJson(const PlanRun& run) {
  const PlanningWorld& world = *run.world;
  const PlanJobOptions& o = run.options;
  nlohmann::json planners = nlohmann::json::array();
  for (PlannerKind kind : o.planners) {
    planners.push_back(PlannerKindName(kind));
  }
  nlohmann::json config = {{"map", run.map},
                           {"scenario", run.scenario},
                           {"planners", planners},
                           {"space", StateSpaceKindName(o.ompl.space)},
                           {"time_limit_s", o.ompl.time_limit},
                           {"max_iterations", o.ompl.max_iterations},
                           {"motion_resolution_m", run.motion_resolution},
                           {"range_m", o.ompl.range},
                           {"simplify", o.ompl.simplify},
                           {"seed", o.ompl.seed},
                           {"robot",
                            {{"radius_m", o.world.robot.radius},
                             {"z_min_m", o.world.robot.z_min},
                             {"z_max_m", o.world.robot.z_max}}},
                           {"cell_size_m", o.world.cell_size}};
  nlohmann::json results = nlohmann::json::object();
  for (const PlannerSummary& s : SummarizePlanJob(run.rows)) {
    results[PlannerKindName(s.planner)] = {
        {"problems", s.problems},
        {"solved", s.solved},
        {"median_plan_ms", core::JsonNumber(s.median_plan_ms)},
        {"median_length_ratio", core::JsonNumber(s.median_ratio)},
        {"max_length_ratio", core::JsonNumber(s.max_ratio)},
        {"validity_checks", s.validity_checks},
        {"checks_per_second", core::JsonNumber(s.checks_per_second)},
        {"repeatable", s.repeatable}};
  }
  return {{"command", "plan"},
          {"version", core::Version()},
          {"config", config},
          {"units", world.units()},
          {"problems", run.problems.size()},
          {"planners", results},
          {"benchmark_log", run.benchmark_log}};
}

}  // namespace volohm::planning
