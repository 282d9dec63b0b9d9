// A dense copy of an OctoMap tree's voxels at full resolution: whether each is
// known and its log-odds, in bricks of 8^3 voxels found by hash (the last
// brick is kept, and rays are coherent). OctoMap answers "what is this voxel"
// by walking up to 16 levels from the root; the mirror answers in a lookup.
// It is only as true as its owner keeps it: whoever changes the tree sets the
// same values here, or drops the mirror. Internal to mapping/.
#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace volohm::mapping::internal {

class VoxelMirror {
 public:
  struct Voxel {
    float log_odds = 0;
    // Scratch for one scan: the scan that last touched the voxel, and whether
    // that scan hit it (else only passed through it).
    uint32_t stamp = 0;
    bool hit = false;
    bool known = false;
  };

  // Every known voxel of `tree`, a pruned leaf voxel by voxel.
  explicit VoxelMirror(const octomap::OcTree& tree);

  // The voxel at `key`, unknown until set; the reference lives as long as
  // the mirror.
  Voxel& At(const octomap::OcTreeKey& key) {
    const uint64_t id = BrickId(key);
    if (id != last_id_) Find(id);
    constexpr unsigned kMask = kSide - 1;
    return last_->voxels[(key[0] & kMask) | (key[1] & kMask) << kBits |
                         (key[2] & kMask) << (2 * kBits)];
  }

  // Known voxels in the mirror.
  long CountKnown() const;

 private:
  static constexpr int kBits = 3;  // 8 voxels a side
  static constexpr int kSide = 1 << kBits;
  struct Brick {
    Voxel voxels[kSide * kSide * kSide];
  };
  static uint64_t BrickId(const octomap::OcTreeKey& key) {
    return uint64_t{key[0]} >> kBits | (uint64_t{key[1]} >> kBits) << 16 |
           (uint64_t{key[2]} >> kBits) << 32;
  }
  // Makes brick `id` (created when new) the last one.
  void Find(uint64_t id);

  std::unordered_map<uint64_t, std::unique_ptr<Brick>> bricks_;
  uint64_t last_id_ = ~uint64_t{0};
  Brick* last_ = nullptr;
};

}  // namespace volohm::mapping::internal
