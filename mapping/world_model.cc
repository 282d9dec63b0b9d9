#include "mapping/world_model.h"

#include <fcntl.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/text_file.h"
#include "mapping/internal/leaf_keys.h"
#include "mapping/internal/occupied_voxels.h"
#include "mapping/internal/octree_file_check.h"
#include "mapping/internal/scan_insertion.h"

namespace volohm::mapping {
namespace {
constexpr int kCentreKey = 32768;  // OctoMap's tree_max_val: the key of 0 m
}  // namespace

double OctreeHalfExtent(double resolution) { return kCentreKey * resolution; }

void CheckOctreeResolution(double resolution, const std::string& what) {
  VOLOHM_THROW_UNLESS(
      std::isfinite(resolution) && resolution >= kMinOctreeResolution &&
          resolution <= kMaxOctreeResolution,
      what << " = " << resolution << " m is outside [" << kMinOctreeResolution
           << ", " << kMaxOctreeResolution
           << "] m; expected an octree resolution in it");
}

void WorldModelOptions::Validate() const {
  CheckOctreeResolution(resolution, "world_model.resolution");
  VOLOHM_THROW_UNLESS(prob_hit > 0.5 && prob_hit < 1,
                      "world_model.prob_hit = "
                          << prob_hit << " is invalid; expected (0.5, 1)");
  VOLOHM_THROW_UNLESS(prob_miss > 0 && prob_miss < 0.5,
                      "world_model.prob_miss = "
                          << prob_miss << " is invalid; expected (0, 0.5)");
  VOLOHM_THROW_UNLESS(
      clamp_min > 0 && clamp_min < 0.5 && clamp_max > 0.5 && clamp_max < 1,
      "world_model clamping [" << clamp_min << ", " << clamp_max
                               << "] is invalid; expected 0 < min < 0.5 < "
                                  "max < 1");
}

struct WorldModel::Impl {
  // The inserter reports the changes: OctoMap's own change detection stays
  // off.
  explicit Impl(std::unique_ptr<octomap::OcTree> t) : tree(std::move(t)) {
    tree->enableChangeDetection(false);
  }
  std::unique_ptr<octomap::OcTree> tree;
  internal::ScanInserter inserter;
  // IndexOccupiedVoxels's bitset; dropped by any change.
  std::shared_ptr<const internal::OccupiedVoxels> occupied;
  void Changed() {
    inserter.Invalidate();
    occupied.reset();
  }
};

namespace {

Eigen::Vector3d ToEigen(const octomap::point3d& p) {
  return {p.x(), p.y(), p.z()};
}
octomap::point3d ToOctomap(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z()));
}

// Sends the process's standard error to /dev/null while any instance lives:
// OctoMap announces every read and write there (by std::cerr and by
// fprintf), and a checked file needs no news. Process-wide: the first of
// overlapping instances (compare's workers load octrees in parallel)
// redirects, the last restores; another thread's message in between is lost,
// which is why only loads and saves hold one.
class QuietStderr {
 public:
  QuietStderr() {
    const std::lock_guard<std::mutex> lock(Mutex());
    if (Holders()++ > 0) return;
    std::cerr.flush();
    std::fflush(stderr);
    Saved() = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (Saved() >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    const std::lock_guard<std::mutex> lock(Mutex());
    if (--Holders() > 0) return;
    std::cerr.flush();
    std::fflush(stderr);
    if (Saved() >= 0) {
      ::dup2(Saved(), STDERR_FILENO);
      ::close(Saved());
      Saved() = -1;
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  static std::mutex& Mutex() {
    static std::mutex mutex;
    return mutex;
  }
  static int& Holders() {
    static int holders = 0;
    return holders;
  }
  static int& Saved() {
    static int saved = -1;
    return saved;
  }
};

// `box` cut to the octree's key range (a margin of a hundredth of a voxel
// keeps float rounding inside it); empty when it lies wholly outside.
// OctoMap's box iterators are undefined for corners outside the range.
std::optional<Box> ClipToOctree(const Box& box, double resolution) {
  const double h = OctreeHalfExtent(resolution) - resolution / 100;
  Box clipped;
  clipped.min = box.min.cwiseMax(Eigen::Vector3d::Constant(-h));
  clipped.max = box.max.cwiseMin(Eigen::Vector3d::Constant(h));
  if ((clipped.min.array() > clipped.max.array()).any()) return std::nullopt;
  return clipped;
}

// Removes the leaf at `depth` on `key`'s path (splitting a pruned leaf above
// it), and every ancestor that leaves childless. Not OcTree::deleteNode: it
// keeps a childless node's child array (OctoMap issue 287), on which this
// build's node destructor asserts, and the node would then read as a known
// leaf over its whole cube.
void RemoveLeaf(octomap::OcTree& tree, const octomap::OcTreeKey& key,
                unsigned depth) {
  std::vector<std::pair<octomap::OcTreeNode*, unsigned>> path;
  octomap::OcTreeNode* node = tree.getRoot();
  if (node == nullptr) return;
  for (unsigned d = 0; d < depth; ++d) {
    const unsigned child =
        octomap::computeChildIdx(key, tree.getTreeDepth() - 1 - d);
    if (!tree.nodeChildExists(node, child)) {
      if (tree.nodeHasChildren(node)) return;  // nothing known there
      tree.expandNode(node);
    }
    path.emplace_back(node, child);
    node = tree.getNodeChild(node, child);
  }
  for (size_t i = path.size(); i-- > 0;) {
    octomap::OcTreeNode* parent = path[i].first;
    tree.deleteNodeChild(parent, path[i].second);
    if (tree.nodeHasChildren(parent)) return;
    if (i == 0) {
      tree.clear();  // the root lost its last child
      return;
    }
    // Childless: a clean leaf first (its child array freed), then removed
    // from its own parent in the next round.
    tree.expandNode(parent);
    tree.pruneNode(parent);
  }
}

}  // namespace

WorldModel::WorldModel(const WorldModelOptions& options) {
  options.Validate();
  auto tree = std::make_unique<octomap::OcTree>(options.resolution);
  tree->setProbHit(options.prob_hit);
  tree->setProbMiss(options.prob_miss);
  tree->setClampingThresMin(options.clamp_min);
  tree->setClampingThresMax(options.clamp_max);
  impl_ = std::make_unique<Impl>(std::move(tree));
}

WorldModel::~WorldModel() = default;
WorldModel::WorldModel(WorldModel&&) noexcept = default;
WorldModel& WorldModel::operator=(WorldModel&&) noexcept = default;

WorldModel::WorldModel(const WorldModel& other)
    : impl_(std::make_unique<Impl>(
          std::make_unique<octomap::OcTree>(*other.impl_->tree))) {
  impl_->occupied = other.impl_->occupied;
}

WorldModel& WorldModel::operator=(const WorldModel& other) {
  if (this != &other) *this = WorldModel(other);
  return *this;
}

VoxelChanges WorldModel::Insert(const Scan& scan) {
  octomap::Pointcloud cloud;
  cloud.reserve(scan.hits.size() + scan.misses.size());
  for (const auto& p : scan.hits) cloud.push_back(ToOctomap(p));
  // Misses lie just beyond max range: octomap then clears the ray up to max
  // range and marks no endpoint.
  const Eigen::Vector3d origin = scan.origin;
  for (const auto& p : scan.misses) {
    cloud.push_back(ToOctomap(origin + (p - origin) * (1.0 + 1e-3)));
  }
  impl_->occupied.reset();
  return impl_->inserter.Insert(*impl_->tree, cloud, ToOctomap(origin),
                                scan.max_range);
}

void WorldModel::FillBox(const Box& box, Fill fill) { FillBoxes({box}, fill); }

void WorldModel::FillBoxes(const std::vector<Box>& boxes, Fill fill) {
  octomap::OcTree& tree = *impl_->tree;
  const double res = tree.getResolution();
  const float value = fill == Fill::kOccupied ? tree.getClampingThresMaxLog()
                                              : tree.getClampingThresMinLog();
  // Voxel centres sit at (k + 0.5) * res.
  const auto first = [&](double lo) { return std::ceil(lo / res - 0.5); };
  for (const Box& unclipped : boxes) {
    const std::optional<Box> clipped = ClipToOctree(unclipped, res);
    if (!clipped) continue;
    const Box& box = *clipped;
    for (double i = first(box.min.x()); (i + 0.5) * res <= box.max.x(); ++i) {
      for (double j = first(box.min.y()); (j + 0.5) * res <= box.max.y(); ++j) {
        for (double k = first(box.min.z()); (k + 0.5) * res <= box.max.z();
             ++k) {
          tree.setNodeValue((i + 0.5) * res, (j + 0.5) * res, (k + 0.5) * res,
                            value, /*lazy_eval=*/true);
        }
      }
    }
  }
  // Inner nodes once, after every voxel is set.
  tree.updateInnerOccupancy();
  impl_->Changed();
}

void WorldModel::FillCylinders(const std::vector<Cylinder>& cylinders,
                               Fill fill) {
  octomap::OcTree& tree = *impl_->tree;
  const double res = tree.getResolution();
  const float value = fill == Fill::kOccupied ? tree.getClampingThresMaxLog()
                                              : tree.getClampingThresMinLog();
  const auto first = [&](double lo) { return std::ceil(lo / res - 0.5); };
  for (const Cylinder& c : cylinders) {
    const Eigen::Vector3d r(c.radius, c.radius, 0);
    const std::optional<Box> clipped =
        ClipToOctree({Eigen::Vector3d(c.centre.x(), c.centre.y(), c.z_min) - r,
                      Eigen::Vector3d(c.centre.x(), c.centre.y(), c.z_max) + r},
                     res);
    if (!clipped) continue;
    const Box& box = *clipped;
    for (double i = first(box.min.x()); (i + 0.5) * res <= box.max.x(); ++i) {
      for (double j = first(box.min.y()); (j + 0.5) * res <= box.max.y(); ++j) {
        const Eigen::Vector2d at((i + 0.5) * res, (j + 0.5) * res);
        if ((at - c.centre).squaredNorm() > c.radius * c.radius) continue;
        for (double k = first(box.min.z()); (k + 0.5) * res <= box.max.z();
             ++k) {
          tree.setNodeValue(at.x(), at.y(), (k + 0.5) * res, value,
                            /*lazy_eval=*/true);
        }
      }
    }
  }
  tree.updateInnerOccupancy();
  impl_->Changed();
}

long WorldModel::Forget(const Box& unclipped) {
  octomap::OcTree& tree = *impl_->tree;
  const double res = tree.getResolution();
  const std::optional<Box> clipped = ClipToOctree(unclipped, res);
  if (!clipped) return 0;
  const Box& box = *clipped;
  // Leaves wholly inside go at their own depth; the voxels of a leaf the box
  // cuts go one by one (OctoMap expands the pruned leaf). Deleted after the
  // walk, which deletion would invalidate.
  std::vector<std::pair<octomap::OcTreeKey, unsigned>> leaves;
  std::vector<octomap::OcTreeKey> voxels;
  long forgotten = 0;
  // In voxel indices (centres at (i + 0.5) res): the box's, by FillBoxes'
  // rule, and a leaf's, rounded, since OctoMap hands out float centres.
  const Eigen::Array3d box_lo = (box.min.array() / res - 0.5).ceil();
  const Eigen::Array3d box_hi = (box.max.array() / res - 0.5).floor();
  for (auto it = tree.begin_leafs_bbx(ToOctomap(box.min), ToOctomap(box.max)),
            end = tree.end_leafs_bbx();
       it != end; ++it) {
    const Eigen::Array3d centre = ToEigen(it.getCoordinate()).array();
    const double half = it.getSize() / 2 - res / 2;  // to the outer centres
    const Eigen::Array3d leaf_lo = ((centre - half) / res - 0.5).round();
    const Eigen::Array3d leaf_hi = ((centre + half) / res - 0.5).round();
    if ((leaf_lo >= box_lo).all() && (leaf_hi <= box_hi).all()) {
      leaves.emplace_back(it.getKey(), it.getDepth());
      forgotten += std::lround((leaf_hi - leaf_lo + 1).prod());
      continue;
    }
    const Eigen::Array3d lo = leaf_lo.max(box_lo), hi = leaf_hi.min(box_hi);
    for (double i = lo.x(); i <= hi.x(); ++i) {
      for (double j = lo.y(); j <= hi.y(); ++j) {
        for (double k = lo.z(); k <= hi.z(); ++k) {
          voxels.push_back(tree.coordToKey((i + 0.5) * res, (j + 0.5) * res,
                                           (k + 0.5) * res));
          ++forgotten;
        }
      }
    }
  }
  for (const auto& [key, depth] : leaves) RemoveLeaf(tree, key, depth);
  const unsigned finest = tree.getTreeDepth();
  for (const octomap::OcTreeKey& key : voxels) RemoveLeaf(tree, key, finest);
  if (tree.getRoot() != nullptr) tree.updateInnerOccupancy();
  impl_->Changed();
  return forgotten;
}

std::optional<double> WorldModel::CastRay(const Eigen::Vector3d& origin,
                                          const Eigen::Vector3d& direction,
                                          double max_range) const {
  octomap::point3d end;
  const bool hit =
      impl_->occupied
          ? impl_->occupied->CastRay(*impl_->tree, ToOctomap(origin),
                                     ToOctomap(direction), end, max_range)
          : impl_->tree->castRay(ToOctomap(origin), ToOctomap(direction), end,
                                 /*ignoreUnknownCells=*/true, max_range);
  if (!hit) return std::nullopt;
  // castRay returns the hit voxel's centre: the surface is about half a voxel
  // nearer.
  const double distance = std::max(
      0.0, (ToEigen(end) - origin).norm() - impl_->tree->getResolution() / 2);
  if (distance > max_range) return std::nullopt;
  return distance;
}

bool WorldModel::IndexOccupiedVoxels() {
  impl_->occupied = internal::OccupiedVoxels::Of(*impl_->tree);
  return impl_->occupied != nullptr;
}

Occupancy WorldModel::At(const Eigen::Vector3d& point) const {
  const octomap::OcTreeNode* node = impl_->tree->search(ToOctomap(point));
  if (node == nullptr) return Occupancy::kUnknown;
  return impl_->tree->isNodeOccupied(node) ? Occupancy::kOccupied
                                           : Occupancy::kFree;
}

void WorldModel::ForEachLeaf(
    const Eigen::Vector3d& min, const Eigen::Vector3d& max,
    const std::function<void(const Eigen::Vector3d&, double, bool)>& visit)
    const {
  const octomap::OcTree& tree = *impl_->tree;
  const std::optional<Box> box = ClipToOctree({min, max}, resolution());
  if (!box) return;
  for (auto it = tree.begin_leafs_bbx(ToOctomap(box->min), ToOctomap(box->max)),
            end = tree.end_leafs_bbx();
       it != end; ++it) {
    visit(ToEigen(it.getCoordinate()), it.getSize(), tree.isNodeOccupied(*it));
  }
}

std::optional<Eigen::Vector3i> WorldModel::VoxelIndexOf(
    const Eigen::Vector3d& point) const {
  octomap::OcTreeKey key;
  if (!impl_->tree->coordToKeyChecked(ToOctomap(point), key)) {
    return std::nullopt;
  }
  return Eigen::Vector3i(key[0], key[1], key[2]) -
         Eigen::Vector3i::Constant(kCentreKey);
}

void WorldModel::ForEachKnownBlock(
    const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
    const std::function<void(const Eigen::Vector3i&, int, bool)>& visit) const {
  const octomap::OcTree& tree = *impl_->tree;
  octomap::OcTreeKey min, max;
  for (int axis = 0; axis < 3; ++axis) {
    const int a = std::max(lo[axis] + kCentreKey, 0);
    const int b = std::min(hi[axis] + kCentreKey, 2 * kCentreKey - 1);
    if (a > b) return;
    min[axis] = static_cast<octomap::key_type>(a);
    max[axis] = static_cast<octomap::key_type>(b);
  }
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(min, max), end = tree.end_leafs_bbx();
       it != end; ++it) {
    const internal::LeafKeys keys = internal::KeysOf(it, depth);
    visit(Eigen::Vector3i(keys.first[0], keys.first[1], keys.first[2]) -
              Eigen::Vector3i::Constant(kCentreKey),
          keys.n, tree.isNodeOccupied(*it));
  }
}

VoxelCounts WorldModel::CountVoxels(const Eigen::Vector3d& min,
                                    const Eigen::Vector3d& max) const {
  VoxelCounts counts;
  const std::optional<Box> box = ClipToOctree({min, max}, resolution());
  if (!box) return counts;
  const std::optional<Eigen::Vector3i> lo = VoxelIndexOf(box->min);
  const std::optional<Eigen::Vector3i> hi = VoxelIndexOf(box->max);
  VOLOHM_DEMAND(lo && hi);  // the clipped box lies inside the key range
  if (const internal::VoxelMirror* mirror = impl_->inserter.mirror()) {
    // The voxels in a lookup each, brick by brick, instead of the tree's box
    // iterator: the same counts (a test holds the two to each other).
    const auto key = [](const Eigen::Vector3i& index) {
      return octomap::OcTreeKey(static_cast<uint16_t>(index.x() + kCentreKey),
                                static_cast<uint16_t>(index.y() + kCentreKey),
                                static_cast<uint16_t>(index.z() + kCentreKey));
    };
    mirror->Count(key(*lo), key(*hi),
                  static_cast<float>(impl_->tree->getOccupancyThresLog()),
                  counts.free, counts.occupied);
    return counts;
  }
  ForEachKnownBlock(
      *lo, *hi, [&](const Eigen::Vector3i& first, int n, bool occupied) {
        // A pruned leaf counts the voxels of its cube in the box, as they
        // would count unpruned (a column through it counts its height).
        const Eigen::Vector3i a = first.cwiseMax(*lo);
        const Eigen::Vector3i b =
            (first + Eigen::Vector3i::Constant(n - 1)).cwiseMin(*hi);
        long voxels = 1;
        for (int axis = 0; axis < 3; ++axis) {
          voxels *= std::max(0, b[axis] - a[axis] + 1);
        }
        (occupied ? counts.occupied : counts.free) += voxels;
      });
  return counts;
}

void WorldModel::Save(const std::string& path) const {
  const bool binary =
      path.size() >= 3 && path.compare(path.size() - 3, 3, ".bt") == 0;
  const bool full =
      path.size() >= 3 && path.compare(path.size() - 3, 3, ".ot") == 0;
  VOLOHM_THROW_UNLESS(
      binary || full,
      path << ": unknown octree extension; expected .bt or .ot");
  // Serialized in memory, then written through the one checked, exclusive,
  // atomic writer (a fixed temporary name could be another user's symlink).
  std::ostringstream data(std::ios::binary);
  bool ok = false;
  {
    const QuietStderr quiet;  // OctoMap announces every write
    ok =
        binary ? impl_->tree->writeBinaryConst(data) : impl_->tree->write(data);
  }
  if (!ok) throw std::runtime_error(path + ": cannot serialize the octree");
  core::WriteFileAtomically(path, data.str());
}

WorldModel WorldModel::Load(const std::string& path, std::string* tree_type) {
  std::istringstream in(core::ReadTextFile(path, "octree file"));
  // OctoMap's readers trust their input (see octree_file_check.h): only a
  // file that passes the check reaches them.
  const internal::OctreeFileFacts facts = internal::CheckOctreeFile(in, path);
  auto tree = std::make_unique<octomap::OcTree>(facts.resolution);
  const QuietStderr quiet;
  if (facts.binary) {
    // Every occupancy type writes the same .bt stream.
    in.clear();
    in.seekg(facts.data_begin);
    tree->readBinaryData(in);
  } else if (facts.tree_type == "OcTree") {
    in.clear();
    in.seekg(facts.data_begin);
    tree->readData(in);
  } else {
    std::istringstream nodes(internal::OcTreeNodeStream(in, facts));
    tree->readData(nodes);
  }
  VOLOHM_DEMAND(static_cast<long long>(tree->size()) == facts.nodes);
  if (tree_type != nullptr) *tree_type = facts.tree_type;
  WorldModel model;
  model.impl_ = std::make_unique<Impl>(std::move(tree));
  return model;
}

double WorldModel::resolution() const { return impl_->tree->getResolution(); }
size_t WorldModel::num_nodes() const { return impl_->tree->size(); }
size_t WorldModel::num_leaf_nodes() const {
  return impl_->tree->getNumLeafNodes();
}

size_t WorldModel::num_occupied_leaves() const {
  size_t n = 0;
  for (auto it = impl_->tree->begin_leafs(), end = impl_->tree->end_leafs();
       it != end; ++it) {
    n += impl_->tree->isNodeOccupied(*it) ? 1 : 0;
  }
  return n;
}

void WorldModel::Bounds(Eigen::Vector3d& min, Eigen::Vector3d& max) const {
  double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  if (impl_->tree->size() > 0) {
    impl_->tree->getMetricMin(x0, y0, z0);
    impl_->tree->getMetricMax(x1, y1, z1);
  }
  min = {x0, y0, z0};
  max = {x1, y1, z1};
}

const octomap::OcTree& WorldModel::octree() const { return *impl_->tree; }

}  // namespace volohm::mapping
