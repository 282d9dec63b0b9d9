// FCL validity checks against the octree, and RRTConnect replanning after an
// obstacle lands on the route, in the plane and in flight.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/statistics.h"
#include "mapping/forest.h"
#include "mapping/ground_truth_world.h"
#include "planning/grid_astar_3d.h"
#include "planning/grid_planner.h"
#include "planning/ompl_planner.h"
#include "planning/ompl_planner_3d.h"
#include "planning/path_check.h"
#include "planning/plan_job.h"
#include "planning/planning_world.h"

namespace volohm {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;

planning::PlanningWorldOptions Geb079Band() {
  planning::PlanningWorldOptions options;
  options.robot.z_min = 0.2;
  options.robot.z_max = 1.5;
  return options;
}

// Uniform points over the map's bounds, valid or not; items are checks.
void BM_FclValidityCheckGeb079(benchmark::State& state) {
  const auto options = Geb079Band();
  const auto world =
      planning::PlanningWorld::Load(kData + "/octomap/geb079.bt", options);
  const planning::OctreeCollisionChecker checker(world.model(), options.robot);
  core::Rng rng(3);
  std::vector<Eigen::Vector2d> points(4096);
  for (auto& p : points) {
    const double u = rng.Uniform01();
    const double v = rng.Uniform01();
    p = world.bounds_min() + (world.bounds_max() - world.bounds_min())
                                 .cwiseProduct(Eigen::Vector2d(u, v));
  }
  size_t i = 0;
  long valid = 0;
  for (auto _ : state) {
    valid += checker.IsValid(points[i]);
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_share"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FclValidityCheckGeb079)->Unit(benchmark::kMicrosecond);

// A robot on its way, a box dropped on its route into the belief, and the
// replan from the robot to the goal. Scenarios:
//   0: Gymnasium's 8x8 lake lifted to 1 m cells, holes as pillars; the box
//      blocks the cell below the goal;
//   1: geb079's corridor, a 0.8 m pallet at x = 13 against the south wall,
//      on the route from
//      (4.5, -0.2) to (20, 0);
//   2: Moving AI's arena (49 x 49 cells), a box on the first problem's route.
struct ReplanScenario {
  std::string label;
  std::string map;
  planning::PlanningWorldOptions world;
  Eigen::Vector2d robot;  // problem units
  Eigen::Vector2d goal;
  mapping::Box box;  // metres
};

ReplanScenario Scenario(int index) {
  switch (index) {
    case 0: {
      mapping::Box box{{7, 6, 0}, {8, 7, 1}};
      return {"frozenlake8x8", "8x8", {}, {2, 0}, {7, 7}, box};
    }
    case 1: {
      mapping::Box box{{13, -1.0, 0}, {13.8, -0.1, 1.6}};
      return {"geb079",     kData + "/octomap/geb079.bt",
              Geb079Band(), {6, -0.2},
              {20, 0},      box};
    }
    default: {
      mapping::Box box{{30, 20, 0}, {32, 22, 2}};
      return {"arena",  kData + "/movingai/dao/arena.map",
              {},       {20, 18},
              {45, 22}, box};
    }
  }
}

// Items are replans, each with the next seed of the planner's stream;
// counters give the median replan time and the median path length over the
// A* optimum on the changed belief, over those seeds.
void BM_RrtConnectReplan(benchmark::State& state) {
  ReplanScenario s = Scenario(static_cast<int>(state.range(0)));
  state.SetLabel(s.label);
  auto world = planning::PlanningWorld::Load(s.map, s.world);
  // The box in the belief, as the world model would hold it after the scans
  // that saw it.
  world.mutable_model().FillBox(s.box, mapping::WorldModel::Fill::kOccupied);
  const planning::OctreeCollisionChecker checker(world.model(), s.world.robot);
  planning::PlanJobOptions job;
  job.world = s.world;
  job.ompl.time_limit = 1.0;
  const planning::OmplPlannerOptions options =
      planning::OmplOptionsFor(job, world, planning::PlannerKind::kRrtConnect);
  planning::OmplPlanner planner(checker, options);
  const planning::PlanRequest request{world.ToWorld(s.robot),
                                      world.ToWorld(s.goal)};
  // A* on the belief with the box, inflated as the planner sees it.
  core::Grid<uint8_t> blocked = world.astar_grid();
  const mapping::CellFrame& frame = world.astar_frame();
  const double pad = world.grid_units() ? 0 : s.world.robot.radius;
  for (int r = 0; r < frame.rows; ++r) {
    for (int c = 0; c < frame.cols; ++c) {
      const double x = frame.origin_x + (c + 0.5) * frame.cell_size;
      const double y = frame.origin_y + (r + 0.5) * frame.cell_size;
      if (x >= s.box.min.x() - pad && x <= s.box.max.x() + pad &&
          y >= s.box.min.y() - pad && y <= s.box.max.y() + pad) {
        blocked.at({r, c}) = 1;
      }
    }
  }
  planning::GridPlanner reference(blocked, frame);
  const double optimum = reference.Plan(request).length;
  std::vector<double> ratios, times_ms;
  long failures = 0, checks = 0;
  for (auto _ : state) {
    const planning::PlanResult result = planner.Plan(request);
    times_ms.push_back(result.stats.plan_ms);
    checks += result.stats.validity_checks;
    if (result.solved()) {
      ratios.push_back(result.length / optimum);
    } else {
      ++failures;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["median_ratio_to_astar"] =
      ratios.empty() ? 0 : core::Median(ratios);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["median_replan_ms"] = core::Median(times_ms);
  state.counters["checks_per_replan"] =
      static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RrtConnectReplan)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

// The other half of detection-to-new-path: re-checking the remaining path
// after an update. geb079's corridor, the path planned before the pallet
// landed, checked against the belief with the pallet in it (it fails at the
// pallet); items are path checks.
void BM_RemainingPathCheckGeb079(benchmark::State& state) {
  ReplanScenario s = Scenario(1);
  auto world = planning::PlanningWorld::Load(s.map, s.world);
  const planning::OctreeCollisionChecker checker(world.model(), s.world.robot);
  planning::PlanJobOptions job;
  job.world = s.world;
  const planning::OmplPlannerOptions options =
      planning::OmplOptionsFor(job, world, planning::PlannerKind::kRrtConnect);
  planning::OmplPlanner planner(checker, options);
  const auto path = planner.Plan({s.robot, s.goal}).path;
  world.mutable_model().FillBox(s.box, mapping::WorldModel::Fill::kOccupied);
  long invalid = 0;
  for (auto _ : state) {
    invalid += planning::FirstInvalidWaypoint(checker, path, 1, s.robot,
                                              options.motion_resolution)
                   .has_value();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found_invalid"] =
      static_cast<double>(invalid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_RemainingPathCheckGeb079)->Unit(benchmark::kMillisecond);

// Issue 20's flight replan: a 15 m x 15 m x 5 m forest (0.2 trunks a square
// metre, radii 0.1-0.3 m, seed 1) in a 0.1 m belief, with a fallen trunk (a
// 0.4 m log at 0.8-1.2 m) across the route; a drone of radius 0.3 m replans
// with RRTConnect in R3 from (1.1, 7.5, 1.1) to (13.9, 7.5, 1.1). The
// reference: 26-connected A* over 0.2 m cells, blocked where the drone's
// sphere at the centre touches a trunk voxel or the log (the voxels the
// planner's FCL checks see).
void BM_RrtConnectReplanForest(benchmark::State& state) {
  const Eigen::Vector3d start(1.1, 7.5, 1.1), goal(13.9, 7.5, 1.1);
  constexpr double kRadius = 0.3;
  mapping::ForestOptions forest;
  forest.clearings = {{start.head<2>(), 1.0}, {goal.head<2>(), 1.0}};
  core::Rng rng(1);
  auto belief = std::make_shared<mapping::WorldModel>();
  belief->FillCylinders(mapping::ForestTrunks(forest, rng),
                        mapping::WorldModel::Fill::kOccupied);
  const mapping::Box log{{7.0, 2.0, 0.8}, {7.4, 13.0, 1.2}};
  mapping::GroundTruthWorld truth;
  truth.SetStaticOctree(belief);
  truth.AddBox(log);
  belief->FillBox(log, mapping::WorldModel::Fill::kOccupied);

  const double h = 0.2;
  core::Grid3<uint8_t> blocked(25, 75, 75, 0);
  for (int i = 0; i < blocked.size(); ++i) {
    const core::Cell3 c = blocked.CellOf(i);
    blocked[i] = truth.CollidesSphere(
        {(c.col + 0.5) * h, (c.row + 0.5) * h, (c.layer + 0.5) * h}, kRadius);
  }
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    return core::Cell3{static_cast<int>(p.z() / h), static_cast<int>(p.y() / h),
                       static_cast<int>(p.x() / h)};
  };
  const planning::GridPath3dResult optimum =
      planning::GridAStar3d(blocked, cell_of(start), cell_of(goal));
  if (!optimum.found) {
    state.SkipWithError("no 26-connected route through the forest");
    return;
  }

  const planning::OctreeSphereChecker checker(*belief, kRadius);
  planning::OmplPlanner3dOptions options;
  options.bounds_max = {15, 15, 5};
  options.motion_resolution =
      planning::AutomaticMotionResolution(belief->resolution(), kRadius);
  options.time_limit = 1.0;
  planning::OmplPlanner3d planner(checker, options);
  std::vector<double> ratios, times_ms;
  long failures = 0;
  for (auto _ : state) {
    const planning::PlanResult3d result = planner.Plan({start, goal});
    times_ms.push_back(result.stats.plan_ms);
    if (result.solved()) {
      ratios.push_back(result.length / (optimum.length * h));
    } else {
      ++failures;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["astar26_m"] = optimum.length * h;
  state.counters["median_ratio_to_astar26"] =
      ratios.empty() ? 0 : core::Median(ratios);
  state.counters["failures"] = static_cast<double>(failures);
  state.counters["median_replan_ms"] = core::Median(times_ms);
}
BENCHMARK(BM_RrtConnectReplanForest)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace volohm
