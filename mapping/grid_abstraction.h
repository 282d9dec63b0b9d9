// The 2D picture of the octree that the learner plans over. The height band is
// projected onto a grid at the octree's resolution the way octomap_server does
// it: a column with any occupied voxel is occupied (occupied wins), one with
// only free voxels is free, one with no known voxel stays unknown. The
// projection is then coarsened into abstract cells, with the robot radius
// inflated: a cell is blocked when an occupied column lies within the radius of
// its footprint, free when at least half its columns are known and free,
// unknown otherwise. Updates are incremental: only the columns under changed
// voxels, and the abstract cells within reach of them, are recomputed.
#pragma once

#include <vector>

#include "core/grid.h"
#include "mapping/change_detector.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

struct GridAbstractionOptions {
  CellFrame frame;            // the abstract cells and the height band
  double robot_radius = 0.0;  // metres, >= 0
  void Validate() const;
};

class GridAbstraction {
 public:
  // Builds both grids from the whole octree in one pass over its leaves in the
  // band.
  GridAbstraction(const WorldModel& model,
                  const GridAbstractionOptions& options);

  // Recomputes the columns under `changes` and the abstract cells they reach.
  // Returns the abstract cells whose state changed.
  std::vector<core::Cell> Update(const WorldModel& model,
                                 const VoxelChanges& changes);

  const core::Grid<CellState>& projection() const { return projection_; }
  const core::Grid<CellState>& cells() const { return cells_; }
  double column_size() const { return column_size_; }
  // Work done by the last Update, for benchmarks and tests.
  int columns_recomputed() const { return columns_recomputed_; }
  int cells_recomputed() const { return cells_recomputed_; }

 private:
  CellState ProjectColumn(const WorldModel& model, int row, int col) const;
  CellState Coarsen(core::Cell cell) const;
  // Whether occupied column (r, c), on the boundary of the footprint
  // [r0, r1] x [c0, c1], is the smear of a face across that boundary.
  bool IsBoundarySmear(int r, int c, int r0, int r1, int c0, int c1) const;
  // The projection columns a cell's inflated footprint covers, clipped to the
  // grid.
  void ColumnRange(core::Cell cell, double pad, int& r0, int& r1, int& c0,
                   int& c1) const;

  GridAbstractionOptions options_;
  double column_size_;
  core::Grid<CellState> projection_;
  core::Grid<CellState> cells_;
  int columns_recomputed_ = 0;
  int cells_recomputed_ = 0;
};

}  // namespace volohm::mapping
