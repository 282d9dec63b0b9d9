#include "mapping/internal/voxel_mirror.h"

#include <algorithm>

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

void VoxelMirror::Count(const octomap::OcTreeKey& lo,
                        const octomap::OcTreeKey& hi, float occupied_from,
                        long& free, long& occupied) const {
  constexpr unsigned kSideXY = 1u << kBitsXY, kSideZ = 1u << kBitsZ;
  const auto key = [](unsigned x, unsigned y, unsigned z) {
    return octomap::OcTreeKey(static_cast<uint16_t>(x),
                              static_cast<uint16_t>(y),
                              static_cast<uint16_t>(z));
  };
  for (unsigned bz = lo[2] >> kBitsZ; bz <= (hi[2] >> kBitsZ); ++bz) {
    for (unsigned by = lo[1] >> kBitsXY; by <= (hi[1] >> kBitsXY); ++by) {
      for (unsigned bx = lo[0] >> kBitsXY; bx <= (hi[0] >> kBitsXY); ++bx) {
        // The box's voxels in this brick: [x0, x1] x [y0, y1] x [z0, z1].
        const unsigned x0 = std::max<unsigned>(lo[0], bx * kSideXY);
        const unsigned y0 = std::max<unsigned>(lo[1], by * kSideXY);
        const unsigned z0 = std::max<unsigned>(lo[2], bz * kSideZ);
        const auto found = bricks_.find(BrickId(key(x0, y0, z0)));
        if (found == bricks_.end()) continue;
        const Brick& brick = *found->second;
        const unsigned x1 = std::min<unsigned>(hi[0], (bx + 1) * kSideXY - 1);
        const unsigned y1 = std::min<unsigned>(hi[1], (by + 1) * kSideXY - 1);
        const unsigned z1 = std::min<unsigned>(hi[2], (bz + 1) * kSideZ - 1);
        for (unsigned z = z0; z <= z1; ++z) {
          for (unsigned y = y0; y <= y1; ++y) {
            for (unsigned x = x0; x <= x1; ++x) {
              const unsigned index = IndexInBrick(key(x, y, z));
              if (!(brick.flags[index] & kKnown)) continue;
              ++(brick.log_odds[index] >= occupied_from ? occupied : free);
            }
          }
        }
      }
    }
  }
}

}  // namespace volohm::mapping::internal
