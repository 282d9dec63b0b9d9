#include "planning/grid_planner.h"

#include <chrono>

#include "core/check.h"

namespace volohm::planning {

core::Grid<uint8_t> BlockedCells(const core::Grid<mapping::CellState>& cells) {
  core::Grid<uint8_t> blocked(cells.rows(), cells.cols(), 0);
  for (int i = 0; i < cells.size(); ++i) {
    blocked[i] = cells[i] == mapping::CellState::kBlocked ? 1 : 0;
  }
  return blocked;
}

GridPlanner::GridPlanner(const core::Grid<uint8_t>& blocked,
                         const mapping::CellFrame& frame,
                         Connectivity connectivity)
    : blocked_(blocked), frame_(frame), connectivity_(connectivity) {
  frame_.Validate();
  VOLOHM_THROW_UNLESS(
      blocked.rows() == frame.rows && blocked.cols() == frame.cols,
      "grid planner: the grid is " << blocked.rows() << "x" << blocked.cols()
                                   << " cells but its frame is " << frame.rows
                                   << "x" << frame.cols);
}

PlanResult GridPlanner::Plan(const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  auto usable = [&](const std::optional<core::Cell>& cell) {
    return cell && blocked_.at(*cell) == 0;
  };
  const auto start = frame_.CellAt(request.start.x(), request.start.y());
  const auto goal = frame_.CellAt(request.goal.x(), request.goal.y());
  if (!usable(start)) {
    result.status = PlanStatus::kInvalidStart;
  } else if (!usable(goal)) {
    result.status = PlanStatus::kInvalidGoal;
  } else {
    const GridPathResult astar =
        GridAStar(blocked_, *start, *goal, connectivity_);
    result.stats.iterations = astar.expansions;
    if (astar.found) {
      result.status = PlanStatus::kExact;
      result.length = astar.length * frame_.cell_size;
      for (const core::Cell& cell : astar.path) {
        result.path.emplace_back(
            frame_.origin_x + (cell.col + 0.5) * frame_.cell_size,
            frame_.origin_y + (cell.row + 0.5) * frame_.cell_size);
      }
    }
  }
  result.stats.plan_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - t0)
                             .count();
  return result;
}

}  // namespace volohm::planning
