#include "apps/plan_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "apps/plan_report.h"
#include "apps/shared_flags.h"
#include "core/check.h"
#include "core/output_dir.h"
#include "core/progress.h"
#include "core/split.h"
#include "planning/plan_run.h"
#include "planning/plan_summary.h"

namespace volohm::apps {
namespace {

struct PlanFlags {
  std::string map;
  std::string start;
  std::string goal;
  std::string scen;
  int problems = 0;
  std::string planners = "rrtconnect";
  std::string space = "r2";
  double time_limit = 1.0;
  long iterations = 0;
  uint64_t seed = 1;
  double motion_resolution = 0;
  double range = planning::OmplPlannerOptions{}.range;
  bool no_simplify = false;
  planning::PlanningWorldOptions world;
  int benchmark_runs = 0;
  std::string out;
  bool quiet = false;
  bool force = false;
};

// "X,Y" as two numbers; `flag` names the input in the error.
Eigen::Vector2d ParsePoint(const std::string& text, const std::string& flag) {
  std::istringstream in(text);
  double x = 0, y = 0;
  char comma = 0;
  const bool ok = static_cast<bool>(in >> x >> comma >> y) && comma == ',' &&
                  (in >> std::ws).eof();
  VOLOHM_THROW_UNLESS(ok && std::isfinite(x) && std::isfinite(y),
                      flag << " '" << text << "': expected X,Y (two numbers)");
  return {x, y};
}

std::vector<planning::PlannerKind> ParsePlanners(const std::string& list) {
  std::vector<planning::PlannerKind> kinds;
  for (const std::string& name : core::SplitCommaList(list)) {
    kinds.push_back(planning::ParsePlannerKind(name));
  }
  VOLOHM_THROW_UNLESS(!kinds.empty(),
                      "--planner '" << list << "': expected a planner");
  return kinds;
}

int RunPlan(const PlanFlags& flags) {
  planning::PlanRunOptions o;
  o.map = flags.map;
  o.scenario = flags.scen;
  if (!flags.start.empty()) o.start = ParsePoint(flags.start, "--start");
  if (!flags.goal.empty()) o.goal = ParsePoint(flags.goal, "--goal");
  o.problems = flags.problems;
  planning::PlanJobOptions& job = o.job;
  job.planners = ParsePlanners(flags.planners);
  job.ompl.space = planning::ParseStateSpaceKind(flags.space);
  job.ompl.time_limit = flags.time_limit;
  job.ompl.max_iterations = flags.iterations;
  job.ompl.seed = flags.seed;
  job.ompl.motion_resolution = flags.motion_resolution;
  job.ompl.range = flags.range;
  job.ompl.simplify = !flags.no_simplify;
  job.world = flags.world;
  o.benchmark_runs = flags.benchmark_runs;
  if (!flags.out.empty()) o.benchmark_log = flags.out + "/benchmark.log";

  o.Validate();
  std::optional<core::OutputDir> out;
  if (!flags.out.empty()) {
    out.emplace(flags.out, std::vector<std::string>{},
                EarlierResultsOf(flags.force));
  }
  std::unique_ptr<core::Progress> progress;
  planning::PlanHooks hooks;
  hooks.start = [&](long rows) {
    progress = std::make_unique<core::Progress>("plan", rows, !flags.quiet);
  };
  hooks.row_finished = [&] { progress->Tick(); };
  hooks.notice = [&](const std::string& notice) {
    progress.reset();
    if (!flags.quiet) std::cerr << notice << "\n";
  };
  const planning::PlanRun run = planning::RunPlan(o, hooks);
  progress.reset();
  std::cout << planning::FormatPlanReport(run);
  if (!flags.out.empty()) {
    WritePlanOutputs(flags.out, run);
    std::cout << "Wrote " << flags.out
              << "/results.csv, paths.csv, summary.json, report.md, paths.png"
              << (run.benchmark_log.empty() ? "" : ", " + run.benchmark_log)
              << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> AddPlanCommand(CLI::App& app) {
  auto flags = std::make_shared<PlanFlags>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "OMPL planners (FCL checks against the octree) and grid A* on a map: "
      "one start and goal, or every problem of a Moving AI scenario.");
  cmd->add_option("--map", flags->map,
                  "a grid (Moving AI .map, FrozenLake rows or 4x4/8x8), an "
                  "OctoMap .bt/.ot, a ROS map_server .yaml (unknown space is "
                  "blocked), or a .scen (its map is found beside it)");
  cmd->add_option("--start", flags->start,
                  "X,Y: grids in cells (x the column, y the row, as Moving "
                  "AI), octrees in metres");
  cmd->add_option("--goal", flags->goal, "X,Y, as --start");
  cmd->add_option("--scen", flags->scen,
                  "a Moving AI .scen file: solve its problems");
  cmd->add_option("--problems", flags->problems,
                  "with --scen: this many problems spread evenly through the "
                  "file (0: all)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--planner", flags->planners,
                  "comma-separated: astar, dstar (D* Lite: the same costs "
                  "as astar, its search repaired between problems with one "
                  "goal), rrtconnect, rrtstar, informedrrtstar, prmstar, "
                  "bitstar")
      ->capture_default_str();
  cmd->add_option("--time-limit", flags->time_limit,
                  "seconds per problem (optimising planners use all of it)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--iterations", flags->iterations,
                  "planner iterations per problem, 0 for no limit; the "
                  "budget that repeats exactly")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", flags->seed, "seed of every OMPL generator")
      ->capture_default_str();
  cmd->add_option("--space", flags->space, "r2 or se2")->capture_default_str();
  cmd->add_option("--robot-radius", flags->world.robot.radius,
                  "metres (grids: cells are --cell-size metres)")
      ->capture_default_str();
  cmd->add_option("--z-min", flags->world.robot.z_min,
                  "lower edge of the robot's height band, metres")
      ->capture_default_str();
  cmd->add_option("--z-max", flags->world.robot.z_max,
                  "upper edge of the robot's height band, metres")
      ->capture_default_str();
  cmd->add_option("--cell-size", flags->world.cell_size,
                  "grids: metres per cell")
      ->capture_default_str();
  cmd->add_option("--motion-resolution", flags->motion_resolution,
                  "metres between checked states along a motion; 0: at most a "
                  "voxel, and 0.398 robot radii (the swept disc then misses "
                  "nothing deeper than 2% of the radius)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--range", flags->range,
                  "tree extension step, metres; 0: OMPL's default")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--no-simplify", flags->no_simplify,
                "keep the planner's raw path");
  cmd->add_option("--benchmark", flags->benchmark_runs,
                  "RUNS: also run the OMPL planners RUNS times each on the "
                  "first problem through ompl::tools::Benchmark and write "
                  "DIR/benchmark.log")
      ->check(CLI::PositiveNumber);
  cmd->add_option(
      "--out", flags->out,
      "directory for results.csv, paths.csv, summary.json, report.md "
      "and paths.png");
  AddForceFlag(cmd, &flags->force);
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [flags] { return RunPlan(*flags); };
}

}  // namespace volohm::apps
