#include "apps/plan_report.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "mapping/map_files.h"

namespace volohm::apps {
namespace {

using planning::PlannerKindName;
using planning::PlanStatusName;

// Pictures with more paths than this show the first ones only.
constexpr size_t kMaxDrawnPaths = 200;
constexpr size_t kMaxPrintedRows = 20;

std::string Number(double value, int decimals) {
  return std::isfinite(value) ? core::Fixed(value, decimals) : "-";
}

// Full precision for files.
std::string Exact(double value) {
  if (!std::isfinite(value)) return "";
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

core::Rgb PlannerColour(size_t index) {
  static const core::Rgb kPalette[] = {{214, 39, 40},   {31, 119, 180},
                                       {44, 160, 44},   {255, 127, 14},
                                       {148, 103, 189}, {140, 86, 75}};
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

}  // namespace

std::string FormatPlanReport(const planning::PlanningWorld& world,
                             const PlanRun& run) {
  std::ostringstream out;
  const planning::RobotShape& robot = run.options.world.robot;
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
    for (const planning::PlanRow& row : run.rows) {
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
  for (const planning::PlannerSummary& s :
       planning::SummarizePlanJob(run.rows)) {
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

nlohmann::json PlanSummaryJson(const planning::PlanningWorld& world,
                               const PlanRun& run) {
  const planning::PlanJobOptions& o = run.options;
  nlohmann::json planners = nlohmann::json::array();
  for (planning::PlannerKind kind : o.planners) {
    planners.push_back(PlannerKindName(kind));
  }
  nlohmann::json config = {
      {"map", run.map},
      {"scenario", run.scenario},
      {"planners", planners},
      {"space", planning::StateSpaceKindName(o.ompl.space)},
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
  for (const planning::PlannerSummary& s :
       planning::SummarizePlanJob(run.rows)) {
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

void WritePlanOutputs(const std::string& dir,
                      const planning::PlanningWorld& world,
                      const PlanRun& run) {
  core::EnsureDirectory(dir);
  std::vector<std::string> header = {"id",     "start_x", "start_y",
                                     "goal_x", "goal_y",  "optimal",
                                     "length", "status",  "plan_ms"};
  const bool several = run.options.planners.size() > 1;
  if (several) header.push_back("planner");
  core::CsvTable csv(header);
  for (const planning::PlanRow& row : run.rows) {
    std::vector<std::string> fields = {std::to_string(row.problem.id),
                                       Exact(row.problem.start.x()),
                                       Exact(row.problem.start.y()),
                                       Exact(row.problem.goal.x()),
                                       Exact(row.problem.goal.y()),
                                       Exact(row.problem.optimal),
                                       Exact(row.length),
                                       PlanStatusName(row.result.status),
                                       Exact(row.result.stats.plan_ms)};
    if (several) fields.push_back(PlannerKindName(row.planner));
    csv.AddRow(fields);
  }
  csv.WriteAtomically(dir + "/results.csv");
  core::CsvTable paths({"id", "planner", "waypoint", "x", "y"});
  for (const planning::PlanRow& row : run.rows) {
    for (size_t i = 0; i < row.result.path.size(); ++i) {
      paths.AddRow({std::to_string(row.problem.id),
                    PlannerKindName(row.planner), std::to_string(i),
                    Exact(row.result.path[i].x()),
                    Exact(row.result.path[i].y())});
    }
  }
  paths.WriteAtomically(dir + "/paths.csv");
  core::WriteJsonAtomically(dir + "/summary.json", PlanSummaryJson(world, run));

  mapping::TopDownPicture picture = mapping::DrawTopDown(world.top_down());
  const double stroke = std::max(1.0, picture.image.width() / 400.0);
  size_t drawn = 0;
  for (size_t p = 0; p < run.options.planners.size(); ++p) {
    for (const planning::PlanRow& row : run.rows) {
      if (row.planner != run.options.planners[p] || drawn == kMaxDrawnPaths) {
        continue;
      }
      ++drawn;
      const std::vector<Eigen::Vector2d>& path = row.result.path;
      for (size_t i = 1; i < path.size(); ++i) {
        const Eigen::Vector2d a = picture.PixelOf(path[i - 1]);
        const Eigen::Vector2d b = picture.PixelOf(path[i]);
        picture.image.DrawLine(a.x(), a.y(), b.x(), b.y(), PlannerColour(p),
                               stroke);
      }
    }
  }
  for (const planning::PlanProblem& problem : run.problems) {
    const Eigen::Vector2d s = picture.PixelOf(world.ToWorld(problem.start));
    const Eigen::Vector2d g = picture.PixelOf(world.ToWorld(problem.goal));
    picture.image.DrawDisc(s.x(), s.y(), 2 * stroke, {0, 160, 0});
    picture.image.DrawDisc(g.x(), g.y(), 2 * stroke, {200, 0, 200});
  }
  picture.image.WritePng(dir + "/paths.png");

  std::ostringstream md;
  md << "# volohm plan\n\nversion " << core::Version() << "\n\n```\n"
     << FormatPlanReport(world, run) << "```\n\n"
     << "Files: `results.csv` (one row per problem and planner), "
        "`paths.csv` (their waypoints, world metres), "
        "`summary.json` (the configuration and the figures above), "
        "`paths.png` (the map, the paths, starts green and goals magenta)"
     << (run.benchmark_log.empty()
             ? ""
             : ", `" + run.benchmark_log +
                   "` (OMPL's benchmark log, for ompl_benchmark_statistics.py "
                   "and Planner Arena)")
     << ".\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
}

}  // namespace volohm::apps
