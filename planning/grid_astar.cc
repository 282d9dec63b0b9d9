#include "planning/grid_astar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "planning/internal/open_list.h"

namespace volohm::planning {
namespace {

using internal::Open;

constexpr double kSqrt2 = 1.4142135623730951;

double Heuristic(core::Cell a, core::Cell b, Connectivity connectivity) {
  const double dx = std::abs(a.col - b.col), dy = std::abs(a.row - b.row);
  if (connectivity == Connectivity::kFour) return dx + dy;
  return std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy);
}

}  // namespace

GridPathResult GridAStar(const core::Grid<uint8_t>& blocked, core::Cell start,
                         core::Cell goal, Connectivity connectivity) {
  GridPathResult result;
  const auto free = [&](core::Cell c) {
    return blocked.Contains(c) && blocked.at(c) == 0;
  };
  if (!free(start) || !free(goal)) return result;
  const int n = blocked.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  std::priority_queue<Open> open;
  const int start_index = blocked.Index(start),
            goal_index = blocked.Index(goal);
  g[start_index] = 0;
  open.push({Heuristic(start, goal, connectivity), 0, start_index});
  const int moves = connectivity == Connectivity::kEight ? 8 : 4;
  // Orthogonal moves first, then diagonals.
  constexpr int kDr[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  constexpr int kDc[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.index] || top.g > g[top.index]) continue;
    closed[top.index] = 1;
    ++result.expansions;
    if (top.index == goal_index) break;
    const core::Cell cell = blocked.CellOf(top.index);
    for (int k = 0; k < moves; ++k) {
      const core::Cell next{cell.row + kDr[k], cell.col + kDc[k]};
      if (!free(next)) continue;
      const bool diagonal = k >= 4;
      // No corner cutting: both orthogonal neighbours of a diagonal move must
      // be free.
      if (diagonal && (!free({cell.row + kDr[k], cell.col}) ||
                       !free({cell.row, cell.col + kDc[k]}))) {
        continue;
      }
      const int index = blocked.Index(next);
      const double cost = g[top.index] + (diagonal ? kSqrt2 : 1.0);
      if (cost < g[index]) {
        g[index] = cost;
        parent[index] = top.index;
        open.push({cost + Heuristic(next, goal, connectivity), cost, index});
      }
    }
  }
  if (!closed[goal_index]) return result;
  result.found = true;
  result.length = g[goal_index];
  for (int i = goal_index; i != -1; i = parent[i])
    result.path.push_back(blocked.CellOf(i));
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace volohm::planning
