// `volohm plan` as a library call: a set of problems on one map, solved by
// each chosen planner, each answer measured against the A* optimum.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <vector>

#include "mapping/movingai.h"
#include "planning/ompl_planner.h"
#include "planning/path_check.h"
#include "planning/planner.h"
#include "planning/planning_world.h"

namespace volohm::planning {

// In the world's problem units (cells for grids, metres for octrees).
struct PlanProblem {
  int id = 0;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double optimal = NAN;  // the scenario file's optimum, when there is one
};

// `count` problems spread evenly through the file (all of them when `count`
// is 0 or more than there are), with ids from the file's order.
std::vector<PlanProblem> ProblemsFromScenario(
    const std::vector<mapping::ScenarioProblem>& scenario, int count = 0);

struct PlanJobOptions {
  PlanJobOptions() { ompl.motion_resolution = 0; }  // automatic by default
  std::vector<PlannerKind> planners = {PlannerKind::kRrtConnect};
  // The OMPL settings; the bounds come from the world. A motion resolution of
  // 0 is automatic: AutomaticMotionResolution().
  OmplPlannerOptions ompl;
  PlanningWorldOptions world;
  void Validate() const;
};

// The motion resolution `options` ask for on `world`, metres.
double MotionResolution(const PlanJobOptions& options,
                        const PlanningWorld& world);

// `options.ompl` for `planner` on `world`: its bounds, and the motion
// resolution above.
OmplPlannerOptions OmplOptionsFor(const PlanJobOptions& options,
                                  const PlanningWorld& world,
                                  PlannerKind planner);

struct PlanRow {
  PlanProblem problem;
  PlannerKind planner = PlannerKind::kRrtConnect;
  PlanResult result;
  double length = NAN;     // problem units; NaN when not solved
  double reference = NAN;  // A* on the world's grid, problem units
  // The optimum the row is measured against: the scenario's when given, else
  // the A* reference.
  double optimum() const {
    return std::isnan(problem.optimal) ? reference : problem.optimal;
  }
  double ratio() const { return length / optimum(); }
};

// Planner by planner, problem by problem. `progress(done, total)` is called
// after each row.
std::vector<PlanRow> RunPlanJob(
    const PlanningWorld& world, const PlanJobOptions& options,
    const std::vector<PlanProblem>& problems,
    const std::function<void(size_t, size_t)>& progress = {});

struct PlannerSummary {
  PlannerKind planner = PlannerKind::kRrtConnect;
  int problems = 0;
  int solved = 0;
  double median_plan_ms = NAN;
  double median_ratio = NAN;  // over solved problems with a finite optimum
  double max_ratio = NAN;
  long validity_checks = 0;
  double checks_per_second = NAN;  // validity checks over planning time
  bool repeatable = true;
};

std::vector<PlannerSummary> SummarizePlanJob(const std::vector<PlanRow>& rows);

}  // namespace volohm::planning
