// The decisions of change detection, over cells numbered 0 to n - 1, shared
// by the 2D detector (columns of the height band, ChangeDetector) and the 3D
// one (cubes, ChangeDetector3d). The rules are ChangeDetector's (see
// change_detector.h): hysteresis between `min_voxels` and `max_free_voxels`,
// silent learning of unknown and newly known cells (`settle`), `persistence`
// consecutive insertions and `min_changed_voxels` distinct changed voxels
// before a flip is an event, and a free cell's space seen (a share of one
// layer of its voxels known free at once) before its turning blocked is one.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "mapping/world_model.h"

namespace volohm::mapping {

struct ChangeDetectorOptions {
  // Occupied voxels that make a cell blocked, >= 1.
  int min_voxels = 2;
  // Occupied voxels at most, for a blocked cell to turn free (hysteresis).
  int max_free_voxels = 0;
  // Consecutive insertions a flipped state must hold, >= 1.
  int persistence = 2;
  // Insertions a cell must have been known before it can flip, >= 0.
  int settle = 5;
  // Distinct voxels of the cell that must have changed the same way since its
  // state was last set, before a flip is an event, >= 1. Glancing rays and new
  // viewpoints flip a voxel or two in cluttered scans; an obstacle's face flips
  // many.
  int min_changed_voxels = 5;
  // The share of one layer of a cell's voxels ((cell size / voxel size)^2)
  // that must have been known free at once before the cell turning blocked
  // is an event, in [0, 1].
  double min_free_fraction = 0.25;
  void Validate() const;
};

enum class CellState : char { kUnknown, kFree, kBlocked };

class CellChangeLogic {
 public:
  CellChangeLogic(int cells, const ChangeDetectorOptions& options);

  // One insertion's changes: every voxel that `cell_of` places in a cell has
  // the cell looked at, and a voxel that turned occupied (or free) is
  // evidence for it, counted once however often it flickers with range noise.
  void AddChanges(
      const VoxelChanges& changes, double resolution,
      const std::function<std::optional<int>(const Eigen::Vector3d& voxel)>&
          cell_of);

  // The state of cell `index` by its voxels now (given its reported state,
  // for the hysteresis) and the voxels of it known free.
  struct Measurement {
    CellState state = CellState::kUnknown;
    long free_voxels = 0;
  };
  // The state the counts of a cell give, by the options' hysteresis.
  Measurement Classify(const VoxelCounts& counts, CellState current) const;

  // Decides this insertion: the touched cells, and the cells awaiting
  // confirmation, are measured. `side_voxels` is a cell's side in voxels
  // (cell size / voxel size): min_free_fraction of side^2 must have been
  // seen free. Returns the cells confirmed as changed, in index order
  // (true: turned blocked), and adds their supporting voxels to `voxels`.
  std::vector<std::pair<int, bool>> Decide(
      const std::function<Measurement(int index, CellState current)>& measure,
      double side_voxels, int& voxels);

  // The cell is unknown again, its evidence dropped.
  void Forget(int index) { Settle(index, CellState::kUnknown); }
  CellState state(int index) const { return reported_[index]; }

 private:
  // Sets a cell's state, silently or as an event, and forgets its evidence.
  void Settle(int index, CellState state);

  ChangeDetectorOptions options_;
  std::vector<CellState> reported_;
  // The insertion at which each cell became known.
  std::vector<long> known_since_;
  // The distinct voxels of each cell that turned occupied, and free, since
  // its state was last set (by cell index; a cell without evidence is not
  // there).
  using VoxelSets = std::unordered_map<int, std::unordered_set<uint64_t>>;
  VoxelSets occupied_since_;
  VoxelSets freed_since_;
  // The most voxels of each cell known free at once while it was free.
  std::vector<long> free_seen_;
  long insertions_ = 0;
  std::set<int> touched_;
  struct Pending {
    CellState state = CellState::kUnknown;
    int streak = 0;
    // Held for `persistence` insertions without enough evidence: looked at
    // again only when the cell's voxels change, so that a face seen in a
    // voxel or two from afar (a sparse lidar) and completed up close counts.
    bool waiting = false;
  };
  std::map<int, Pending> pending_;  // by cell index
};

}  // namespace volohm::mapping
