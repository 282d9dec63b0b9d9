// The voxel keys an OctoMap leaf covers at full resolution: on each axis n =
// 2^(tree depth - leaf depth) keys, [k - n/2, k + n/2 - 1] around the leaf's
// key k (k itself when n = 1). Internal to mapping/.
#pragma once

#include <octomap/OcTreeKey.h>

namespace volohm::mapping::internal {

struct LeafKeys {
  int first[3];  // the lowest key on each axis
  int n;         // keys a side
};

// `it` is one of OctoMap's leaf iterators.
template <class Iterator>
LeafKeys KeysOf(const Iterator& it, unsigned tree_depth) {
  LeafKeys keys;
  keys.n = 1 << (tree_depth - it.getDepth());
  const octomap::OcTreeKey k = it.getKey();
  for (int axis = 0; axis < 3; ++axis) keys.first[axis] = k[axis] - keys.n / 2;
  return keys;
}

}  // namespace volohm::mapping::internal
