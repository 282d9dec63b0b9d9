#include "mapping/grid_abstraction_3d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/check.h"
#include "core/rng.h"
#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// A 6 m x 6 m x 3 m volume in cells of 0.5 m, for a drone of radius 0.2 m.
GridAbstraction3dOptions Volume() {
  GridAbstraction3dOptions o;
  o.frame.cell_size = 0.5;
  o.frame.layers = 6;
  o.frame.rows = 12;
  o.frame.cols = 12;
  o.drone_radius = 0.2;
  return o;
}

TEST(GridAbstraction3dOptions, DefaultIsValid) {
  EXPECT_NO_THROW(GridAbstraction3dOptions{}.Validate());
  EXPECT_NO_THROW(Volume().Validate());
}

TEST(GridAbstraction3dOptions, RefusesARadiusOfACellOrMore) {
  GridAbstraction3dOptions o = Volume();
  o.drone_radius = 0.5;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "drone_radius = 0.5 m is invalid; expected 0 <= it < the "
                  "cell size 0.5 m")));
  o.drone_radius = 0.1;
  o.frame.layers = 0;
  EXPECT_THAT([&] { o.Validate(); },
              ThrowsMessage<core::InputError>(HasSubstr("cell grid 0x12x12")));
}

// The rule, voxel by voxel: cell (0, 0, 0) is centred at (0.25, 0.25, 0.25);
// with a radius of 0.2 m at 0.1 m voxels its sample is the voxels whose
// centres lie within 0.2 m of it.
TEST(GridAbstraction3d, AnOccupiedVoxelBlocksACellOnlyWithinTheRadius) {
  GridAbstraction3dOptions o = Volume();
  WorldModel model;
  EXPECT_EQ(GridAbstraction3d(model, o).cells().at({0, 0, 0}),
            CellState::kUnknown);
  // Everything around known free: the cell is free.
  model.FillBox({{-0.5, -0.5, -0.5}, {1.0, 1.0, 1.0}}, WorldModel::Fill::kFree);
  EXPECT_EQ(GridAbstraction3d(model, o).cells().at({0, 0, 0}),
            CellState::kFree);
  // The voxel centred at (0.05, 0.25, 0.25) is 0.2 m away: inside.
  WorldModel near = model;
  near.FillBox({{0.01, 0.21, 0.21}, {0.09, 0.29, 0.29}},
               WorldModel::Fill::kOccupied);
  EXPECT_EQ(GridAbstraction3d(near, o).cells().at({0, 0, 0}),
            CellState::kBlocked);
  // The voxel centred at (0.05, 0.05, 0.25) is 0.28 m away: outside.
  WorldModel corner = model;
  corner.FillBox({{0.01, 0.01, 0.21}, {0.09, 0.09, 0.29}},
                 WorldModel::Fill::kOccupied);
  EXPECT_EQ(GridAbstraction3d(corner, o).cells().at({0, 0, 0}),
            CellState::kFree);
  // With no radius the sample is the centre's voxel alone.
  o.drone_radius = 0;
  EXPECT_EQ(GridAbstraction3d(near, o).cells().at({0, 0, 0}), CellState::kFree);
}

TEST(GridAbstraction3d, HalfTheSampleKnownFreeMakesACellFree) {
  const GridAbstraction3dOptions o = Volume();
  // Known free below z = 0.2 only: the sample's lowest voxel centres (0.05 and
  // 0.15 m) are known, the rest (0.25 to 0.45 m) not: unknown.
  WorldModel low;
  low.FillBox({{-0.5, -0.5, -0.5}, {1.0, 1.0, 0.19}}, WorldModel::Fill::kFree);
  EXPECT_EQ(GridAbstraction3d(low, o).cells().at({0, 0, 0}),
            CellState::kUnknown);
  // Known free up to z = 0.3: the centre layer and those below it, more than
  // half of the sphere: free.
  WorldModel half;
  half.FillBox({{-0.5, -0.5, -0.5}, {1.0, 1.0, 0.29}}, WorldModel::Fill::kFree);
  EXPECT_EQ(GridAbstraction3d(half, o).cells().at({0, 0, 0}), CellState::kFree);
}

// A drone's depth camera scans a volume of shelves and a box in mid-air from
// seeded poses; after every scan the incremental update equals a rebuild from
// the octree, and reports exactly the cells that changed. Then a box appears
// in mid-air, and the same holds while the drone looks at it.
TEST(GridAbstraction3d, IncrementalUpdatesEqualARebuildScanAfterScan) {
  GroundTruthWorld world;
  world.AddBox({{1.0, 1.0, 0.0}, {1.6, 4.0, 1.8}});  // a shelf
  world.AddBox({{3.5, 2.0, 1.2}, {4.5, 2.6, 1.6}});  // a beam in mid-air
  world.AddBox({{-1, -1, -0.2}, {7, 7, 0.0}});       // the floor
  const GridAbstraction3dOptions o = Volume();
  WorldModel model;
  GridAbstraction3d incremental(model, o);
  DepthCameraOptions camera;
  camera.rows = 16;
  camera.cols = 20;
  camera.range_noise_sd = 0.02;
  core::Rng rng(7);
  int changed_cells = 0, fewer_than_all = 0;
  for (int scan = 0; scan < 40; ++scan) {
    if (scan == 25) world.AddBox({{2.4, 4.4, 1.0}, {3.0, 5.0, 1.6}});
    const Pose2 pose{rng.Uniform(0.3, 5.7), rng.Uniform(0.3, 5.7),
                     rng.Uniform(-M_PI, M_PI)};
    camera.pitch = rng.Uniform(-0.4, 0.4);
    const double altitude = rng.Uniform(0.3, 2.7);
    const Scan s = ScanDepthCamera(world, pose, altitude - camera.mount_height,
                                   camera, rng);
    const core::Grid3<CellState> before = incremental.cells();
    const VoxelChanges changes = model.Insert(s);
    const std::vector<core::Cell3> changed = incremental.Update(model, changes);
    const GridAbstraction3d rebuilt(model, o);
    ASSERT_EQ(incremental.cells(), rebuilt.cells()) << "after scan " << scan;
    // The cells reported are those whose state differs from before.
    int differ = 0;
    for (int i = 0; i < before.size(); ++i) {
      differ += before[i] != rebuilt.cells()[i];
    }
    EXPECT_EQ(static_cast<int>(changed.size()), differ) << "scan " << scan;
    for (const core::Cell3& c : changed) {
      EXPECT_NE(before.at(c), rebuilt.cells().at(c)) << c;
    }
    changed_cells += differ;
    fewer_than_all += incremental.cells_recomputed() < before.size();
  }
  EXPECT_GT(changed_cells, 100);
  EXPECT_GT(fewer_than_all, 20);  // updates touch the cells near the changes
  // Faces near cell centres block cells; open air is free.
  int blocked = 0, free = 0;
  for (int i = 0; i < incremental.cells().size(); ++i) {
    blocked += incremental.cells()[i] == CellState::kBlocked;
    free += incremental.cells()[i] == CellState::kFree;
  }
  EXPECT_GT(blocked, 10);
  EXPECT_GT(free, 300);
}

}  // namespace
}  // namespace volohm::mapping
