#include "planning/plan_run.h"

#include <filesystem>
#include <sstream>

#include "core/check.h"
#include "mapping/movingai.h"
#include "planning/ompl_benchmark.h"
#include "planning/state_validity.h"

namespace volohm::planning {
namespace {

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

std::vector<PlannerKind> OmplPlanners(const PlanJobOptions& job) {
  std::vector<PlannerKind> ompl;
  for (PlannerKind kind : job.planners) {
    if (!IsGridPlanner(kind)) ompl.push_back(kind);
  }
  return ompl;
}

void RunBenchmark(const PlanRunOptions& o, PlanRun& run,
                  const PlanHooks& hooks) {
  const std::vector<PlannerKind> ompl_planners = OmplPlanners(run.options);
  const PlanningWorld& world = *run.world;
  const OmplPlannerOptions base =
      OmplOptionsFor(run.options, world, ompl_planners.front());
  OmplBenchmarkOptions bench;
  bench.runs = o.benchmark_runs;
  bench.experiment = "volohm plan " + run.map;
  const OctreeCollisionChecker checker(world.model(), run.options.world.robot);
  const PlanProblem& first = run.problems.front();
  if (hooks.notice) {
    std::ostringstream notice;
    notice << "benchmark: " << ompl_planners.size() << " planner(s) x "
           << bench.runs << " runs of up to " << base.time_limit
           << " s on problem " << first.id;
    hooks.notice(notice.str());
  }
  const std::filesystem::path log(o.benchmark_log);
  RunOmplBenchmark(checker, base, ompl_planners,
                   {world.ToWorld(first.start), world.ToWorld(first.goal)},
                   bench, o.benchmark_log);
  run.benchmark_log = log.filename().string();
}

}  // namespace

void PlanRunOptions::Validate() const {
  job.Validate();
  if (benchmark_runs <= 0) return;
  VOLOHM_THROW_UNLESS(!benchmark_log.empty(),
                      "--benchmark writes its log into --out DIR; give one");
  VOLOHM_THROW_UNLESS(!OmplPlanners(job).empty(),
                      "--benchmark needs an OMPL planner in --planner");
}

PlanRun RunPlan(const PlanRunOptions& o, const PlanHooks& hooks) {
  PlanRun run;
  run.map = o.map;
  run.scenario = o.scenario;
  if (run.scenario.empty() &&
      mapping::DetectMapFormat(run.map) == mapping::MapFormat::kFrozenLake &&
      run.map.size() > 5 && run.map.substr(run.map.size() - 5) == ".scen") {
    run.scenario = run.map;  // --map names a scenario
    run.map.clear();
  }
  const bool by_points = o.start || o.goal;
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
  o.Validate();
  run.options = o.job;
  SeedOmplProcess(run.options.ompl.seed);

  run.world = std::make_unique<PlanningWorld>(
      PlanningWorld::Load(run.map, run.options.world));
  if (!scenario.empty()) {
    VOLOHM_THROW_UNLESS(
        mapping::DetectMapFormat(run.map) == mapping::MapFormat::kMovingAi,
        run.scenario << ": a scenario needs a Moving AI .map, and " << run.map
                     << " is not one");
    mapping::CheckScenarioAgainstMap(
        scenario, mapping::LoadMovingAiMap(run.map), run.scenario);
    run.problems = ProblemsFromScenario(scenario, o.problems);
  } else {
    VOLOHM_THROW_UNLESS(o.start && o.goal,
                        "--start and --goal go together; got only "
                            << (o.start ? "--start" : "--goal"));
    run.problems.push_back({0, *o.start, *o.goal});
  }
  run.motion_resolution = MotionResolution(run.options, *run.world);
  if (hooks.start) {
    hooks.start(
        static_cast<long>(run.options.planners.size() * run.problems.size()));
  }
  run.rows =
      RunPlanJob(*run.world, run.options, run.problems, [&](size_t, size_t) {
        if (hooks.row_finished) hooks.row_finished();
      });
  if (o.benchmark_runs > 0) RunBenchmark(o, run, hooks);
  return run;
}

}  // namespace volohm::planning
