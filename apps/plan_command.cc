#include "apps/plan_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "apps/plan_report.h"
#include "core/check.h"
#include "core/progress.h"
#include "core/split.h"
#include "mapping/movingai.h"
#include "planning/ompl_benchmark.h"
#include "planning/plan_job.h"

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

// The map a scenario names: its file name beside the scenario.
std::string MapBesideScenario(const std::string& scen,
                              const std::vector<mapping::ScenarioProblem>& p) {
  VOLOHM_THROW_UNLESS(!p.empty(), scen << ": no problems in the scenario");
  const std::filesystem::path beside =
      std::filesystem::path(scen).parent_path() /
      std::filesystem::path(p.front().map).filename();
  VOLOHM_THROW_UNLESS(std::filesystem::exists(beside),
                      scen << " names map '" << p.front().map << "', but "
                           << beside.string()
                           << " does not exist; pass it with --map");
  return beside.string();
}

int RunPlan(const PlanFlags& flags) {
  PlanRun run;
  run.map = flags.map;
  run.scenario = flags.scen;
  if (run.scenario.empty() &&
      mapping::DetectMapFormat(run.map) == mapping::MapFormat::kFrozenLake &&
      run.map.size() > 5 && run.map.substr(run.map.size() - 5) == ".scen") {
    run.scenario = run.map;  // --map names a scenario
    run.map.clear();
  }
  const bool by_points = !flags.start.empty() || !flags.goal.empty();
  VOLOHM_THROW_UNLESS(by_points != !run.scenario.empty(),
                      "expected either --start and --goal, or --scen (a "
                      "Moving AI .scen file), not "
                          << (by_points ? "both" : "neither"));
  std::vector<mapping::ScenarioProblem> scenario;
  if (!run.scenario.empty()) {
    scenario = mapping::LoadMovingAiScenario(run.scenario);
    if (run.map.empty()) run.map = MapBesideScenario(run.scenario, scenario);
  }
  VOLOHM_THROW_UNLESS(!run.map.empty(), "--map is required");

  planning::PlanJobOptions& options = run.options;
  options.planners = ParsePlanners(flags.planners);
  options.ompl.space = planning::ParseStateSpaceKind(flags.space);
  options.ompl.time_limit = flags.time_limit;
  options.ompl.max_iterations = flags.iterations;
  options.ompl.seed = flags.seed;
  options.ompl.motion_resolution = flags.motion_resolution;
  options.ompl.range = flags.range;
  options.ompl.simplify = !flags.no_simplify;
  options.world = flags.world;
  options.Validate();
  planning::SeedOmplProcess(flags.seed);

  const planning::PlanningWorld world =
      planning::PlanningWorld::Load(run.map, options.world);
  if (!scenario.empty()) {
    VOLOHM_THROW_UNLESS(
        mapping::DetectMapFormat(run.map) == mapping::MapFormat::kMovingAi,
        run.scenario << ": a scenario needs a Moving AI .map, and " << run.map
                     << " is not one");
    mapping::CheckScenarioAgainstMap(
        scenario, mapping::LoadMovingAiMap(run.map), run.scenario);
    run.problems = planning::ProblemsFromScenario(scenario, flags.problems);
  } else {
    VOLOHM_THROW_UNLESS(!flags.start.empty() && !flags.goal.empty(),
                        "--start and --goal go together; got only "
                            << (flags.start.empty() ? "--goal" : "--start"));
    run.problems.push_back({0, ParsePoint(flags.start, "--start"),
                            ParsePoint(flags.goal, "--goal")});
  }
  run.motion_resolution = planning::MotionResolution(options, world);

  {
    core::Progress progress(
        "plan",
        static_cast<long>(options.planners.size() * run.problems.size()),
        !flags.quiet);
    run.rows = planning::RunPlanJob(world, options, run.problems,
                                    [&](size_t, size_t) { progress.Tick(); });
  }
  if (flags.benchmark_runs > 0) {
    VOLOHM_THROW_UNLESS(!flags.out.empty(),
                        "--benchmark writes its log into --out DIR; give one");
    std::vector<planning::PlannerKind> ompl_planners;
    for (planning::PlannerKind kind : options.planners) {
      if (kind != planning::PlannerKind::kAStar) ompl_planners.push_back(kind);
    }
    VOLOHM_THROW_UNLESS(!ompl_planners.empty(),
                        "--benchmark needs an OMPL planner in --planner");
    const planning::OmplPlannerOptions base =
        planning::OmplOptionsFor(options, world, ompl_planners.front());
    planning::OmplBenchmarkOptions bench;
    bench.runs = flags.benchmark_runs;
    bench.experiment = "volohm plan " + run.map;
    const planning::OctreeCollisionChecker checker(world.model(),
                                                   options.world.robot);
    const planning::PlanProblem& first = run.problems.front();
    if (!flags.quiet) {
      std::cerr << "benchmark: " << ompl_planners.size() << " planner(s) x "
                << bench.runs << " runs of up to " << base.time_limit
                << " s on problem " << first.id << "\n";
    }
    std::filesystem::create_directories(flags.out);
    run.benchmark_log = "benchmark.log";
    planning::RunOmplBenchmark(
        checker, base, ompl_planners,
        {world.ToWorld(first.start), world.ToWorld(first.goal)}, bench,
        flags.out + "/" + run.benchmark_log);
  }
  std::cout << FormatPlanReport(world, run);
  if (!flags.out.empty()) {
    WritePlanOutputs(flags.out, world, run);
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
                  "OctoMap .bt/.ot, or a .scen (its map is found beside it)");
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
                  "comma-separated: astar, rrtconnect, rrtstar, "
                  "informedrrtstar, prmstar, bitstar")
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
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [flags] { return RunPlan(*flags); };
}

}  // namespace volohm::apps
