#include "mapping/map_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/text_file.h"
#include "mapping/movingai.h"
#include "mapping/world_model.h"

namespace volohm::mapping {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("volohm_mf_" + std::to_string(getpid()) + "_" + name))
      .string();
}

// A box seen from the side through a slab that holds it, and through one
// beside it: blocked exactly over its x-z rectangle in the first, nothing
// blocked in the second; from the front, over its y-z rectangle.
TEST(MapFiles, SideAndFrontViewsProjectTheSlabOnly) {
  WorldModel model;
  model.FillBox({{0, 0, 0}, {4, 4, 3}}, WorldModel::Fill::kFree);
  model.FillBox({{1.0, 2.0, 0.5}, {1.5, 2.5, 1.5}},
                WorldModel::Fill::kOccupied);
  const TopDownMap side = OctreeSideView(model, OctreeView::kSide, 1.9, 2.6);
  EXPECT_NEAR(side.cell_size, 0.1, 1e-12);
  int blocked = 0;
  for (int i = 0; i < side.cells.size(); ++i) {
    const core::Cell c = side.cells.CellOf(i);
    const double x = side.origin.x() + (c.col + 0.5) * 0.1;
    const double z = side.origin.y() + (c.row + 0.5) * 0.1;
    const bool in_box = x > 1.0 && x < 1.5 && z > 0.5 && z < 1.5;
    EXPECT_EQ(side.cells[i] == CellState::kBlocked, in_box) << x << " " << z;
    EXPECT_NE(side.cells[i], CellState::kUnknown) << x << " " << z;
    blocked += in_box;
  }
  EXPECT_EQ(blocked, 5 * 10);
  const TopDownMap beside = OctreeSideView(model, OctreeView::kSide, 3, 3.5);
  for (int i = 0; i < beside.cells.size(); ++i) {
    EXPECT_EQ(beside.cells[i], CellState::kFree);
  }
  const TopDownMap front = OctreeSideView(model, OctreeView::kFront, 0.9, 1.6);
  int front_blocked = 0;
  for (int i = 0; i < front.cells.size(); ++i) {
    front_blocked += front.cells[i] == CellState::kBlocked;
  }
  EXPECT_EQ(front_blocked, 5 * 10);
  EXPECT_THAT([&] { ParseOctreeView("above"); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr(
                  "unknown view 'above'; expected top, side or front")));
}

TEST(MapFiles, FormatsByNameAndExtension) {
  EXPECT_EQ(DetectMapFormat("4x4"), MapFormat::kFrozenLake);
  EXPECT_EQ(DetectMapFormat("a/b.map"), MapFormat::kMovingAi);
  EXPECT_EQ(DetectMapFormat("x.bt"), MapFormat::kOctree);
  EXPECT_EQ(DetectMapFormat("x.ot"), MapFormat::kOctree);
}

TEST(MapFiles, DescribesGridsAndGeb079) {
  const MapInfo lake = DescribeMap("4x4");
  EXPECT_EQ(lake.width, 4);
  EXPECT_EQ(lake.occupied, 4);  // the holes
  EXPECT_EQ(lake.free, 12);
  const MapInfo arena =
      DescribeMap(std::string(VOLOHM_SHARED_DATA) + "/movingai/dao/arena.map");
  EXPECT_EQ(arena.width, 49);
  EXPECT_EQ(arena.occupied + arena.free, 49 * 49);
  const MapInfo geb =
      DescribeMap(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt");
  EXPECT_EQ(geb.octree_nodes, 532566u);
  EXPECT_EQ(geb.octree_occupied_leaves, 143729u);
  EXPECT_NEAR(geb.resolution, 0.08, 1e-9);
  EXPECT_GT(geb.occupied, 1000);
  EXPECT_GT(geb.free, 1000);
  EXPECT_GT(geb.unknown, 0);
}

// A grid goes to an octree and back to a Moving AI slice with the same
// obstacles.
TEST(MapFiles, GridToOctreeToMovingAiRoundTrip) {
  const std::string lake = TempPath("lake.txt");
  core::WriteFileAtomically(lake, "SFFH\nFHFF\nFFFG\n");
  const std::string tree = TempPath("lake.bt");
  const std::string slice = TempPath("lake.map");
  ConvertMap(lake, tree, {}, {}, 0.25);
  const WorldModel model = WorldModel::Load(tree);
  EXPECT_EQ(model.At({3.5, 0.5, 0.5}),
            Occupancy::kOccupied);  // the hole at row 0, col 3
  EXPECT_EQ(model.At({0.5, 0.5, 0.5}), Occupancy::kFree);
  ConvertMap(tree, slice, {}, {}, 0.25);
  const MovingAiMap map = LoadMovingAiMap(slice);
  EXPECT_EQ(map.width(), 16);  // 4 cells of 4 voxels
  EXPECT_EQ(map.height(), 12);
  // Moving AI row 0 is the top of the slice: the grid's last row (largest y).
  EXPECT_FALSE(map.Passable(13, 11));  // grid row 0, col 3 (a hole)
  EXPECT_TRUE(map.Passable(1, 11));
  EXPECT_FALSE(map.Passable(5, 7));  // grid row 1, col 1
}

TEST(MapFiles, RenderWritesAPng) {
  const std::string png = TempPath("lake.png");
  RenderTopDown(LoadTopDown("8x8"), png, 64);
  const std::string bytes = core::ReadTextFile(png, "png");
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  EXPECT_GT(bytes.size(), 50u);
}

TEST(MapFiles, RejectsImpossibleConversions) {
  EXPECT_THAT([] { ConvertMap("4x4", TempPath("x.map"), {}, {}, 0.1); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("expected a grid to .bt/.ot, .bt/.ot to "
                                       ".map, any map to a map_server .yaml, "
                                       "or a .yaml to .bt/.ot")));
}

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

// Issue 21: `map convert 8x8 --cell-size 1000` (and a 1e18 m obstacle, and
// 1e-6 m voxels) ran for minutes and gigabytes; now they are refused first.
TEST(GridToOctree, RefusesAWorldBeyondTheKeyRangeOrTheMemoryCap) {
  const core::Grid<uint8_t> grid(8, 8, 0);
  GridWorldOptions world;
  world.cell_size = 1000;
  EXPECT_THAT(
      [&] { GridToOctree(grid, world, 0.1); },
      ThrowsMessage<core::InputError>(HasSubstr(
          "reaches 8000 m from the origin and spans [0, 1] m in height; an "
          "octree of 0.1 m voxels holds only (-3276.8, 3276.8) m")));
  world.cell_size = 1;
  world.obstacle_height = 1e18;
  EXPECT_THAT([&] { GridToOctree(grid, world, 0.1); },
              ThrowsMessage<core::InputError>(HasSubstr("1e+18 m high")));
  world.obstacle_height = 1;
  EXPECT_THAT([&] { GridToOctree(grid, world, 1e-6); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("the octree resolution = 1e-06 m is outside")));
  EXPECT_THAT(
      [&] { GridToOctree(core::Grid<uint8_t>(512, 512, 0), world, 0.1); },
      ThrowsMessage<core::InputError>(
          HasSubstr("(262144000 voxels) needs about")));
}

// One world whichever way a grid is converted: straight to an octree, or
// through a map_server map, each blocked cell lies at the same place.
TEST(MapFiles, AGridMeansOneWorldThroughEveryConversion) {
  const std::string direct = TempPath("direct.bt");
  const std::string yaml = TempPath("via.yaml");
  const std::string via = TempPath("via.bt");
  GridWorldOptions world;
  ConvertMap("8x8", direct, {}, world, 0.25);
  ConvertMap("8x8", yaml, {}, world, 0.25);
  ConvertMap(yaml, via, {}, world, 0.25);
  const WorldModel a = WorldModel::Load(direct);
  const WorldModel b = WorldModel::Load(via);
  const core::Grid<uint8_t> holes = LoadBlockedGrid("8x8");
  for (int i = 0; i < holes.size(); ++i) {
    const core::Cell c = holes.CellOf(i);
    const Eigen::Vector3d centre(c.col + 0.5, c.row + 0.5, 0.5);
    EXPECT_EQ(a.At(centre), holes[i] ? Occupancy::kOccupied : Occupancy::kFree);
    EXPECT_EQ(b.At(centre), a.At(centre)) << c.row << ", " << c.col;
  }
}

}  // namespace
}  // namespace volohm::mapping
