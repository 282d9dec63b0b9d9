// Change detection in three dimensions: the voxel changes of the world model
// become Om events over the cubes of a CellFrame3d, by the rules of the 2D
// detector (change_detector.h, decided in cell_change_logic.h) with a cube in
// place of a column: a cube turns blocked when `min_voxels` of its voxels are
// occupied, and a flip is an event only with enough voxels changed the same
// way, held for `persistence` insertions, in a cube known for `settle` of
// them, whose free space was seen before it turned blocked.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "core/grid3.h"
#include "mapping/cell_change_logic.h"
#include "mapping/cell_frame_3d.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

struct CellChange3 {
  core::Cell3 cell;
  bool blocked = false;  // true: the cell became blocked; false: it became free
};

struct OmEvent3d {
  std::vector<CellChange3> cells;
  int voxels = 0;            // changed voxels behind the event
  double detected_time = 0;  // when the insertion that confirmed it happened
  double true_change_time = NAN;  // when the world really changed, when known
  double latency() const { return detected_time - true_change_time; }
};

class ChangeDetector3d {
 public:
  ChangeDetector3d(const CellFrame3d& frame,
                   const ChangeDetectorOptions& options = {});

  // Considers one insertion's changes at simulated time `time`; returns the
  // event when cubes are confirmed.
  std::optional<OmEvent3d> Observe(const WorldModel& model,
                                   const VoxelChanges& changes, double time);

  // The belief forgot these cells: they are unknown again.
  void Forget(const std::vector<core::Cell3>& cells);
  // Records when the world truly changed, for the events' latency.
  void NoteTrueChange(double time) { true_change_time_ = time; }

  CellState state(core::Cell3 cell) const {
    return logic_.state(grid_.Index(cell));
  }
  const CellFrame3d& frame() const { return frame_; }

 private:
  CellFrame3d frame_;
  core::Grid3<char> grid_;  // the cells' numbering
  CellChangeLogic logic_;
  double true_change_time_ = NAN;
};

}  // namespace volohm::mapping
