// The robot's belief: an OctoMap occupancy octree built from scans, with change
// detection. OctoMap stays behind a pimpl; `octree()` is the one accessor that
// hands it to `planning`.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"

namespace octomap {
class OcTree;
}

namespace volohm::mapping {

// The resolutions an octree may have, metres: OctoMap computes in floats, and
// outside these its keys and coordinates lose their meaning.
inline constexpr double kMinOctreeResolution = 1e-4;
inline constexpr double kMaxOctreeResolution = 1e3;

// The peak memory of an octree per voxel set or observed at full resolution,
// before pruning: the leaf, its share of the inner nodes and child arrays
// above it, the allocator's overhead, and its entry in the change-detection
// map. About 77 bytes measured (map convert of 8x8 at 0.05 and 0.025 m);
// MemoryEstimates (tests/apps/hostile_input_test.cc) holds the estimates
// above the peak.
inline constexpr double kBytesPerOctreeVoxel = 96;
// And what Insert's mirror of the voxels adds per voxel a scan filled, beside
// the octree (mapping/internal/voxel_mirror.h; a copy of a model has none
// until it is inserted into).
inline constexpr double kBytesPerMirroredVoxel = 18;

// OctoMap addresses 2^16 voxels per axis, centred on the origin: an octree of
// this resolution holds coordinates in [-h, h) on every axis, h the half
// extent. Queries and fills are clipped to it; nothing lies outside.
double OctreeHalfExtent(double resolution);

// Throws InputError "<what> = R m is outside [1e-04, 1e+03] m ..." unless
// `resolution` is one an octree may have.
void CheckOctreeResolution(double resolution, const std::string& what);

// OctoMap's defaults.
struct WorldModelOptions {
  double resolution = 0.1;  // metres per voxel
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  void Validate() const;
};

// The voxels whose state changed in one insertion (voxel centres, metres).
// Space that was unknown before is new knowledge, not a change: it is kept
// apart, as `discovered` (now occupied) and `newly_free`, so that consumers can
// learn the map without calling it a change.
struct VoxelChanges {
  std::vector<Eigen::Vector3d> occupied;    // free -> occupied
  std::vector<Eigen::Vector3d> freed;       // occupied -> free
  std::vector<Eigen::Vector3d> discovered;  // unknown -> occupied
  std::vector<Eigen::Vector3d> newly_free;  // unknown -> free
  bool HasChanges() const { return !occupied.empty() || !freed.empty(); }
};

enum class Occupancy { kUnknown, kFree, kOccupied };

struct VoxelCounts {
  long occupied = 0;
  long free = 0;
};

class WorldModel {
 public:
  explicit WorldModel(const WorldModelOptions& options = {});
  ~WorldModel();
  WorldModel(WorldModel&&) noexcept;
  WorldModel& operator=(WorldModel&&) noexcept;
  // A deep copy of the octree (a robot's belief forked for a second run).
  WorldModel(const WorldModel& other);
  WorldModel& operator=(const WorldModel& other);

  // Inserts a scan as OcTree::insertPointCloud does (the same tree results,
  // faster: mapping/internal/scan_insertion.h), and returns the voxels whose
  // state it changed.
  VoxelChanges Insert(const Scan& scan);

  // What FillBox sets a voxel to: the clamped occupied or free value.
  enum class Fill { kFree, kOccupied };
  // Sets every voxel whose centre lies in `box` to `fill`, as a ground truth
  // would be (used to turn grids into octrees). No change is reported.
  void FillBox(const Box& box, Fill fill);
  // The same for many boxes, with one pass over the inner nodes at the end.
  void FillBoxes(const std::vector<Box>& boxes, Fill fill);
  // Sets every voxel whose centre lies in one of `cylinders` (within the
  // radius of its axis, between its ends) to `fill`; no change is reported.
  void FillCylinders(const std::vector<Cylinder>& cylinders, Fill fill);

  // Forgets every known voxel whose centre lies in `box`: they become
  // unknown, as if never observed (a recovery behaviour's costmap clearing).
  // No change is reported. Returns the voxels forgotten, at full resolution.
  long Forget(const Box& box);

  // Distance from `origin` along the unit `direction` to the first occupied
  // voxel within `max_range` (OctoMap's castRay; unknown space counts as free),
  // or nothing.
  std::optional<double> CastRay(const Eigen::Vector3d& origin,
                                const Eigen::Vector3d& direction,
                                double max_range) const;

  // For a model that will not change (a ground truth): keeps a bitset of its
  // occupied voxels, one bit each over their bounding box, which CastRay
  // then reads instead of searching the tree (the same hits: the same walk).
  // Any change drops it. Returns false, keeping none, when the box holds more
  // than 2^31 voxels.
  bool IndexOccupiedVoxels();

  Occupancy At(const Eigen::Vector3d& point) const;
  // Known voxels (at full resolution) from the voxel holding `min` to the one
  // holding `max`, by state: a voxel counts once however OctoMap has pruned
  // it (a pruned leaf counts those of its voxels in the box).
  VoxelCounts CountVoxels(const Eigen::Vector3d& min,
                          const Eigen::Vector3d& max) const;

  // Calls visit(centre, edge length, occupied) for every known leaf that
  // overlaps [min, max]; a pruned leaf is one call for its whole cube.
  void ForEachLeaf(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                   const std::function<void(const Eigen::Vector3d&, double,
                                            bool)>& visit) const;

  // Voxel indices: voxel (i, j, k) is the cube [i, i + 1) x [j, j + 1) x
  // [k, k + 1) times the resolution (OctoMap's key less its centre key).
  // The voxel OctoMap's coordToKey gives for `point` (taken in float, as
  // OctoMap takes it: a point on a voxel face may fall either side); none
  // beyond the tree's key range.
  std::optional<Eigen::Vector3i> VoxelIndexOf(
      const Eigen::Vector3d& point) const;
  // Calls visit(first, n, occupied) for every known leaf that meets the voxel
  // box [lo, hi] (inclusive; clipped to the key range), and perhaps a few
  // coarse leaves beside it (OctoMap's box test): the leaf is the n^3 voxels
  // from `first`; callers clip it to the box.
  void ForEachKnownBlock(
      const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
      const std::function<void(const Eigen::Vector3i& first, int n,
                               bool occupied)>& visit) const;

  // `.bt` (maximum-likelihood binary) or `.ot` (full), by extension.
  void Save(const std::string& path) const;
  // Reads an OctoMap file of any occupancy octree type (OcTree, ColorOcTree,
  // OcTreeStamped) as occupancy: the same nodes and log-odds, colours and
  // time stamps dropped; `tree_type`, when given, receives the file's type.
  // Throws InputError naming the file when it is missing, corrupt or of
  // another type.
  static WorldModel Load(const std::string& path,
                         std::string* tree_type = nullptr);

  double resolution() const;
  size_t num_nodes() const;
  size_t num_leaf_nodes() const;
  size_t num_occupied_leaves() const;
  // The axis-aligned bounds of the known space; zero when empty.
  void Bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const;

  const octomap::OcTree& octree() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace volohm::mapping
