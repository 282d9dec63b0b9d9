#include "mapping/internal/scan_insertion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace volohm::mapping::internal {
namespace {

Eigen::Vector3d ToEigen(const octomap::point3d& p) {
  return {p.x(), p.y(), p.z()};
}

// OcTreeBaseImpl::computeRayKeys(origin, end, ray), step for step (its
// warning aside), calling visit(key) for each key it would put in `ray`
// (none when either end lies outside the tree).
template <class Visit>
void ForEachRayKey(const octomap::OcTree& tree, const octomap::point3d& origin,
                   const octomap::point3d& end, Visit&& visit) {
  octomap::OcTreeKey key_origin, key_end;
  if (!tree.coordToKeyChecked(origin, key_origin) ||
      !tree.coordToKeyChecked(end, key_end)) {
    return;
  }
  if (key_origin == key_end) return;  // the same voxel: no free space
  visit(key_origin);
  octomap::point3d direction = end - origin;
  const float length = static_cast<float>(direction.norm());
  direction /= length;
  const double resolution = tree.getResolution();
  // OctoMap keeps step, tMax and tDelta in arrays indexed by axis; here they
  // are one variable each (registers), with the same values.
  struct Axis {
    int step = 0;
    double t_max = std::numeric_limits<double>::max();
    double t_delta = std::numeric_limits<double>::max();
  };
  Axis axes[3];
  for (unsigned i = 0; i < 3; ++i) {
    Axis& a = axes[i];
    a.step = direction(i) > 0.0 ? 1 : direction(i) < 0.0 ? -1 : 0;
    if (a.step != 0) {
      double border = tree.keyToCoord(key_origin[i]);
      border += static_cast<float>(a.step * resolution * 0.5);
      a.t_max = (border - origin(i)) / direction(i);
      a.t_delta = resolution / std::fabs(direction(i));
    }
  }
  double tx = axes[0].t_max, ty = axes[1].t_max, tz = axes[2].t_max;
  const double dx = axes[0].t_delta, dy = axes[1].t_delta, dz = axes[2].t_delta;
  const int sx = axes[0].step, sy = axes[1].step, sz = axes[2].step;
  uint16_t kx = key_origin[0], ky = key_origin[1], kz = key_origin[2];
  if (sz == 0) {
    // A level ray (a planar lidar's): tz stays at the largest double, so
    // OctoMap's choice is x when tx < ty, else y, and the least tMax is
    // min(tx, ty).
    const bool level_end = kz == key_end[2];
    while (true) {
      if (tx < ty) {
        kx = static_cast<uint16_t>(kx + sx);
        tx += dx;
      } else {
        ky = static_cast<uint16_t>(ky + sy);
        ty += dy;
      }
      if (level_end && kx == key_end[0] && ky == key_end[1]) return;
      if (std::min(tx, ty) > length) return;
      visit(octomap::OcTreeKey(kx, ky, kz));
    }
  }
  while (true) {
    if (tx < ty) {
      if (tx < tz) {
        kx = static_cast<uint16_t>(kx + sx);
        tx += dx;
      } else {
        kz = static_cast<uint16_t>(kz + sz);
        tz += dz;
      }
    } else if (ty < tz) {
      ky = static_cast<uint16_t>(ky + sy);
      ty += dy;
    } else {
      kz = static_cast<uint16_t>(kz + sz);
      tz += dz;
    }
    if (kx == key_end[0] && ky == key_end[1] && kz == key_end[2]) return;
    // Past the end by accumulated rounding: OctoMap stops too.
    if (std::min(std::min(tx, ty), tz) > length) return;
    visit(octomap::OcTreeKey(kx, ky, kz));
  }
}

// OccupancyOcTreeBase::updateNode(key, update, lazy_eval = true) without its
// search from the root for the early abort (the mirror has made it): the
// descent of updateNodeRecurs, expanding a pruned node and creating a missing
// child as it does, then the leaf's update. The tree's change detection is
// off (WorldModel's trees).
octomap::OcTreeNode* UpdateLeafLazily(octomap::OcTree& tree,
                                      const octomap::OcTreeKey& key,
                                      float update) {
  octomap::OcTreeNode* node = tree.getRoot();
  if (node == nullptr) return tree.updateNode(key, update, true);
  const unsigned leaf_depth = tree.getTreeDepth();
  bool just_created = false;
  for (unsigned depth = 0; depth < leaf_depth; ++depth) {
    const unsigned child =
        octomap::computeChildIdx(key, leaf_depth - 1 - depth);
    bool created = false;
    if (!tree.nodeChildExists(node, child)) {
      if (!tree.nodeHasChildren(node) && !just_created) {
        tree.expandNode(node);
      } else {
        tree.createNodeChild(node, child);
        created = true;
      }
    }
    node = tree.getNodeChild(node, child);
    just_created = created;
  }
  tree.updateNodeLogOdds(node, update);
  return node;
}

// The key's path from the root as a number: three bits a level (OctoMap's
// child index: x, then y, then z), the root's child first. Sorted, the keys
// under any node are contiguous.
uint64_t PathOf(const octomap::OcTreeKey& key, unsigned depth) {
  uint64_t path = 0;
  for (int bit = static_cast<int>(depth) - 1; bit >= 0; --bit) {
    path = path << 3 | octomap::computeChildIdx(key, bit);
  }
  return path;
}

// What OctoMap's eager updateNode does on the way back up from each leaf, done
// once per inner node over the sorted paths of the leaves updated under
// `node` (at `depth`): each child first, then the node is pruned if its
// children allow, else takes their largest log-odds. The tree it leaves is
// the one updating each leaf eagerly leaves, since a node's pruning and value
// depend only on its children's.
void UpdateInnerNodes(octomap::OcTree& tree, octomap::OcTreeNode* node,
                      unsigned depth, const uint64_t* begin,
                      const uint64_t* end) {
  const unsigned leaf_depth = tree.getTreeDepth();
  if (depth == leaf_depth) return;
  const unsigned shift = 3 * (leaf_depth - 1 - depth);
  for (const uint64_t* first = begin; first != end;) {
    const unsigned child = (*first >> shift) & 7;
    const uint64_t* last = first;
    while (last != end && ((*last >> shift) & 7) == child) ++last;
    UpdateInnerNodes(tree, tree.getNodeChild(node, child), depth + 1, first,
                     last);
    first = last;
  }
  if (!tree.pruneNode(node)) node->updateOccupancyChildren();
}

}  // namespace

void ScanInserter::File(const VoxelMirror::Slot& slot,
                        const octomap::OcTreeKey& key, bool hit) {
  if (slot.stamp() != stamp_) {
    slot.stamp() = stamp_;
    slot.flags() = hit ? slot.flags() | VoxelMirror::kHit
                       : slot.flags() & ~VoxelMirror::kHit;
    keys_.emplace_back(key, slot);
  } else if (hit) {
    slot.flags() |= VoxelMirror::kHit;  // an endpoint wins over a pass
  }
}

VoxelChanges ScanInserter::Insert(octomap::OcTree& tree,
                                  const octomap::Pointcloud& cloud,
                                  const octomap::point3d& origin,
                                  double max_range) {
  if (stamp_ == std::numeric_limits<uint32_t>::max()) {
    mirror_.reset();  // the rebuilt one starts its stamps at 0
    stamp_ = 0;
  }
  ++stamp_;
  if (!mirror_) mirror_.emplace(tree);
  keys_.clear();
  const float hit_update = tree.getProbHitLog();
  const float miss_update = tree.getProbMissLog();
  const float clamp_max = tree.getClampingThresMaxLog();
  // A ray passing through a voxel already clamped free changes nothing
  // (OctoMap's early abort, without its search), whether or not this scan
  // also hits it (which files it as a hit).
  const bool miss_aborts = miss_update <= 0;
  const auto pass = [&](const octomap::OcTreeKey& key) {
    const VoxelMirror::Slot slot = mirror_->At(key);
    if (miss_aborts && (slot.flags() & VoxelMirror::kClampedFree)) return;
    File(slot, key, false);
  };
  // The keys of OccupancyOcTreeBase::computeUpdate, in the same arithmetic.
  for (const octomap::point3d& p : cloud) {
    if (max_range < 0.0 || (p - origin).norm() <= max_range) {
      ForEachRayKey(tree, origin, p, pass);
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) File(mirror_->At(key), key, true);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      ForEachRayKey(tree, origin,
                    origin + direction * static_cast<float>(max_range), pass);
    }
  }

  const float clamp_min = tree.getClampingThresMinLog();
  const float occupied_from = tree.getOccupancyThresLog();
  VoxelChanges changes;
  const unsigned depth = tree.getTreeDepth();
  paths_.clear();
  for (const auto& [key, slot] : keys_) {
    const uint8_t flags = slot.flags();
    const bool was_known = flags & VoxelMirror::kKnown;
    const float before = slot.log_odds();
    const float update = (flags & VoxelMirror::kHit) ? hit_update : miss_update;
    // OccupancyOcTreeBase::updateNode's early abort.
    if (was_known && ((update >= 0 && before >= clamp_max) ||
                      (update <= 0 && before <= clamp_min))) {
      continue;
    }
    // The leaf alone (lazily): its ancestors are updated once, below.
    const octomap::OcTreeNode* node = UpdateLeafLazily(tree, key, update);
    paths_.push_back(PathOf(key, depth));
    mirror_->Set(slot, node->getLogOdds());
    const bool was_occupied = before >= occupied_from;
    const bool occupied = slot.log_odds() >= occupied_from;
    if (!was_known) {
      (occupied ? changes.discovered : changes.newly_free)
          .push_back(ToEigen(tree.keyToCoord(key)));
    } else if (occupied != was_occupied) {
      (occupied ? changes.occupied : changes.freed)
          .push_back(ToEigen(tree.keyToCoord(key)));
    }
  }
  if (!paths_.empty()) {
    std::sort(paths_.begin(), paths_.end());
    UpdateInnerNodes(tree, tree.getRoot(), 0, paths_.data(),
                     paths_.data() + paths_.size());
  }
  return changes;
}

}  // namespace volohm::mapping::internal
