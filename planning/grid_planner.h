// The grid searches behind the Planner interface, so that they run wherever
// an OMPL planner does: A* (`volohm plan --planner astar`, the replanner's
// reference) and D* Lite (`--planner dstar`), which repairs its last search.
#pragma once

#include <memory>

#include "core/grid.h"
#include "mapping/change_detector.h"
#include "planning/dstar_lite.h"
#include "planning/grid_astar.h"
#include "planning/planner.h"
#include "planning/state_validity.h"

namespace volohm::planning {

// Blocked where the abstraction says blocked; unknown counts as free, as it
// does for the FCL checker.
core::Grid<uint8_t> BlockedCells(const core::Grid<mapping::CellState>& cells);

// Points map to the cell of `frame` that contains them. The path is the cell
// centres from the start's cell to the goal's; `length` is the A* cost in
// metres (cells times the cell size), the optimum at grid resolution.
class GridPlanner : public Planner {
 public:
  // Borrows `blocked` (rows x cols of `frame`), which may change between calls
  // and must outlive the planner.
  GridPlanner(const core::Grid<uint8_t>& blocked,
              const mapping::CellFrame& frame,
              Connectivity connectivity = Connectivity::kEight);

  // kInvalidStart/kInvalidGoal for a point off the grid or in a blocked cell.
  PlanResult Plan(const PlanRequest& request) override;

 private:
  const core::Grid<uint8_t>& blocked_;
  mapping::CellFrame frame_;
  Connectivity connectivity_;
};

// Validity as the grid planners see it: a point is valid when the cell of
// `frame` that holds it is free in `blocked` (borrowed, may change).
class GridCellChecker final : public StateValidityChecker {
 public:
  GridCellChecker(const core::Grid<uint8_t>& blocked,
                  const mapping::CellFrame& frame)
      : blocked_(blocked), frame_(frame) {}
  bool IsValid(const Eigen::Vector2d& xy) const override {
    const auto cell = frame_.CellAt(xy.x(), xy.y());
    return cell && blocked_.at(*cell) == 0;
  }

 private:
  const core::Grid<uint8_t>& blocked_;
  mapping::CellFrame frame_;
};

// D* Lite (planning/dstar_lite.h): GridPlanner's paths' costs, from a search
// repaired at each call for the cells of `blocked` that changed since the
// last (found against its own copy) and for the start's move. A new goal
// starts a new search.
class DStarLitePlanner : public Planner {
 public:
  // Borrows `blocked`, as GridPlanner does.
  DStarLitePlanner(const core::Grid<uint8_t>& blocked,
                   const mapping::CellFrame& frame,
                   Connectivity connectivity = Connectivity::kEight);
  ~DStarLitePlanner() override;

  // As GridPlanner's; `stats.iterations` counts this call's expansions.
  PlanResult Plan(const PlanRequest& request) override;

 private:
  const core::Grid<uint8_t>& blocked_;
  mapping::CellFrame frame_;
  Connectivity connectivity_;
  std::unique_ptr<DStarLite> search_;
};

}  // namespace volohm::planning
