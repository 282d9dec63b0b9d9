// OctoMap's insertPointCloud (OccupancyOcTreeBase::computeUpdate, then one
// updateNode per distinct key, an endpoint's hit winning over another ray's
// miss) with its change detection, built to leave the same tree and report the
// same changes, faster: the keys are the same (OctoMap's computeRayKeys walk,
// replayed in its arithmetic, and coordToKeyChecked), but each is looked up
// in a VoxelMirror as it is walked: a pass through a voxel already clamped
// free is dropped at once (OctoMap's early abort, without a search from the
// root), the rest are de-duplicated by a stamp instead of two hash sets, and
// a voxel's state before and after its update is read from the mirror
// instead of a hash map of changed keys and a search per change. Each leaf is
// updated lazily, and the inner nodes above the scan's leaves are pruned or
// updated once, bottom up, after the last: OctoMap's eager updateNode does
// that once per leaf below them. Each key is updated once per scan, so the
// order of the updates does not change the tree
// (tests/mapping/scan_insertion_test.cc holds it, node for node, to OctoMap's
// own insertion). Internal to mapping/.
#pragma once

#include <octomap/OcTree.h>

#include <optional>
#include <vector>

#include "mapping/internal/voxel_mirror.h"
#include "mapping/world_model.h"

namespace volohm::mapping::internal {

class ScanInserter {
 public:
  // Inserts `cloud` seen from `origin` into `tree` as insertPointCloud(cloud,
  // origin, max_range) would, and returns the voxels whose state changed. The
  // tree must have changed only through this inserter since the last call,
  // or Invalidate() must have been called.
  VoxelChanges Insert(octomap::OcTree& tree, const octomap::Pointcloud& cloud,
                      const octomap::point3d& origin, double max_range);

  // The tree was changed another way: the mirror is rebuilt at the next
  // insertion.
  void Invalidate() { mirror_.reset(); }

  // The mirror of the tree as of the last insertion, or null when there is
  // none (none yet, or invalidated since).
  const VoxelMirror* mirror() const { return mirror_ ? &*mirror_ : nullptr; }

 private:
  // Files `key` for this scan, once: a hit, or a ray passing through.
  void File(const VoxelMirror::Slot& slot, const octomap::OcTreeKey& key,
            bool hit);

  std::optional<VoxelMirror> mirror_;
  uint32_t stamp_ = 0;
  // This scan's distinct keys, and their voxels.
  std::vector<std::pair<octomap::OcTreeKey, VoxelMirror::Slot>> keys_;
  // The paths (PathOf) of the leaves this scan updated.
  std::vector<uint64_t> paths_;
};

}  // namespace volohm::mapping::internal
