#include "mapping/internal/scan_insertion.h"

#include <limits>

namespace volohm::mapping::internal {
namespace {

Eigen::Vector3d ToEigen(const octomap::point3d& p) {
  return {p.x(), p.y(), p.z()};
}

}  // namespace

void ScanInserter::Touch(const octomap::OcTreeKey& key, bool hit) {
  VoxelMirror::Voxel& v = mirror_->At(key);
  if (v.stamp != stamp_) {
    v.stamp = stamp_;
    v.hit = hit;
    keys_.emplace_back(key, &v);
  } else if (hit) {
    v.hit = true;  // an endpoint wins over another ray passing through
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
  if (!ray_) ray_ = std::make_unique<octomap::KeyRay>();
  keys_.clear();
  // The keys of OccupancyOcTreeBase::computeUpdate, in the same arithmetic.
  for (const octomap::point3d& p : cloud) {
    if (max_range < 0.0 || (p - origin).norm() <= max_range) {
      if (tree.computeRayKeys(origin, p, *ray_)) {
        for (const octomap::OcTreeKey& key : *ray_) Touch(key, false);
      }
      octomap::OcTreeKey key;
      if (tree.coordToKeyChecked(p, key)) Touch(key, true);
    } else {
      const octomap::point3d direction = (p - origin).normalized();
      const octomap::point3d end =
          origin + direction * static_cast<float>(max_range);
      if (tree.computeRayKeys(origin, end, *ray_)) {
        for (const octomap::OcTreeKey& key : *ray_) Touch(key, false);
      }
    }
  }

  const float hit_update = tree.getProbHitLog();
  const float miss_update = tree.getProbMissLog();
  const float clamp_min = tree.getClampingThresMinLog();
  const float clamp_max = tree.getClampingThresMaxLog();
  const float occupied_from = tree.getOccupancyThresLog();
  VoxelChanges changes;
  for (const auto& [key, voxel] : keys_) {
    VoxelMirror::Voxel& v = *voxel;
    const float update = v.hit ? hit_update : miss_update;
    // OccupancyOcTreeBase::updateNode's early abort.
    if (v.known && ((update >= 0 && v.log_odds >= clamp_max) ||
                    (update <= 0 && v.log_odds <= clamp_min))) {
      continue;
    }
    // The updated leaf, or the parent it was pruned into: the voxel's value
    // either way.
    const octomap::OcTreeNode* node =
        tree.updateNode(key, update, /*lazy_eval=*/false);
    const bool was_known = v.known;
    const bool was_occupied = v.log_odds >= occupied_from;
    v.known = true;
    v.log_odds = node->getLogOdds();
    const bool occupied = v.log_odds >= occupied_from;
    if (!was_known) {
      (occupied ? changes.discovered : changes.newly_free)
          .push_back(ToEigen(tree.keyToCoord(key)));
    } else if (occupied != was_occupied) {
      (occupied ? changes.occupied : changes.freed)
          .push_back(ToEigen(tree.keyToCoord(key)));
    }
  }
  return changes;
}

}  // namespace volohm::mapping::internal
