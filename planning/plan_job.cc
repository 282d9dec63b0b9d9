#include "planning/plan_job.h"

#include <algorithm>
#include <map>
#include <memory>

#include "core/check.h"
#include "core/statistics.h"
#include "planning/grid_planner.h"

namespace volohm::planning {

std::vector<PlanProblem> ProblemsFromScenario(
    const std::vector<mapping::ScenarioProblem>& scenario, int count) {
  const size_t n = scenario.size();
  const size_t take = count <= 0 ? n : std::min(n, static_cast<size_t>(count));
  std::vector<PlanProblem> problems;
  for (size_t k = 0; k < take; ++k) {
    const size_t i = take == n ? k : k * n / take;
    const mapping::ScenarioProblem& p = scenario[i];
    problems.push_back({static_cast<int>(i),
                        Eigen::Vector2d(p.start_x, p.start_y),
                        Eigen::Vector2d(p.goal_x, p.goal_y), p.optimal_length});
  }
  return problems;
}

void PlanJobOptions::Validate() const {
  VOLOHM_THROW_UNLESS(!planners.empty(), "no planner chosen");
  world.Validate();
  OmplPlannerOptions check = ompl;
  check.planner = PlannerKind::kRrtConnect;  // the kinds come from `planners`
  if (check.motion_resolution == 0) check.motion_resolution = 1;  // automatic
  check.Validate();
}

double MotionResolution(const PlanJobOptions& options,
                        const PlanningWorld& world) {
  if (options.ompl.motion_resolution > 0) return options.ompl.motion_resolution;
  return AutomaticMotionResolution(world.resolution(),
                                   options.world.robot.radius);
}

OmplPlannerOptions OmplOptionsFor(const PlanJobOptions& options,
                                  const PlanningWorld& world,
                                  PlannerKind planner) {
  OmplPlannerOptions ompl = options.ompl;
  ompl.planner = planner;
  ompl.bounds_min = world.bounds_min();
  ompl.bounds_max = world.bounds_max();
  ompl.motion_resolution = MotionResolution(options, world);
  return ompl;
}

std::vector<PlanRow> RunPlanJob(
    const PlanningWorld& world, const PlanJobOptions& options,
    const std::vector<PlanProblem>& problems,
    const std::function<void(size_t, size_t)>& progress) {
  options.Validate();
  const OctreeCollisionChecker checker(world.model(), options.world.robot);
  GridPlanner reference(world.astar_grid(), world.astar_frame());
  std::vector<PlanRow> rows;
  const size_t total = options.planners.size() * problems.size();
  for (PlannerKind kind : options.planners) {
    std::unique_ptr<Planner> planner;
    if (kind == PlannerKind::kAStar) {
      planner = std::make_unique<GridPlanner>(world.astar_grid(),
                                              world.astar_frame());
    } else if (kind == PlannerKind::kDStarLite) {
      planner = std::make_unique<DStarLitePlanner>(world.astar_grid(),
                                                   world.astar_frame());
    } else {
      planner = std::make_unique<OmplPlanner>(
          checker, OmplOptionsFor(options, world, kind));
    }
    for (const PlanProblem& problem : problems) {
      PlanRow row;
      row.problem = problem;
      row.planner = kind;
      const PlanRequest request{world.ToWorld(problem.start),
                                world.ToWorld(problem.goal)};
      row.result = planner->Plan(request);
      if (row.result.solved()) row.length = world.ToUnits(row.result.length);
      const PlanResult astar =
          kind == PlannerKind::kAStar ? row.result : reference.Plan(request);
      if (astar.solved()) row.reference = world.ToUnits(astar.length);
      rows.push_back(std::move(row));
      if (progress) progress(rows.size(), total);
    }
  }
  return rows;
}

std::vector<PlannerSummary> SummarizePlanJob(const std::vector<PlanRow>& rows) {
  std::vector<PlannerSummary> summaries;
  std::map<PlannerKind, size_t> index;
  std::map<PlannerKind, std::vector<double>> times, ratios;
  std::map<PlannerKind, double> total_ms;
  for (const PlanRow& row : rows) {
    if (!index.count(row.planner)) {
      index[row.planner] = summaries.size();
      summaries.push_back({});
      summaries.back().planner = row.planner;
    }
    PlannerSummary& s = summaries[index[row.planner]];
    ++s.problems;
    s.validity_checks += row.result.stats.validity_checks;
    s.repeatable = s.repeatable && row.result.stats.repeatable;
    times[row.planner].push_back(row.result.stats.plan_ms);
    total_ms[row.planner] += row.result.stats.plan_ms;
    if (!row.result.solved()) continue;
    ++s.solved;
    if (std::isfinite(row.ratio())) ratios[row.planner].push_back(row.ratio());
  }
  for (PlannerSummary& s : summaries) {
    s.median_plan_ms = core::Median(times[s.planner]);
    const std::vector<double>& r = ratios[s.planner];
    if (!r.empty()) {
      s.median_ratio = core::Median(r);
      s.max_ratio = *std::max_element(r.begin(), r.end());
    }
    if (total_ms[s.planner] > 0 && s.validity_checks > 0) {
      s.checks_per_second = s.validity_checks / (total_ms[s.planner] / 1000);
    }
  }
  return summaries;
}

}  // namespace volohm::planning
