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

namespace {

void CheckFrame(const core::Grid<uint8_t>& blocked,
                const mapping::CellFrame& frame) {
  frame.Validate();
  VOLOHM_THROW_UNLESS(
      blocked.rows() == frame.rows && blocked.cols() == frame.cols,
      "grid planner: the grid is " << blocked.rows() << "x" << blocked.cols()
                                   << " cells but its frame is " << frame.rows
                                   << "x" << frame.cols);
}

// One grid plan: the request's cells checked, `search` run between them, its
// cells turned into centres, all timed.
template <typename Search>
PlanResult PlanOnGrid(const core::Grid<uint8_t>& blocked,
                      const mapping::CellFrame& frame,
                      const PlanRequest& request, Search&& search) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  auto usable = [&](const std::optional<core::Cell>& cell) {
    return cell && blocked.at(*cell) == 0;
  };
  const auto start = frame.CellAt(request.start.x(), request.start.y());
  const auto goal = frame.CellAt(request.goal.x(), request.goal.y());
  if (!usable(start)) {
    result.status = PlanStatus::kInvalidStart;
  } else if (!usable(goal)) {
    result.status = PlanStatus::kInvalidGoal;
  } else {
    const GridPathResult found = search(*start, *goal);
    result.stats.iterations = found.expansions;
    if (found.found) {
      result.status = PlanStatus::kExact;
      result.length = found.length * frame.cell_size;
      for (const core::Cell& cell : found.path) {
        result.path.emplace_back(
            frame.origin_x + (cell.col + 0.5) * frame.cell_size,
            frame.origin_y + (cell.row + 0.5) * frame.cell_size);
      }
    }
  }
  result.stats.plan_ms = std::chrono::duration<double, std::milli>(
                             std::chrono::steady_clock::now() - t0)
                             .count();
  return result;
}

}  // namespace

GridPlanner::GridPlanner(const core::Grid<uint8_t>& blocked,
                         const mapping::CellFrame& frame,
                         Connectivity connectivity)
    : blocked_(blocked), frame_(frame), connectivity_(connectivity) {
  CheckFrame(blocked, frame);
}

PlanResult GridPlanner::Plan(const PlanRequest& request) {
  return PlanOnGrid(blocked_, frame_, request,
                    [&](core::Cell start, core::Cell goal) {
                      return GridAStar(blocked_, start, goal, connectivity_);
                    });
}

DStarLitePlanner::DStarLitePlanner(const core::Grid<uint8_t>& blocked,
                                   const mapping::CellFrame& frame,
                                   Connectivity connectivity)
    : blocked_(blocked), frame_(frame), connectivity_(connectivity) {
  CheckFrame(blocked, frame);
}

DStarLitePlanner::~DStarLitePlanner() = default;

PlanResult DStarLitePlanner::Plan(const PlanRequest& request) {
  return PlanOnGrid(
      blocked_, frame_, request, [&](core::Cell start, core::Cell goal) {
        if (!search_ || search_->goal() != goal) {
          search_ = std::make_unique<DStarLite>(blocked_, goal, connectivity_);
        } else {
          for (int i = 0; i < blocked_.size(); ++i) {
            if ((search_->blocked()[i] != 0) != (blocked_[i] != 0)) {
              search_->SetBlocked(blocked_.CellOf(i), blocked_[i] != 0);
            }
          }
        }
        return search_->PlanFrom(start);
      });
}

}  // namespace volohm::planning
