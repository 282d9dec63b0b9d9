// What the navigation controllers share: the wall clock of their compute
// profile, the optimal lengths they are measured against, the record of an
// Om event, the planner's options over a world, and the cells a path
// crosses. Internal to navigation/: included by its .cc files only.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <memory>
#include <type_traits>
#include <vector>

#include "core/grid.h"
#include "mapping/change_detector.h"
#include "navigation/nav_world.h"
#include "navigation/run_navigation.h"
#include "planning/grid_astar.h"
#include "planning/ompl_planner.h"

namespace volohm::navigation::internal {

// Wall-clock milliseconds (for the compute profile only).
inline double Now() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Runs `f` and adds its wall time to `total_ms`.
template <typename F>
auto Timed(double& total_ms, F&& f) {
  const double start = Now();
  if constexpr (std::is_void_v<decltype(f())>) {
    f();
    total_ms += Now() - start;
  } else {
    auto value = f();
    total_ms += Now() - start;
    return value;
  }
}

// The world's timings and its belief at the end.
void CopyFinalState(const NavWorld& world, NavControllerResult& result);

// The subgoal actions' neighbours: 4, or 8 with eight_connected.
planning::Connectivity ConnectivityOf(const NavScenario& s);

// A* on the true cells, metres; NaN when the goal is cut off.
double OptimalLength(const NavWorld& world);

// The planner is measured against the octile optimum (8 neighbours, no
// corner cutting) on the true cells, from the cell of `from` to the goal,
// metres.
double OctileLengthFrom(const NavWorld& world, const Eigen::Vector2d& from);

// The centres of `cells`, world metres.
std::vector<Eigen::Vector2d> Centres(const NavWorld& world,
                                     const std::vector<core::Cell>& cells);

// An Om event as the timeline records it: the change's kinds and true time
// once the world has changed, a false alarm before.
NavEventRecord Record(const mapping::OmEvent& event, const NavWorld& world);

// A copy of the world's belief when the options keep them, else null.
std::shared_ptr<const mapping::WorldModel> KeptBelief(const NavOptions& options,
                                                      const NavWorld& world);

// OMPL over the world's bounds at its motion resolution, with the options'
// limits and `seed`.
planning::OmplPlannerOptions PlannerOptions(const NavOptions& options,
                                            const NavWorld& world,
                                            uint64_t seed);

// The cells a path crosses, in order, with a diagonal step split through a
// neighbour free on the belief when only 4 neighbours are actions.
std::vector<core::Cell> CellsAlong(const std::vector<Eigen::Vector2d>& path,
                                   const NavWorld& world);

}  // namespace volohm::navigation::internal
