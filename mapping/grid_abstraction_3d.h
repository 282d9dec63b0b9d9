// The 3D picture of the octree that a drone's learner plans over: a layered
// grid of cells (CellFrame3d), each judged from where the drone would hover,
// its centre. A cell's sample is the set of voxels whose centres lie within
// the drone's radius of the cell's centre, and the voxel holding the centre.
// The cell is blocked when a voxel of its sample is occupied, free when none
// is and at least half of them are known free, unknown otherwise. Updates are
// incremental: a changed voxel recomputes only the cells whose sample may
// hold it.
#pragma once

#include <vector>

#include "core/grid3.h"
#include "mapping/cell_change_logic.h"
#include "mapping/cell_frame_3d.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

struct GridAbstraction3dOptions {
  CellFrame3d frame;
  double drone_radius = 0.0;  // metres, >= 0 and below the cell size
  void Validate() const;
};

class GridAbstraction3d {
 public:
  // Judges every cell from the octree.
  GridAbstraction3d(const WorldModel& model,
                    const GridAbstraction3dOptions& options);

  // Recomputes the cells whose samples may hold a voxel of `changes` (after an
  // insertion into `model`). Returns the cells whose state changed.
  std::vector<core::Cell3> Update(const WorldModel& model,
                                  const VoxelChanges& changes);

  const core::Grid3<CellState>& cells() const { return cells_; }
  const GridAbstraction3dOptions& options() const { return options_; }
  // Cells judged by the last Update, for benchmarks and tests.
  int cells_recomputed() const { return cells_recomputed_; }

 private:
  CellState Judge(const WorldModel& model, core::Cell3 cell) const;

  GridAbstraction3dOptions options_;
  core::Grid3<CellState> cells_;
  std::vector<int> stamps_;  // per cell: the Update that last judged it
  int stamp_ = 0;
  int cells_recomputed_ = 0;
};

}  // namespace volohm::mapping
