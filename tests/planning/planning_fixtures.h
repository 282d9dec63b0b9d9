// Small worlds for the planning tests: grids written as text ('#' blocked),
// and their ground-truth octrees.
#pragma once

#include <string>
#include <vector>

#include "core/grid.h"
#include "mapping/map_files.h"
#include "mapping/world_model.h"

namespace volohm::planning::testing {

// Row 0 is the first string; cell (row, col) covers x in [col, col + 1) and y
// in [row, row + 1) metres.
inline core::Grid<uint8_t> ParseGrid(const std::vector<std::string>& rows) {
  core::Grid<uint8_t> grid(static_cast<int>(rows.size()),
                           static_cast<int>(rows[0].size()), 0);
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      grid.at({r, c}) = rows[r][c] == '#' ? 1 : 0;
    }
  }
  return grid;
}

// 1 m cells, 1 m tall obstacles, voxels of 0.25 m.
inline mapping::WorldModel OctreeOf(const core::Grid<uint8_t>& grid) {
  return mapping::GridToOctree(grid, mapping::GridWorldOptions{}, 0.25);
}

}  // namespace volohm::planning::testing
