// The world model's insertion against OctoMap's own: the same tree, byte for
// byte, and the same changes as OctoMap's change detection reports, scan after
// scan; and the mirror it keeps against OctoMap's search.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "core/rng.h"
#include "mapping/internal/voxel_mirror.h"
#include "mapping/range_sensor.h"
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

// A 12 m x 12 m room of random pillars and hanging boxes.
GroundTruthWorld ClutteredRoom(core::Rng& rng) {
  GroundTruthWorld world;
  world.SetFloor(0.0);
  for (int i = 0; i < 25; ++i) {
    const Eigen::Vector3d lo(
        rng.Uniform01() * 11, rng.Uniform01() * 11,
        rng.Uniform01() < 0.7 ? 0.0 : rng.Uniform01() * 1.5);
    const Eigen::Vector3d size(0.1 + rng.Uniform01(), 0.1 + rng.Uniform01(),
                               0.2 + rng.Uniform01() * 1.5);
    world.AddBox({lo, lo + size});
  }
  return world;
}

// The cloud WorldModel::Insert builds from a scan.
octomap::Pointcloud CloudOf(const Scan& scan) {
  octomap::Pointcloud cloud;
  for (const auto& p : scan.hits) cloud.push_back(p.x(), p.y(), p.z());
  for (const auto& p : scan.misses) {
    const Eigen::Vector3d q = scan.origin + (p - scan.origin) * (1.0 + 1e-3);
    cloud.push_back(q.x(), q.y(), q.z());
  }
  return cloud;
}

std::string Serialized(const octomap::OcTree& tree) {
  std::ostringstream out;
  tree.write(out);  // every node with its log-odds
  return out.str();
}

using KeyTuple = std::tuple<int, int, int>;
KeyTuple KeyOf(const octomap::OcTree& tree, const Eigen::Vector3d& centre) {
  const octomap::OcTreeKey key =
      tree.coordToKey(octomap::point3d(centre.x(), centre.y(), centre.z()));
  return {key[0], key[1], key[2]};
}

// The changes OctoMap's change detection reports for `tree`, in the world
// model's four kinds (occupied, freed, discovered, newly free).
std::set<std::pair<int, KeyTuple>> OctomapChanges(const octomap::OcTree& tree) {
  std::set<std::pair<int, KeyTuple>> changes;
  for (auto it = tree.changedKeysBegin(); it != tree.changedKeysEnd(); ++it) {
    const bool occupied = tree.isNodeOccupied(tree.search(it->first));
    const int kind = it->second ? (occupied ? 2 : 3) : (occupied ? 0 : 1);
    changes.insert({kind, {it->first[0], it->first[1], it->first[2]}});
  }
  return changes;
}

std::set<std::pair<int, KeyTuple>> ModelChanges(const octomap::OcTree& tree,
                                                const VoxelChanges& c) {
  std::set<std::pair<int, KeyTuple>> changes;
  const std::vector<Eigen::Vector3d>* kinds[] = {&c.occupied, &c.freed,
                                                 &c.discovered, &c.newly_free};
  for (int kind = 0; kind < 4; ++kind) {
    for (const auto& v : *kinds[kind]) changes.insert({kind, KeyOf(tree, v)});
  }
  return changes;
}

class Reference {
 public:
  explicit Reference(const octomap::OcTree& from) : tree_(from) {
    tree_.enableChangeDetection(true);
  }
  void Insert(const Scan& scan) {
    tree_.resetChangeDetection();
    tree_.insertPointCloud(
        CloudOf(scan),
        octomap::point3d(scan.origin.x(), scan.origin.y(), scan.origin.z()),
        scan.max_range);
  }
  const octomap::OcTree& tree() const { return tree_; }

 private:
  octomap::OcTree tree_;
};

Scan RandomScan(const GroundTruthWorld& world, core::Rng& rng, int i) {
  const Pose2 pose{1 + rng.Uniform01() * 10, 1 + rng.Uniform01() * 10,
                   rng.Uniform01() * 2 * M_PI};
  if (i % 3 == 2) {
    DepthCameraOptions camera;
    camera.rows = 12;
    camera.cols = 16;
    camera.max_range = 5;
    camera.range_noise_sd = 0.03;
    return ScanDepthCamera(world, pose, 0.0, camera, rng);
  }
  LidarOptions lidar;
  lidar.beams = 120;
  lidar.max_range = 6;  // some beams miss
  lidar.range_noise_sd = 0.03;
  lidar.mount_height = 0.2 + 0.1 * (i % 4);
  return ScanLidar(world, pose, 0.0, lidar, rng);
}

// Inserts one scan into `model` and `reference` and checks that both report
// the same changes and, when `compare_trees` (the whole text is slow to
// write), hold the same tree. Returns the voxels that changed state.
long InsertBoth(WorldModel& model, Reference& reference, const Scan& scan,
                bool compare_trees) {
  const VoxelChanges changes = model.Insert(scan);
  reference.Insert(scan);
  EXPECT_EQ(ModelChanges(model.octree(), changes),
            OctomapChanges(reference.tree()));
  if (compare_trees) {
    EXPECT_EQ(Serialized(model.octree()), Serialized(reference.tree()));
  }
  return static_cast<long>(changes.occupied.size() + changes.freed.size());
}

TEST(ScanInsertion, LeavesOctomapsTreeAndReportsItsChanges) {
  core::Rng rng(7);
  GroundTruthWorld world = ClutteredRoom(rng);
  WorldModelOptions options;
  options.resolution = 0.1;
  WorldModel model(options);
  Reference reference(model.octree());
  long changed = 0;
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE("scan " + std::to_string(i));
    if (i == 30) world.AddBox({{5, 5, 0}, {6, 6, 1}});  // something changes
    changed += InsertBoth(model, reference, RandomScan(world, rng, i),
                          /*compare_trees=*/i % 10 == 9);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(changed, 0);  // the comparison covered real changes
}

TEST(ScanInsertion, FollowsTheTreeAfterForgetAndFill) {
  core::Rng rng(11);
  const GroundTruthWorld world = ClutteredRoom(rng);
  WorldModel model;
  for (int i = 0; i < 10; ++i) model.Insert(RandomScan(world, rng, i));
  // Each time the tree changed behind the inserter's back: the next
  // insertions must see it.
  const auto insert_and_compare = [&](int scans) {
    Reference reference(model.octree());
    for (int i = 0; i < scans && !::testing::Test::HasFailure(); ++i) {
      SCOPED_TRACE("scan " + std::to_string(i));
      InsertBoth(model, reference, RandomScan(world, rng, i), true);
    }
  };
  model.Forget({{2, 2, -1}, {8, 8, 3}});
  insert_and_compare(6);
  model.FillBox({{3, 3, 0}, {5, 5, 1}}, WorldModel::Fill::kFree);
  insert_and_compare(6);
  model = WorldModel(model);  // a copy
  insert_and_compare(6);
}

TEST(VoxelMirror, AgreesWithSearchOnEveryVoxelPrunedLeavesIncluded) {
  octomap::OcTree tree(0.1);
  core::Rng rng(5);
  // Pruned cubes of several sizes, and single voxels beside them.
  for (int k = 0; k < 8; ++k) {
    for (int k2 = 0; k2 < 8; ++k2) {
      for (int k3 = 0; k3 < 8; ++k3) {
        tree.updateNode(
            octomap::point3d(0.05 + 0.1 * k, 0.05 + 0.1 * k2, 0.05 + 0.1 * k3),
            true);
      }
    }
  }
  for (int i = 0; i < 300; ++i) {
    tree.updateNode(
        octomap::point3d(-1 + 3 * rng.Uniform01(), -1 + 3 * rng.Uniform01(),
                         -1 + 3 * rng.Uniform01()),
        rng.Uniform01() < 0.5);
  }
  ASSERT_LT(tree.getNumLeafNodes(), tree.calcNumNodes());  // some pruned
  internal::VoxelMirror mirror(tree);
  long known_voxels = 0;
  const octomap::OcTreeKey lo = tree.coordToKey(-1.2, -1.2, -1.2);
  const octomap::OcTreeKey hi = tree.coordToKey(2.2, 2.2, 2.2);
  for (int x = lo[0]; x <= hi[0]; ++x) {
    for (int y = lo[1]; y <= hi[1]; ++y) {
      for (int z = lo[2]; z <= hi[2]; ++z) {
        const octomap::OcTreeKey key(x, y, z);
        const octomap::OcTreeNode* node = tree.search(key);
        const internal::VoxelMirror::Slot v = mirror.At(key);
        const bool known = v.flags() & internal::VoxelMirror::kKnown;
        ASSERT_EQ(known, node != nullptr) << x << " " << y << " " << z;
        if (node != nullptr) {
          ASSERT_EQ(v.log_odds(), node->getLogOdds());
          ASSERT_EQ((v.flags() & internal::VoxelMirror::kClampedFree) != 0,
                    node->getLogOdds() <= tree.getClampingThresMinLog());
          ++known_voxels;
        }
      }
    }
  }
  EXPECT_EQ(mirror.CountKnown(), known_voxels);
}

}  // namespace
}  // namespace volohm::mapping
