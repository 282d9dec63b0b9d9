#include "core/frozen_lake_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace volohm::core {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(FrozenLakeMap, NamedMapsMatchGymnasium) {
  const TileMap four = NamedFrozenLakeMap("4x4");
  EXPECT_EQ(FormatFrozenLakeMap(four), "SFFF\nFHFH\nFFFH\nHFFG\n");
  EXPECT_EQ(CellsWithTile(four, Tile::kHole), (std::vector<int>{5, 7, 11, 12}));
  const TileMap eight = NamedFrozenLakeMap("8x8");
  EXPECT_EQ(CellsWithTile(eight, Tile::kHole),
            (std::vector<int>{19, 29, 35, 41, 42, 46, 49, 52, 54, 59}));
  EXPECT_EQ(CellsWithTile(eight, Tile::kGoal), (std::vector<int>{63}));
}

TEST(FrozenLakeMap, ShortestRoutesOfNamedMaps) {
  EXPECT_EQ(ShortestRouteLength(NamedFrozenLakeMap("4x4")), 6);
  EXPECT_EQ(ShortestRouteLength(NamedFrozenLakeMap("8x8")), 14);
}

TEST(FrozenLakeMap, ShortestRouteAvoidsHoles) {
  EXPECT_EQ(ShortestRouteLength(ParseFrozenLakeMap("SHG\nFFF\n", "t")), 4);
  EXPECT_EQ(ShortestRouteLength(ParseFrozenLakeMap("SHG\nHFF\n", "t")), -1);
}

TEST(FrozenLakeMap, ParsingIgnoresBlankLinesAndSpaces) {
  const TileMap map = ParseFrozenLakeMap("\n  SF \r\n\nFG\n", "t");
  EXPECT_EQ(map.rows(), 2);
  EXPECT_EQ(map.cols(), 2);
  EXPECT_EQ(map.at({1, 1}), Tile::kGoal);
}

TEST(FrozenLakeMap, RejectsNonRectangularMapNamingTheLine) {
  EXPECT_THAT([] { ParseFrozenLakeMap("SFF\nFG\n", "lake.txt"); },
              ThrowsMessage<InputError>(HasSubstr(
                  "lake.txt:2: row has 2 tiles but the first row has 3")));
}

TEST(FrozenLakeMap, RejectsUnknownCharacter) {
  EXPECT_THAT([] { ParseFrozenLakeMap("SFX\nFFG\n", "lake.txt"); },
              ThrowsMessage<InputError>(
                  HasSubstr("lake.txt:1: unknown map character 'X' at column "
                            "3; expected one of S, F, H, G")));
}

TEST(FrozenLakeMap, RejectsMapWithoutStartOrGoal) {
  EXPECT_THAT([] { ParseFrozenLakeMap("FFF\nFFG\n", "m"); },
              ThrowsMessage<InputError>(HasSubstr("no start tile")));
  EXPECT_THAT([] { ParseFrozenLakeMap("SFF\nFFF\n", "m"); },
              ThrowsMessage<InputError>(HasSubstr("no goal tile")));
  EXPECT_THAT([] { ParseFrozenLakeMap("\n\n", "m"); },
              ThrowsMessage<InputError>(HasSubstr("the map is empty")));
}

TEST(FrozenLakeMap, RejectsUnknownName) {
  EXPECT_THAT([] { NamedFrozenLakeMap("5x5"); },
              ThrowsMessage<InputError>(HasSubstr("expected 4x4 or 8x8")));
}

TEST(FrozenLakeMap, MissingFileIsNamed) {
  EXPECT_THAT([] { LoadFrozenLakeMap("/nonexistent/lake.txt"); },
              ThrowsMessage<InputError>(
                  HasSubstr("/nonexistent/lake.txt: cannot open")));
}

}  // namespace
}  // namespace volohm::core
