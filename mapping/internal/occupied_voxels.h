// A bitset of an octree's occupied voxels over their bounding box of keys, and
// OctoMap's castRay (unknown space free) walked over it: the same voxels in
// the same order, in the same arithmetic, a bit read where OctoMap searches
// the tree from its root. For a tree that no longer changes: the bitset is a
// copy. Internal to mapping/.
#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace volohm::mapping::internal {

class OccupiedVoxels {
 public:
  // The most voxels the bounding box may hold (256 MB of bits).
  static constexpr uint64_t kMaxVoxels = uint64_t{1} << 31;

  // Nothing when the occupied voxels' box holds more than kMaxVoxels.
  static std::unique_ptr<OccupiedVoxels> Of(const octomap::OcTree& tree);

  // Whether OctoMap's search(key) finds an occupied node.
  bool Occupied(const octomap::OcTreeKey& key) const {
    const int x = key[0] - lo_[0], y = key[1] - lo_[1], z = key[2] - lo_[2];
    if (x < 0 || y < 0 || z < 0 || x >= size_[0] || y >= size_[1] ||
        z >= size_[2]) {
      return false;
    }
    const uint64_t i = (static_cast<uint64_t>(z) * size_[1] + y) * size_[0] + x;
    return (bits_[i >> 6] >> (i & 63)) & 1;
  }

  // OccupancyOcTreeBase::castRay(origin, direction, end, ignoreUnknown =
  // true, max_range) of `tree`, the tree this was made of.
  bool CastRay(const octomap::OcTree& tree, const octomap::point3d& origin,
               const octomap::point3d& direction, octomap::point3d& end,
               double max_range) const;

 private:
  OccupiedVoxels() = default;
  int lo_[3] = {0, 0, 0};
  int size_[3] = {0, 0, 0};
  std::vector<uint64_t> bits_;
};

}  // namespace volohm::mapping::internal
