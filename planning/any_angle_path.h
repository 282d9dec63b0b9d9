// Any-angle shortest paths on an occupancy grid: Lazy Theta* (Nash, Koenig and
// Tovey, 2010), whose paths run straight between any two points that see each
// other, so that an any-angle path (a sampling planner's) is measured against
// an any-angle optimum rather than an octile one. Lazy Theta* is not exact: on
// grids its paths are within about 1% of the true shortest.
//
// Points are in grid units: cell (row, col) covers x in [col, col + 1) and y
// in [row, row + 1).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/grid.h"

namespace volohm::planning {

struct AnyAnglePathResult {
  bool found = false;
  double length = 0;                  // grid units
  std::vector<Eigen::Vector2d> path;  // from `from` to `to`; empty if none
};

// The shortest path on `blocked` (non-zero = blocked) from the point `from`
// to the point `to`, moving between cells through shared sides (no corner
// cutting). A point outside the grid or in a blocked cell gives found =
// false.
AnyAnglePathResult AnyAnglePath(const core::Grid<uint8_t>& blocked,
                                const Eigen::Vector2d& from,
                                const Eigen::Vector2d& to);

// Whether the segment from `a` to `b` crosses only free cells; through a
// corner it passes exactly, one of the two cells beside it must be free.
bool LineOfSight(const core::Grid<uint8_t>& blocked, const Eigen::Vector2d& a,
                 const Eigen::Vector2d& b);

}  // namespace volohm::planning
