#include "planning/any_angle_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "planning/internal/open_list.h"

namespace volohm::planning {
namespace {

using internal::Open;

bool Free(const core::Grid<uint8_t>& blocked, core::Cell c) {
  return blocked.Contains(c) && blocked.at(c) == 0;
}

core::Cell CellOfPoint(const Eigen::Vector2d& p) {
  return {static_cast<int>(std::floor(p.y())),
          static_cast<int>(std::floor(p.x()))};
}

}  // namespace

bool LineOfSight(const core::Grid<uint8_t>& blocked, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b) {
  core::Cell cell = CellOfPoint(a);
  const core::Cell end = CellOfPoint(b);
  if (!Free(blocked, cell) || !Free(blocked, end)) return false;
  const Eigen::Vector2d d = b - a;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  // Amanatides and Woo's walk: the ray parameter at the next vertical and
  // horizontal cell side, and its increment per cell.
  double next_x =
      d.x() == 0 ? kInf
                 : ((step_x > 0 ? cell.col + 1 : cell.col) - a.x()) / d.x();
  double next_y =
      d.y() == 0 ? kInf
                 : ((step_y > 0 ? cell.row + 1 : cell.row) - a.y()) / d.y();
  const double delta_x = d.x() == 0 ? kInf : std::abs(1 / d.x());
  const double delta_y = d.y() == 0 ? kInf : std::abs(1 / d.y());
  constexpr double kCorner = 1e-12;  // both sides cross at once
  const int steps =
      std::abs(end.col - cell.col) + std::abs(end.row - cell.row) + 2;
  for (int i = 0; i < steps && !(cell == end); ++i) {
    if (std::abs(next_x - next_y) <= kCorner) {
      // Through a corner: touching one blocked cell's corner is allowed
      // (the cells are the robot's configuration space), squeezing between
      // two is not.
      if (!Free(blocked, {cell.row, cell.col + step_x}) &&
          !Free(blocked, {cell.row + step_y, cell.col})) {
        return false;
      }
      cell = {cell.row + step_y, cell.col + step_x};
      next_x += delta_x;
      next_y += delta_y;
    } else if (next_x < next_y) {
      cell.col += step_x;
      next_x += delta_x;
    } else {
      cell.row += step_y;
      next_y += delta_y;
    }
    if (!Free(blocked, cell)) return false;
  }
  return cell == end;
}

AnyAnglePathResult AnyAnglePath(const core::Grid<uint8_t>& blocked,
                                const Eigen::Vector2d& from,
                                const Eigen::Vector2d& to) {
  AnyAnglePathResult result;
  const core::Cell start = CellOfPoint(from), goal = CellOfPoint(to);
  if (!Free(blocked, start) || !Free(blocked, goal)) return result;
  if (LineOfSight(blocked, from, to)) {
    result.found = true;
    result.length = (to - from).norm();
    result.path = {from, to};
    return result;
  }
  const int n = blocked.size();
  const int start_index = blocked.Index(start),
            goal_index = blocked.Index(goal);
  // A node stands at its cell's centre; the start and goal at their points.
  const auto position = [&](int index) -> Eigen::Vector2d {
    if (index == start_index) return from;
    if (index == goal_index) return to;
    const core::Cell c = blocked.CellOf(index);
    return {c.col + 0.5, c.row + 0.5};
  };
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  std::priority_queue<Open> open;
  g[start_index] = 0;
  parent[start_index] = start_index;
  open.push({(to - from).norm(), 0, start_index});
  constexpr int kDr[8] = {-1, 1, 0, 0, -1, -1, 1, 1};
  constexpr int kDc[8] = {0, 0, -1, 1, -1, 1, -1, 1};
  // Calls visit(neighbour index) for the 8 neighbours reachable without
  // cutting a corner.
  const auto for_each_neighbour = [&](int index, auto&& visit) {
    const core::Cell c = blocked.CellOf(index);
    for (int k = 0; k < 8; ++k) {
      const core::Cell next{c.row + kDr[k], c.col + kDc[k]};
      if (!Free(blocked, next)) continue;
      if (k >= 4 && (!Free(blocked, {c.row + kDr[k], c.col}) ||
                     !Free(blocked, {c.row, c.col + kDc[k]}))) {
        continue;
      }
      visit(blocked.Index(next));
    }
  };
  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
    const int s = top.index;
    if (closed[s] || top.g > g[s]) continue;
    // Lazy Theta*: the parent was assumed visible; if it is not, the best
    // closed neighbour becomes the parent.
    if (s != start_index &&
        !LineOfSight(blocked, position(parent[s]), position(s))) {
      g[s] = std::numeric_limits<double>::infinity();
      for_each_neighbour(s, [&](int m) {
        if (!closed[m]) return;
        const double cost = g[m] + (position(m) - position(s)).norm();
        if (cost < g[s]) {
          g[s] = cost;
          parent[s] = m;
        }
      });
    }
    closed[s] = 1;
    if (s == goal_index) break;
    const int p = parent[s];
    for_each_neighbour(s, [&](int m) {
      if (closed[m]) return;
      const double cost = g[p] + (position(p) - position(m)).norm();
      if (cost < g[m]) {
        g[m] = cost;
        parent[m] = p;
        open.push({cost + (to - position(m)).norm(), cost, m});
      }
    });
  }
  if (!closed[goal_index]) return result;
  result.found = true;
  result.length = g[goal_index];
  for (int i = goal_index;; i = parent[i]) {
    result.path.push_back(position(i));
    if (i == start_index) break;
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

}  // namespace volohm::planning
