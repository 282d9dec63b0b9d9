#include "mapping/internal/occupied_voxels.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mapping/internal/leaf_keys.h"

namespace volohm::mapping::internal {

std::unique_ptr<OccupiedVoxels> OccupiedVoxels::Of(
    const octomap::OcTree& tree) {
  const unsigned depth = tree.getTreeDepth();
  int lo[3] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(),
               std::numeric_limits<int>::max()};
  int hi[3] = {-1, -1, -1};
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const LeafKeys keys = KeysOf(it, depth);
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], keys.first[axis]);
      hi[axis] = std::max(hi[axis], keys.first[axis] + keys.n - 1);
    }
  }
  std::unique_ptr<OccupiedVoxels> voxels(new OccupiedVoxels);
  if (hi[0] < 0) return voxels;  // nothing occupied
  uint64_t total = 1;
  for (int axis = 0; axis < 3; ++axis) {
    voxels->lo_[axis] = lo[axis];
    voxels->size_[axis] = hi[axis] - lo[axis] + 1;
    total *= static_cast<uint64_t>(voxels->size_[axis]);
  }
  if (total > kMaxVoxels) return nullptr;
  voxels->bits_.assign((total + 63) / 64, 0);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const LeafKeys keys = KeysOf(it, depth);
    for (int z = 0; z < keys.n; ++z) {
      for (int y = 0; y < keys.n; ++y) {
        for (int x = 0; x < keys.n; ++x) {
          const uint64_t i = (static_cast<uint64_t>(keys.first[2] + z - lo[2]) *
                                  voxels->size_[1] +
                              (keys.first[1] + y - lo[1])) *
                                 voxels->size_[0] +
                             (keys.first[0] + x - lo[0]);
          voxels->bits_[i >> 6] |= uint64_t{1} << (i & 63);
        }
      }
    }
  }
  return voxels;
}

bool OccupiedVoxels::CastRay(const octomap::OcTree& tree,
                             const octomap::point3d& origin,
                             const octomap::point3d& direction_in,
                             octomap::point3d& end, double max_range) const {
  // OctoMap's castRay, step for step (its warnings aside).
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(origin, key)) return false;
  if (Occupied(key)) {
    end = tree.keyToCoord(key);
    return true;
  }
  const octomap::point3d direction = direction_in.normalized();
  const bool max_range_set = max_range > 0.0;
  const double resolution = tree.getResolution();
  int step[3];
  double t_max[3], t_delta[3];
  for (unsigned i = 0; i < 3; ++i) {
    if (direction(i) > 0.0) {
      step[i] = 1;
    } else if (direction(i) < 0.0) {
      step[i] = -1;
    } else {
      step[i] = 0;
    }
    if (step[i] != 0) {
      double border = tree.keyToCoord(key[i]);
      border += double(step[i] * resolution * 0.5);
      t_max[i] = (border - origin(i)) / direction(i);
      t_delta[i] = resolution / std::fabs(direction(i));
    } else {
      t_max[i] = std::numeric_limits<double>::max();
      t_delta[i] = std::numeric_limits<double>::max();
    }
  }
  if (step[0] == 0 && step[1] == 0 && step[2] == 0) return false;
  const double max_range_sq = max_range * max_range;
  constexpr int kLastKey = 2 * 32768 - 1;  // 2 tree_max_val - 1
  while (true) {
    unsigned dim;
    if (t_max[0] < t_max[1]) {
      dim = t_max[0] < t_max[2] ? 0 : 2;
    } else {
      dim = t_max[1] < t_max[2] ? 1 : 2;
    }
    if ((step[dim] < 0 && key[dim] == 0) ||
        (step[dim] > 0 && key[dim] == kLastKey)) {
      end = tree.keyToCoord(key);
      return false;
    }
    key[dim] += step[dim];
    t_max[dim] += t_delta[dim];
    end = tree.keyToCoord(key);
    if (max_range_set) {
      double distance_sq = 0.0;
      for (unsigned j = 0; j < 3; j++) {
        distance_sq += (end(j) - origin(j)) * (end(j) - origin(j));
      }
      if (distance_sq > max_range_sq) return false;
    }
    if (Occupied(key)) return true;
  }
}

}  // namespace volohm::mapping::internal
