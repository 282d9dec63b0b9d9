// Turns the voxel changes of the world model into Om events over abstract grid
// cells. A cell turns blocked when at least `min_voxels` occupied voxels lie in
// its column (within the height band), and turns free again only when at most
// `max_free_voxels` remain (hysteresis: noise that flickers a few boundary
// voxels does not flip it); a cell with no known voxel is unknown. Newly
// observed space only teaches the detector the map: a cell's state may then
// change silently. A flip is an Om event only when voxels of the cell really
// changed the same way (free -> occupied for blocked, occupied -> free for
// free), and only once the new state has held for `persistence` consecutive
// insertions and enough of its voxels changed (a flip short of that evidence
// waits, looked at again whenever the cell's voxels change), and only in a cell
// known for at least `settle` insertions (the first scans of a place refine
// it), so that sensor noise on a static world produces no events. A free cell
// turning blocked is a change only when its free space was seen:
// `min_free_fraction` of one layer of its voxels known free at once. The face
// of a static obstacle fills its cell; rays that graze it see a strip of free
// voxels in front, then hit it: first sight of a static face, which is map
// refinement, not change.
//
// Resolution limit: an obstacle face that lies exactly on a cell boundary,
// which is also a voxel boundary, smears by range noise into the neighbour's
// boundary voxels, so the neighbour can be reported too; a face inset by two
// noise SDs is not.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "core/grid.h"
#include "mapping/cell_change_logic.h"
#include "mapping/world_model.h"

namespace volohm::mapping {

// Where the abstract cells lie: cell (row, col) covers x in [x0 + col s, x0 +
// (col + 1) s) and y in [y0 + row s, y0 + (row + 1) s), for z in [z_min,
// z_max].
struct CellFrame {
  double origin_x = 0;
  double origin_y = 0;
  double cell_size = 1.0;
  int rows = 1;
  int cols = 1;
  double z_min = 0.05;
  double z_max = 2.0;
  void Validate() const;

  std::optional<core::Cell> CellAt(double x, double y) const;
};

struct CellChange {
  core::Cell cell;
  bool blocked = false;  // true: the cell became blocked; false: it became free
};

struct OmEvent {
  std::vector<CellChange> cells;
  int voxels = 0;            // changed voxels behind the event
  double detected_time = 0;  // when the insertion that confirmed it happened
  double true_change_time = NAN;  // when the world really changed, when known
  double latency() const { return detected_time - true_change_time; }
  // Whether any changed cell lies on `route`.
  bool Intersects(const std::vector<core::Cell>& route) const;
  // Whether any changed cell lies under the polyline `path` (world x, y in
  // metres), which is sampled every quarter cell.
  bool IntersectsPath(const std::vector<Eigen::Vector2d>& path,
                      const CellFrame& frame) const;
};

class ChangeDetector {
 public:
  ChangeDetector(const CellFrame& frame,
                 const ChangeDetectorOptions& options = {});

  // Considers one insertion's changes at simulated time `time`; returns the
  // event when cells are confirmed. Only cells under changed voxels, and cells
  // awaiting confirmation, are looked at.
  std::optional<OmEvent> Observe(const WorldModel& model,
                                 const VoxelChanges& changes, double time);

  // The belief forgot these cells (WorldModel::Forget): they are unknown
  // again, so that seeing them anew is learning the map, not a change.
  void Forget(const std::vector<core::Cell>& cells);

  // Records when the world truly changed (the simulator knows; a robot would
  // not), so that events carry their detection latency.
  void NoteTrueChange(double time) { true_change_time_ = time; }

  CellState state(core::Cell cell) const {
    return logic_.state(grid_.Index(cell));
  }
  const CellFrame& frame() const { return frame_; }

 private:
  CellChangeLogic::Measurement Measure(const WorldModel& model, core::Cell cell,
                                       CellState current) const;

  CellFrame frame_;
  core::Grid<char> grid_;  // the cells' numbering (row-major)
  CellChangeLogic logic_;
  double true_change_time_ = NAN;
};

}  // namespace volohm::mapping
