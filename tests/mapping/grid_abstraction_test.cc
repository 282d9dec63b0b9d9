#include "mapping/grid_abstraction.h"

#include <gtest/gtest.h>

#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"

namespace volohm::mapping {
namespace {

// The walled 10 m x 10 m room of 1 m cells, mapped by a noisy lidar from three
// viewpoints.
struct MappedRoom {
  MappedRoom() {
    core::Grid<uint8_t> blocked(10, 10, 0);
    for (int i = 0; i < 10; ++i) {
      blocked.at({0, i}) = blocked.at({9, i}) = blocked.at({i, 0}) =
          blocked.at({i, 9}) = 1;
    }
    blocked.at({4, 4}) = 1;  // a pillar
    world = GroundTruthWorld::FromGrid(blocked, {});
    lidar.beams = 720;
    lidar.range_noise_sd = 0.02;
    options.frame.rows = options.frame.cols = 10;
    options.robot_radius = 0.3;
    for (int i = 0; i < 30; ++i) Scan(i);
  }
  VoxelChanges Scan(int i) {
    const Pose2 poses[3] = {{2.5, 2.5, 0}, {7.5, 7.5, 0}, {2.5, 7.5, 0}};
    return model.Insert(ScanLidar(world, poses[i % 3], 0.0, lidar, rng));
  }

  GroundTruthWorld world;
  LidarOptions lidar;
  WorldModel model;
  GridAbstractionOptions options;
  core::Rng rng{4};
};

TEST(GridAbstractionOptions, DefaultIsValid) {
  EXPECT_NO_THROW(GridAbstractionOptions{}.Validate());
}

TEST(GridAbstraction, WallsAndPillarBlockAndTheRestOfTheRoomIsFree) {
  MappedRoom room;
  const GridAbstraction abstraction(room.model, room.options);
  EXPECT_EQ(abstraction.projection().rows(), 100);
  const auto& cells = abstraction.cells();
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) {
      const bool wall = r == 0 || r == 9 || c == 0 || c == 9;
      const bool corner = (r == 0 || r == 9) && (c == 0 || c == 9);
      if (corner) continue;  // corners are never seen from inside
      const CellState expected =
          wall || (r == 4 && c == 4) ? CellState::kBlocked : CellState::kFree;
      EXPECT_EQ(cells.at({r, c}), expected) << "cell " << core::Cell{r, c};
    }
  }
}

TEST(GridAbstraction, LargeRobotBlocksCellsNextToObstacles) {
  MappedRoom room;
  room.options.robot_radius =
      0.6;  // more than the 0.5 m from a centre to the next cell
  const GridAbstraction abstraction(room.model, room.options);
  EXPECT_EQ(abstraction.cells().at({4, 5}), CellState::kBlocked);
  EXPECT_EQ(abstraction.cells().at({5, 5}),
            CellState::kFree);  // diagonal: 0.71 m away
}

TEST(GridAbstraction, UnseenSpaceStaysUnknown) {
  MappedRoom room;
  room.options.frame.rows = room.options.frame.cols =
      12;  // two rows beyond the walls
  const GridAbstraction abstraction(room.model, room.options);
  EXPECT_EQ(abstraction.cells().at({11, 11}), CellState::kUnknown);
  EXPECT_EQ(abstraction.cells().at({10, 5}), CellState::kUnknown);
}

// After a change, the incremental update must agree with a rebuild from
// scratch, having recomputed only what the change reached.
TEST(GridAbstraction, IncrementalUpdateMatchesARebuild) {
  MappedRoom room;
  GridAbstraction incremental(room.model, room.options);
  room.world.AddBox({{6.02, 2.02, 0}, {6.98, 2.98, 1}});
  std::vector<core::Cell> changed;
  int max_columns = 0;
  for (int i = 0; i < 12; ++i) {
    const auto cells = incremental.Update(room.model, room.Scan(i));
    changed.insert(changed.end(), cells.begin(), cells.end());
    max_columns = std::max(max_columns, incremental.columns_recomputed());
  }
  const GridAbstraction rebuilt(room.model, room.options);
  EXPECT_EQ(incremental.projection(), rebuilt.projection());
  EXPECT_EQ(incremental.cells(), rebuilt.cells());
  EXPECT_EQ(incremental.cells().at({2, 6}), CellState::kBlocked);
  EXPECT_NE(std::find(changed.begin(), changed.end(), core::Cell{2, 6}),
            changed.end());
  EXPECT_LT(max_columns, 2000);  // of 10,000 columns
}

// The real scanned floor abstracts into 1 m cells: its corridor is free along
// its length.
TEST(GridAbstraction, AbstractsGeb079) {
  const WorldModel model =
      WorldModel::Load(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  GridAbstractionOptions options;
  options.frame.origin_x = -8;
  options.frame.origin_y = -8;
  options.frame.rows = 16;
  options.frame.cols = 39;
  options.frame.z_min = 0.2;
  options.frame.z_max = 1.5;
  options.robot_radius = 0.2;
  const GridAbstraction abstraction(model, options);
  int free_in_corridor = 0, counts[3] = {0, 0, 0};
  for (int c = 0; c < 39; ++c)
    free_in_corridor += abstraction.cells().at({7, c}) == CellState::kFree;
  for (int i = 0; i < abstraction.cells().size(); ++i) {
    ++counts[static_cast<int>(abstraction.cells()[i])];
  }
  EXPECT_GT(free_in_corridor, 15);  // the corridor row y in [-1, 0]
  EXPECT_GT(counts[0], 0);          // unknown beyond the scan
  EXPECT_GT(counts[1], 0);          // free
  EXPECT_GT(counts[2], 0);          // blocked
}

}  // namespace
}  // namespace volohm::mapping
