// Grid A* behind the Planner interface, so that it runs wherever an OMPL
// planner does (`volohm plan --planner astar`, the replanner's reference).
#pragma once

#include "core/grid.h"
#include "mapping/change_detector.h"
#include "planning/grid_astar.h"
#include "planning/planner.h"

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

}  // namespace volohm::planning
