#include "mapping/internal/voxel_mirror.h"

#include "mapping/internal/leaf_keys.h"

namespace volohm::mapping::internal {

VoxelMirror::VoxelMirror(const octomap::OcTree& tree)
    : clamp_min_(static_cast<float>(tree.getClampingThresMinLog())) {
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const LeafKeys keys = KeysOf(it, depth);
    const float value = it->getLogOdds();
    for (int i = 0; i < keys.n; ++i) {
      for (int j = 0; j < keys.n; ++j) {
        for (int k = 0; k < keys.n; ++k) {
          Set(At(octomap::OcTreeKey(static_cast<uint16_t>(keys.first[0] + i),
                                    static_cast<uint16_t>(keys.first[1] + j),
                                    static_cast<uint16_t>(keys.first[2] + k))),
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
