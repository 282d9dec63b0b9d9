#include "mapping/world_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/rng.h"
#include "mapping/range_sensor.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("volohm_wm_" + std::to_string(getpid()) + "_" + name))
      .string();
}

Scan WallScan(core::Rng& rng) {
  GroundTruthWorld world;
  world.AddBox({{3, -10, 0}, {4, 10, 1}});
  LidarOptions o;
  o.beams = 60;
  o.field_of_view = M_PI / 3;
  return ScanLidar(world, {0, 0, 0}, 0.0, o, rng);
}

TEST(WorldModelOptions, DefaultIsValid) {
  EXPECT_NO_THROW(WorldModelOptions{}.Validate());
}

TEST(WorldModel, FirstScanDiscoversButChangesNothing) {
  WorldModel model;
  core::Rng rng(1);
  const VoxelChanges changes = model.Insert(WallScan(rng));
  EXPECT_FALSE(changes.discovered.empty());
  EXPECT_TRUE(changes.occupied.empty());
  EXPECT_TRUE(changes.freed.empty());  // unknown -> free is not a change
  EXPECT_EQ(model.At({3.05, 0.05, 0.35}), Occupancy::kOccupied);
  EXPECT_EQ(model.At({1.55, 0.05, 0.35}), Occupancy::kFree);
  EXPECT_EQ(model.At({-5, -5, 5}), Occupancy::kUnknown);
}

TEST(WorldModel, RemovedWallIsReportedFreed) {
  WorldModel model;
  core::Rng rng(1);
  for (int i = 0; i < 3; ++i) model.Insert(WallScan(rng));
  LidarOptions o;
  o.beams = 60;
  o.field_of_view = M_PI / 3;
  size_t freed = 0;
  for (int i = 0; i < 20; ++i) {
    freed += model.Insert(ScanLidar(GroundTruthWorld(), {0, 0, 0}, 0.0, o, rng))
                 .freed.size();
  }
  EXPECT_GT(freed, 0u);
  EXPECT_EQ(model.At({3.05, 0.05, 0.35}), Occupancy::kFree);
}

TEST(WorldModel, ForgetsWhatLiesInABoxAndNothingElse) {
  WorldModel model(WorldModelOptions{0.25});
  // A 4 x 4 x 1 m slab: pruned into large leaves, which the box cuts.
  model.FillBox({{0, 0, 0}, {4, 4, 1}}, WorldModel::Fill::kOccupied);
  const VoxelCounts all = model.CountVoxels({0, 0, 0}, {4, 4, 1});
  ASSERT_EQ(all.occupied, 16 * 16 * 4);
  // Voxel centres x in 1.125 .. 2.375 and y in 1.125 .. 2.875: 6 x 8.
  const Box forgotten{{0.9, 0.9, -1}, {2.6, 3.1, 2}};
  EXPECT_EQ(model.Forget(forgotten), 6 * 8 * 4);
  EXPECT_EQ(model.CountVoxels({0, 0, 0}, {4, 4, 1}).occupied,
            all.occupied - 6 * 8 * 4);
  EXPECT_EQ(model.At({1.0, 1.0, 0.5}), Occupancy::kUnknown);
  EXPECT_EQ(model.At({2.4, 2.9, 0.5}), Occupancy::kUnknown);
  EXPECT_EQ(model.At({0.8, 1.0, 0.5}), Occupancy::kOccupied);   // centre 0.875
  EXPECT_EQ(model.At({2.55, 2.0, 0.5}), Occupancy::kOccupied);  // 2.625
  // Everything: nothing known is left, not even a root.
  model.Forget({{-10, -10, -10}, {10, 10, 10}});
  EXPECT_EQ(model.num_nodes(), 0u);
  EXPECT_EQ(model.At({3.5, 3.5, 0.5}), Occupancy::kUnknown);
}

// At 0.1 m OctoMap's float centres of pruned leaves fall a hair off the
// voxel grid: every voxel in the box goes all the same.
TEST(WorldModel, ForgetsEveryVoxelOfAScannedBoxAtAFineResolution) {
  for (const double resolution : {0.1, 0.05}) {
    SCOPED_TRACE(resolution);
    WorldModel model(WorldModelOptions{resolution});
    core::Rng rng(1);
    // Enough scans that free space clamps and prunes into large leaves.
    for (int i = 0; i < 40; ++i) model.Insert(WallScan(rng));
    const Eigen::Vector3d lo(0.33, -1.27, -0.5), hi(3.61, 1.42, 1.5);
    const VoxelCounts before = model.CountVoxels(lo, hi);
    ASSERT_GT(before.free + before.occupied, 100);
    model.Forget({lo, hi});
    // The voxels that reach into the box shrunk by half a voxel are those
    // whose centres lie in the box.
    const Eigen::Vector3d inset = Eigen::Vector3d::Constant(resolution / 2);
    const VoxelCounts after = model.CountVoxels(lo + inset, hi - inset);
    EXPECT_EQ(after.free + after.occupied, 0);
    EXPECT_GT(model.CountVoxels({-5, -5, -5}, {10, 10, 5}).free, 0);
  }
}

TEST(WorldModel, AForgottenVoxelSeenAgainIsDiscoveredNotChanged) {
  WorldModel model;
  core::Rng rng(1);
  model.Insert(WallScan(rng));
  EXPECT_GT(model.Forget({{-20, -20, -5}, {20, 20, 5}}), 0);
  const VoxelChanges again = model.Insert(WallScan(rng));
  EXPECT_FALSE(again.HasChanges());
  EXPECT_FALSE(again.discovered.empty());
  EXPECT_FALSE(again.newly_free.empty());
}

TEST(WorldModel, SavesAndLoadsBothFormats) {
  WorldModel model;
  core::Rng rng(3);
  model.Insert(WallScan(rng));
  for (const char* ext : {".bt", ".ot"}) {
    const std::string path = TempPath(std::string("tree") + ext);
    model.Save(path);
    const WorldModel loaded = WorldModel::Load(path);
    EXPECT_EQ(loaded.num_occupied_leaves(), model.num_occupied_leaves()) << ext;
    EXPECT_DOUBLE_EQ(loaded.resolution(), 0.1);
  }
}

// Issue 21: `map convert 4x4 out.bt` overwrote whatever another user's
// `out.bt.tmp` link pointed at. Now the link is left alone.
TEST(WorldModel, SavingNeverFollowsALinkAtTheOldTemporaryName) {
  WorldModel model;
  core::Rng rng(3);
  model.Insert(WallScan(rng));
  const std::string victim = TempPath("victim.txt");
  { std::ofstream(victim) << "precious"; }
  const std::string path = TempPath("linked.bt");
  std::filesystem::remove(path + ".tmp");
  std::filesystem::create_symlink(victim, path + ".tmp");
  model.Save(path);
  std::ifstream in(victim);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "precious");
  EXPECT_EQ(WorldModel::Load(path).num_occupied_leaves(),
            model.num_occupied_leaves());
  std::filesystem::remove(path + ".tmp");
}

// A voxel counts once whichever leaf holds it: boxes through pruned leaves
// (a column, a slab, a corner) count what a voxel-by-voxel walk finds.
TEST(WorldModel, CountsPrunedVoxelsAsTheirVoxels) {
  WorldModelOptions options;
  options.resolution = 0.2;
  WorldModel model(options);
  // Misses through a 1.6 m cube until its voxels clamp free and prune, and
  // hits on a face beyond it.
  for (int repeat = 0; repeat < 12; ++repeat) {
    Scan scan;
    scan.origin = {0.05, 0.05, 0.05};
    scan.max_range = 10;
    for (double x = 0.05; x < 1.6; x += 0.1) {
      for (double y = 0.05; y < 1.6; y += 0.1) {
        scan.misses.push_back(
            scan.origin + (Eigen::Vector3d(x, y, 1.55) - scan.origin) * 1.01);
        scan.hits.push_back({x + 1.6, y, 1.7});
      }
    }
    model.Insert(scan);
  }
  long pruned = 0;
  model.ForEachLeaf(
      {0, 0, 0}, {1.6, 1.6, 1.6},
      [&](const Eigen::Vector3d&, double size, bool) { pruned += size > 0.3; });
  ASSERT_GT(pruned, 0) << "no leaf was pruned: the test checks nothing";
  const auto walk = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    VoxelCounts counts;
    const Eigen::Vector3i a = *model.VoxelIndexOf(lo);
    const Eigen::Vector3i b = *model.VoxelIndexOf(hi);
    for (int i = a.x(); i <= b.x(); ++i) {
      for (int j = a.y(); j <= b.y(); ++j) {
        for (int k = a.z(); k <= b.z(); ++k) {
          const Occupancy o =
              model.At(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5) * 0.2);
          if (o == Occupancy::kFree) ++counts.free;
          if (o == Occupancy::kOccupied) ++counts.occupied;
        }
      }
    }
    return counts;
  };
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes = {
      {{0.7, 0.7, 0.1}, {0.7, 0.7, 1.5}},        // a column at a voxel centre
      {{0.5, 0.9, 0.0}, {1.3, 0.9, 1.6}},        // a wall one voxel thick
      {{0.25, 0.35, 0.45}, {1.15, 1.05, 0.95}},  // corners mid-voxel
      {{0.0, 0.0, 0.0}, {3.4, 1.6, 1.8}},        // the cube and the hits
  };
  for (const auto& [lo, hi] : boxes) {
    SCOPED_TRACE(::testing::Message()
                 << lo.transpose() << " to " << hi.transpose());
    const VoxelCounts counted = model.CountVoxels(lo, hi);
    const VoxelCounts walked = walk(lo, hi);
    EXPECT_GT(walked.free, 0);
    EXPECT_EQ(counted.free, walked.free);
    EXPECT_EQ(counted.occupied, walked.occupied);
  }
}

// After an insertion the counts come from the inserter's mirror of the tree;
// a copy (which has none until its first insertion) counts from the tree:
// boxes of every shape, in a scanned room with pruned leaves, agree.
TEST(WorldModel, CountsTheSameFromTheMirrorAsFromTheTree) {
  core::Rng rng(3);
  WorldModelOptions options;
  options.resolution = 0.2;
  WorldModel model(options);
  for (int repeat = 0; repeat < 8; ++repeat) {
    Scan scan;
    scan.origin = {1.0 + 0.1 * repeat, 1.0, 0.5};
    scan.max_range = 6;
    for (int beam = 0; beam < 2000; ++beam) {
      const Eigen::Vector3d d(rng.Uniform(-1, 1), rng.Uniform(-1, 1),
                              rng.Uniform(-0.5, 0.5));
      const double range = rng.Uniform(0.5, 5.0);
      scan.hits.push_back(scan.origin + range * d.normalized());
    }
    model.Insert(scan);
  }
  const WorldModel copy(model);
  for (int box = 0; box < 200; ++box) {
    const Eigen::Vector3d a(rng.Uniform(-4, 6), rng.Uniform(-4, 6),
                            rng.Uniform(-2, 3));
    Eigen::Vector3d b =
        a + Eigen::Vector3d(rng.Uniform(0, 3), rng.Uniform(0, 3),
                            rng.Uniform(0, 2));
    if (box % 4 == 0) b.x() = a.x();  // a wall
    if (box % 8 == 0) b.y() = a.y();  // a column
    SCOPED_TRACE(::testing::Message()
                 << a.transpose() << " to " << b.transpose());
    const VoxelCounts mirrored = model.CountVoxels(a, b);
    const VoxelCounts walked = copy.CountVoxels(a, b);
    EXPECT_EQ(mirrored.free, walked.free);
    EXPECT_EQ(mirrored.occupied, walked.occupied);
  }
  const VoxelCounts all = model.CountVoxels({-9, -9, -9}, {9, 9, 9});
  EXPECT_GT(all.free, 1000);
  EXPECT_GT(all.occupied, 1000);
}

// Issue 21: a height band beyond the octree's 2^16 keys a side crashed every
// command that projected geb079 (OctoMap's box iterator is undefined there).
// Queries are clipped to the key range: nothing lies outside it.
TEST(WorldModel, QueriesBeyondTheKeyRangeAreClipped) {
  const WorldModel model =
      WorldModel::Load(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  const double h = OctreeHalfExtent(model.resolution());
  EXPECT_DOUBLE_EQ(h, 32768 * 0.08);
  const VoxelCounts all =
      model.CountVoxels({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
  const VoxelCounts inside = model.CountVoxels(
      Eigen::Vector3d::Constant(-h / 2), Eigen::Vector3d::Constant(h / 2));
  EXPECT_GT(all.occupied, 0);
  EXPECT_EQ(all.occupied, inside.occupied);
  EXPECT_EQ(all.free, inside.free);
  const VoxelCounts beyond = model.CountVoxels({0, 0, 2 * h}, {1, 1, 3 * h});
  EXPECT_EQ(beyond.occupied + beyond.free, 0);
}

TEST(WorldModel, FillsOnlyInsideTheKeyRange) {
  WorldModelOptions options;
  options.resolution = 1;
  WorldModel model(options);
  model.FillBox({{0, 0, 1e6}, {2, 2, 2e6}}, WorldModel::Fill::kOccupied);
  EXPECT_EQ(model.num_occupied_leaves(), 0u);
  model.FillBox({{0, 0, 0}, {2, 2, 1e6}}, WorldModel::Fill::kOccupied);
  EXPECT_EQ(model.CountVoxels({0, 0, 0}, {2, 2, 1e6}).occupied, 4 * 32768);
}

TEST(WorldModel, RefusesResolutionsOctoMapCannotHold) {
  for (const double bad : {0.0, 1e-5, 1e300, std::nan("")}) {
    WorldModelOptions options;
    options.resolution = bad;
    EXPECT_THAT([&] { options.Validate(); },
                ThrowsMessage<core::InputError>(
                    HasSubstr("world_model.resolution = ")));
  }
  std::ifstream in(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt",
                   std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const size_t res = text.find("res 0.08");
  ASSERT_NE(res, std::string::npos);
  for (const char* bad : {"res 1e-300", "res 1e300", "res 1e-5"}) {
    std::string edited = text;
    edited.replace(res, 8, bad);
    const std::string path = TempPath("res.bt");
    std::ofstream(path, std::ios::binary) << edited;
    EXPECT_THAT([&] { WorldModel::Load(path); },
                ThrowsMessage<core::InputError>(
                    HasSubstr(path + ":6: the header's res = ")))
        << bad;
  }
}

// OctoMap's own sample: a scanned building floor at 0.08 m.
TEST(WorldModel, LoadsGeb079) {
  const WorldModel model =
      WorldModel::Load(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  EXPECT_EQ(model.num_nodes(), 532566u);
  EXPECT_EQ(model.num_occupied_leaves(), 143729u);
  EXPECT_NEAR(model.resolution(), 0.08, 1e-9);
}

// Every node of `read` (an OcTree) is the node of `source` at the same place
// in OctoMap's tree order: the same key, depth, log-odds and leafness.
template <class Tree>
void ExpectSameOccupancy(const Tree& source, const octomap::OcTree& read) {
  ASSERT_EQ(read.size(), source.size());
  EXPECT_EQ(read.getResolution(), source.getResolution());
  auto it = read.begin_tree();
  for (auto s = source.begin_tree(), end = source.end_tree(); s != end;
       ++s, ++it) {
    ASSERT_EQ(it.getDepth(), s.getDepth());
    ASSERT_EQ(it.getKey(), s.getKey());
    ASSERT_EQ(it->getLogOdds(), s->getLogOdds());
    ASSERT_EQ(it.isLeaf(), s.isLeaf());
  }
}

// A tree of `Tree` type made through OctoMap's API: a scan of a box room
// from two poses, so that log-odds vary and some leaves are pruned.
template <class Tree>
void FillThroughOctomap(Tree& tree) {
  octomap::Pointcloud cloud;
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * i / 400;
    cloud.push_back(static_cast<float>(2.0 * std::cos(a)),
                    static_cast<float>(1.5 * std::sin(a)),
                    static_cast<float>(0.2 + 0.6 * (i % 7) / 7.0));
  }
  tree.insertPointCloud(cloud, octomap::point3d(0, 0, 0.5));
  tree.insertPointCloud(cloud, octomap::point3d(0.3, -0.2, 0.4));
}

// The real 3D files: OctoMap's ColorOcTree and OcTreeStamped, written
// by OctoMap in both formats, load as occupancy: the .ot's every node and
// log-odds (colours and stamps dropped), the .bt's as OctoMap's own reader of
// that type reads it.
TEST(WorldModel, LoadsEveryOccupancyOctreeTypeAsOccupancy) {
  octomap::ColorOcTree color(0.1);
  FillThroughOctomap(color);
  for (auto it = color.begin_leafs(); it != color.end_leafs(); ++it) {
    color.setNodeColor(it.getKey(), 200, static_cast<uint8_t>(it.getDepth()),
                       40);
  }
  octomap::OcTreeStamped stamped(0.1);
  FillThroughOctomap(stamped);
  octomap::OcTree plain(0.1);
  FillThroughOctomap(plain);
  const auto check = [&](auto& source, const std::string& name,
                         auto&& make_empty) {
    SCOPED_TRACE(name);
    const std::string ot = TempPath(name + ".ot"), bt = TempPath(name + ".bt");
    ASSERT_TRUE(source.write(ot));
    {
      std::ofstream out(bt, std::ios::binary);
      ASSERT_TRUE(source.writeBinaryConst(out));  // writeBinary would prune
    }
    std::string type;
    ExpectSameOccupancy(source, WorldModel::Load(ot, &type).octree());
    EXPECT_EQ(type, name);
    auto octomap_read = make_empty();
    {
      std::ifstream in(bt, std::ios::binary);
      ASSERT_TRUE(octomap_read.readBinary(in));
    }
    ExpectSameOccupancy(octomap_read, WorldModel::Load(bt, &type).octree());
    EXPECT_EQ(type, name);
    std::filesystem::remove(ot);
    std::filesystem::remove(bt);
  };
  check(color, "ColorOcTree", [] { return octomap::ColorOcTree(0.1); });
  check(stamped, "OcTreeStamped", [] { return octomap::OcTreeStamped(0.1); });
  check(plain, "OcTree", [] { return octomap::OcTree(0.1); });
}

// A ColorOcTree .ot cut inside its last node's colour is refused by name,
// before OctoMap reads it; read as an OcTree's layout (no colour bytes) the
// same file holds too many nodes' worth of data and is refused too.
TEST(WorldModel, RejectsATruncatedOrMislabelledColorOcTree) {
  octomap::ColorOcTree color(0.1);
  FillThroughOctomap(color);
  const std::string whole = TempPath("whole_color.ot");
  ASSERT_TRUE(color.write(whole));
  std::string text;
  {
    std::ifstream in(whole, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string cut = TempPath("cut_color.ot");
  std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() - 2);
  EXPECT_THAT([&] { WorldModel::Load(cut); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("cut_color.ot: the node data end after")));
  const size_t id_at = text.find("id ColorOcTree");
  ASSERT_NE(id_at, std::string::npos);
  const std::string relabelled = TempPath("relabelled_color.ot");
  std::ofstream(relabelled, std::ios::binary)
      << text.substr(0, id_at) << "id OcTree" << text.substr(id_at + 14);
  EXPECT_THROW(WorldModel::Load(relabelled), core::InputError);
  for (const auto& p : {whole, cut, relabelled}) std::filesystem::remove(p);
}

TEST(WorldModel, RejectsCorruptFilesNamingThem) {
  const std::string bad_header = TempPath("bad.bt");
  std::ofstream(bad_header) << "hello\n";
  EXPECT_THAT(
      [&] { WorldModel::Load(bad_header); },
      ThrowsMessage<core::InputError>(HasSubstr("is not an OctoMap header")));
  const std::string truncated = TempPath("truncated.bt");
  std::ofstream(truncated)
      << "# Octomap OcTree binary file\nid OcTree\nsize 1000\nres 0.1\ndata\n";
  EXPECT_THAT([&] { WorldModel::Load(truncated); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("the node data end after 1 nodes; the header "
                            "promises 1000")));
  // A real tree whose header lies about its size, and one of another octree
  // type.
  WorldModel model_to_corrupt;
  core::Rng rng(2);
  model_to_corrupt.Insert(WallScan(rng));
  const std::string good = TempPath("good.bt");
  model_to_corrupt.Save(good);
  std::string text;
  {
    std::ifstream in(good, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t size_at = text.find("size ");
  const size_t size_end = text.find('\n', size_at);
  const std::string wrong_size = TempPath("size.bt");
  std::ofstream(wrong_size, std::ios::binary)
      << text.substr(0, size_at) << "size 7" << text.substr(size_end);
  EXPECT_THAT([&] { WorldModel::Load(wrong_size); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("the data hold more than the header's 7 nodes")));
  // A size beyond the memory cap is refused before OctoMap allocates.
  std::ofstream(wrong_size, std::ios::binary)
      << text.substr(0, size_at) << "size 99999999" << text.substr(size_end);
  EXPECT_THAT([&] { WorldModel::Load(wrong_size); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("(99999999 octree nodes) needs about 7.45 GiB")));
  const size_t id_at = text.find("id OcTree");
  const std::string other_type = TempPath("type.bt");
  std::ofstream(other_type, std::ios::binary)
      << text.substr(0, id_at) << "id CountingOcTree" << text.substr(id_at + 9);
  EXPECT_THAT([&] { WorldModel::Load(other_type); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "the header's id is 'CountingOcTree'; expected an "
                  "occupancy octree: 'id OcTree', 'id ColorOcTree' or 'id "
                  "OcTreeStamped'")));
  EXPECT_THAT([&] { WorldModel::Load("/nonexistent.bt"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("/nonexistent.bt: cannot open")));
  WorldModel model;
  EXPECT_THAT(
      [&] { model.Save(TempPath("x.png")); },
      ThrowsMessage<core::InputError>(HasSubstr("expected .bt or .ot")));
}

// IndexOccupiedVoxels's bitset walks OctoMap's castRay: the same hits at the
// same distances, level rays and slanted ones, from inside the building and
// from beyond its box; and any change drops the index.
TEST(WorldModel, OccupiedVoxelIndexCastsOctomapsRays) {
  const WorldModel octree =
      WorldModel::Load(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  WorldModel indexed = octree;
  ASSERT_TRUE(indexed.IndexOccupiedVoxels());
  core::Rng rng(9);
  long hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d origin(rng.Uniform(-12, 40), rng.Uniform(-6, 6),
                                 rng.Uniform(-1, 4));
    Eigen::Vector3d direction(rng.Uniform(-1, 1), rng.Uniform(-1, 1),
                              i % 2 ? 0.0 : rng.Uniform(-0.3, 0.3));
    direction.normalize();
    const double range = rng.Uniform(0.5, 12);
    const auto expected = octree.CastRay(origin, direction, range);
    const auto found = indexed.CastRay(origin, direction, range);
    ASSERT_EQ(found.has_value(), expected.has_value()) << "ray " << i;
    if (found) {
      ASSERT_EQ(*found, *expected) << "ray " << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 5000);
  // A box filled across a free ray: the index is dropped, the ray sees it.
  const Eigen::Vector3d origin(0, 0, 0.5), east(1, 0, 0);
  const auto before = indexed.CastRay(origin, east, 20);
  ASSERT_TRUE(!before || *before > 1.0);
  indexed.FillBox({{0.8, -0.3, 0.2}, {1.2, 0.3, 0.9}},
                  WorldModel::Fill::kOccupied);
  const auto after = indexed.CastRay(origin, east, 20);
  ASSERT_TRUE(after.has_value());
  EXPECT_LT(*after, 1.0);
}

}  // namespace
}  // namespace volohm::mapping
