#include "mapping/internal/voxel_mirror.h"

namespace volohm::mapping::internal {

VoxelMirror::VoxelMirror(const octomap::OcTree& tree)
    : clamp_min_(static_cast<float>(tree.getClampingThresMinLog())) {
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    // A leaf at depth d covers n = 2^(depth - d) keys a side: [k - n/2,
    // k + n/2 - 1] around its key k (k itself when n = 1).
    const int n = 1 << (depth - it.getDepth());
    const octomap::OcTreeKey centre = it.getKey();
    const int lo = n / 2;
    const float value = it->getLogOdds();
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          Set(At(octomap::OcTreeKey(static_cast<uint16_t>(centre[0] - lo + i),
                                    static_cast<uint16_t>(centre[1] - lo + j),
                                    static_cast<uint16_t>(centre[2] - lo + k))),
              value);
        }
      }
    }
  }
}

VoxelMirror::Brick* VoxelMirror::Find(uint64_t id) {
  std::unique_ptr<Brick>& brick = bricks_[id];
  if (!brick) brick = std::make_unique<Brick>();
  return brick.get();
}

long VoxelMirror::CountKnown() const {
  long known = 0;
  for (const auto& [id, brick] : bricks_) {
    for (const uint8_t flags : brick->flags) known += (flags & kKnown) != 0;
  }
  return known;
}

}  // namespace volohm::mapping::internal
