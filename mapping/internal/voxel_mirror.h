// A dense copy of an OctoMap tree's voxels at full resolution: whether each is
// known, its log-odds and whether it is clamped free, in bricks of 16 x 16 x 2
// voxels (flat: a level lidar fills one layer of a brick) found by hash (behind
// a small cache: rays are coherent). OctoMap answers "what is this voxel" by
// walking up to 16 levels from the root; the mirror answers in a lookup,
// usually from a byte of flags. It is only as true as its owner keeps it:
// whoever changes the tree sets the same values here, or drops the mirror.
// Internal to mapping/.
#pragma once

#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <unordered_map>

namespace volohm::mapping::internal {

class VoxelMirror {
 public:
  static constexpr int kBitsXY = 4;  // 16 voxels a side in x and y
  static constexpr int kBitsZ = 1;   // 2 layers
  static constexpr int kVoxels = 1 << (2 * kBitsXY + kBitsZ);
  // A brick's bytes per voxel (kBytesPerMirroredVoxel counts two: a level
  // scan fills half a brick).
  static constexpr int kBytesPerVoxel = 1 + 4 + 4;

  enum Flags : uint8_t {
    kKnown = 1,
    kClampedFree = 2,  // at the tree's lower clamping threshold or below
    kHit = 4,          // scratch for a scan: hit by it (else passed through)
  };
  // Structure of arrays: the flags a ray reads most are dense.
  struct Brick {
    uint8_t flags[kVoxels] = {};
    uint32_t stamps[kVoxels] = {};  // scratch: the scan that last filed it
    float log_odds[kVoxels] = {};
  };
  struct Slot {
    Brick* brick;
    unsigned index;
    uint8_t& flags() const { return brick->flags[index]; }
    uint32_t& stamp() const { return brick->stamps[index]; }
    float log_odds() const { return brick->log_odds[index]; }
  };

  // Every known voxel of `tree`, a pruned leaf voxel by voxel.
  explicit VoxelMirror(const octomap::OcTree& tree);

  // The voxel at `key`, unknown until set; the slot lives as long as the
  // mirror.
  Slot At(const octomap::OcTreeKey& key) {
    const uint64_t id = BrickId(key);
    CacheEntry& entry = cache_[CacheIndex(id)];
    if (entry.id != id) entry = {id, Find(id)};
    return {entry.brick, IndexInBrick(key)};
  }

  // Makes the voxel known with `log_odds`.
  void Set(const Slot& slot, float log_odds) {
    slot.brick->log_odds[slot.index] = log_odds;
    uint8_t& flags = slot.flags();
    flags =
        (flags & kHit) | kKnown | (log_odds <= clamp_min_ ? kClampedFree : 0);
  }

  // Known voxels in the mirror.
  long CountKnown() const;

  // The known voxels with keys in [lo, hi] (inclusive on each axis): those
  // whose log-odds reach `occupied_from` are added to `occupied`, the rest to
  // `free`. Read only (no brick is made, the cache is not touched): brick by
  // brick.
  void Count(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi,
             float occupied_from, long& free, long& occupied) const;

 private:
  static unsigned IndexInBrick(const octomap::OcTreeKey& key) {
    constexpr unsigned kMaskXY = (1u << kBitsXY) - 1;
    constexpr unsigned kMaskZ = (1u << kBitsZ) - 1;
    return (key[0] & kMaskXY) | (key[1] & kMaskXY) << kBitsXY |
           (key[2] & kMaskZ) << (2 * kBitsXY);
  }
  static uint64_t BrickId(const octomap::OcTreeKey& key) {
    return uint64_t{key[0]} >> kBitsXY | (uint64_t{key[1]} >> kBitsXY) << 16 |
           (uint64_t{key[2]} >> kBitsZ) << 32;
  }
  static constexpr int kCacheSize = 1024;
  static unsigned CacheIndex(uint64_t id) {
    return static_cast<unsigned>((id ^ (id >> 16) * 31 ^ (id >> 32) * 977) &
                                 (kCacheSize - 1));
  }
  // Brick `id`, created when new.
  Brick* Find(uint64_t id);

  float clamp_min_;
  std::unordered_map<uint64_t, std::unique_ptr<Brick>> bricks_;
  struct CacheEntry {
    uint64_t id = ~uint64_t{0};
    Brick* brick = nullptr;
  };
  CacheEntry cache_[kCacheSize];
};

}  // namespace volohm::mapping::internal
