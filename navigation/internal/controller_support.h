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
#include "planning/any_angle_path.h"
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

// The centres of `cells`, world metres.
std::vector<Eigen::Vector2d> Centres(const NavWorld& world,
                                     const std::vector<core::Cell>& cells);

// An Om event as the timeline records it, before its verdict
// (change_attribution.h).
NavEventRecord Record(const mapping::OmEvent& event);

// The any-angle optimum to the goal on the truth as it is when built: Lazy
// Theta* (planning/any_angle_path.h) over a grid a few centimetres fine,
// blocked only where the robot collides at every point of a cell, so that
// the optimum is not longer than the shortest path a robot could drive, up
// to the search's 1% and the grid's resolution.
class AnyAngleOptimum {
 public:
  explicit AnyAngleOptimum(const NavWorld& world);
  // Metres from `from` to the goal's centre; NaN when cut off.
  double LengthFrom(const Eigen::Vector2d& from) const;

 private:
  Eigen::Vector2d origin_;
  double h_ = 0.05;
  core::Grid<uint8_t> blocked_;
  Eigen::Vector2d goal_;
};

// The optimum to the goal on the truth as it is when built, over the
// abstract cells' neighbours (grid A*): a grid planner's own motions. From the
// cell that holds `from`, metres; NaN when cut off or off the grid.
class GridOptimum {
 public:
  explicit GridOptimum(const NavWorld& world);
  double LengthFrom(const Eigen::Vector2d& from) const;

 private:
  core::Grid<uint8_t> blocked_;
  mapping::CellFrame frame_;
  core::Cell goal_;
  planning::Connectivity connectivity_;
};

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
