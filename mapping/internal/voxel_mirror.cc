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
  for (unsigned bz = lo[2] >> kBitsZ; bz <= (hi[2] >> kBitsZ); ++bz) {
    for (unsigned by = lo[1] >> kBitsXY; by <= (hi[1] >> kBitsXY); ++by) {
      for (unsigned bx = lo[0] >> kBitsXY; bx <= (hi[0] >> kBitsXY); ++bx) {
        const auto found = bricks_.find(uint64_t{bx} | uint64_t{by} << 16 |
                                        uint64_t{bz} << 32);
        if (found == bricks_.end()) continue;
        const Brick& brick = *found->second;
        // The box's voxels in this brick.
        const unsigned x0 = std::max<unsigned>(lo[0], bx * kSideXY);
        const unsigned x1 =
            std::min<unsigned>(hi[0], bx * kSideXY + kSideXY - 1);
        const unsigned y0 = std::max<unsigned>(lo[1], by * kSideXY);
        const unsigned y1 =
            std::min<unsigned>(hi[1], by * kSideXY + kSideXY - 1);
        const unsigned z0 = std::max<unsigned>(lo[2], bz * kSideZ);
        const unsigned z1 = std::min<unsigned>(hi[2], bz * kSideZ + kSideZ - 1);
        for (unsigned z = z0; z <= z1; ++z) {
          for (unsigned y = y0; y <= y1; ++y) {
            for (unsigned x = x0; x <= x1; ++x) {
              const unsigned index = (x & (kSideXY - 1)) |
                                     (y & (kSideXY - 1)) << kBitsXY |
                                     (z & (kSideZ - 1)) << (2 * kBitsXY);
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
