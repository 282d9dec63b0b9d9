#include "planning/grid_astar_3d.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>

#include "planning/internal/open_list.h"

namespace volohm::planning {
namespace {

using core::Cell3;
using internal::Open;

constexpr double kSqrt2 = 1.4142135623730951;
constexpr double kSqrt3 = 1.7320508075688772;

// The cost of the unconstrained 26-connected (or 6-connected) path: with the
// offsets sorted a >= b >= c, c body diagonals, b - c face diagonals and
// a - b straight moves. Consistent, so A* closes each cell once.
double Heuristic(Cell3 a, Cell3 b, Connectivity3d connectivity) {
  double d[3] = {static_cast<double>(std::abs(a.layer - b.layer)),
                 static_cast<double>(std::abs(a.row - b.row)),
                 static_cast<double>(std::abs(a.col - b.col))};
  if (connectivity == Connectivity3d::kSix) return d[0] + d[1] + d[2];
  std::sort(d, d + 3);
  return kSqrt3 * d[0] + kSqrt2 * (d[1] - d[0]) + (d[2] - d[1]);
}

}  // namespace

GridPath3dResult GridAStar3d(const core::Grid3<uint8_t>& blocked, Cell3 start,
                             Cell3 goal, Connectivity3d connectivity) {
  GridPath3dResult result;
  const auto free = [&](Cell3 c) {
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
  const std::vector<core::Move3>& moves =
      core::Moves3(connectivity == Connectivity3d::kTwentySix);
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    if (closed[top.index] || top.g > g[top.index]) continue;
    closed[top.index] = 1;
    ++result.expansions;
    if (top.index == goal_index) break;
    const Cell3 cell = blocked.CellOf(top.index);
    for (const core::Move3& m : moves) {
      // No corner cutting: every cell of the move's bounding box is free.
      if (!core::MoveIsClear(cell, m, free)) continue;
      const Cell3 next = m.From(cell);
      const int index = blocked.Index(next);
      const double cost = g[top.index] + m.cost();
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
