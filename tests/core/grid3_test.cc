#include "core/grid3.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "core/check.h"

namespace volohm::core {
namespace {

TEST(Grid3, IndexesLayersOfRowsOfColumns) {
  Grid3<int> g(2, 3, 4, 0);
  EXPECT_EQ(g.size(), 24);
  EXPECT_EQ(g.Index({1, 2, 3}), 23);
  EXPECT_EQ(g.CellOf(17), (Cell3{1, 1, 1}));
  for (int i = 0; i < g.size(); ++i) EXPECT_EQ(g.Index(g.CellOf(i)), i);
  EXPECT_FALSE(g.Contains({2, 0, 0}));
  EXPECT_FALSE(g.Contains({0, -1, 0}));
  EXPECT_THAT([] { Grid3<int>(0, 1, 1, 0); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("grid size 0x1x1 is invalid")));
  EXPECT_THAT([] { Grid3<char>(2048, 2048, 2048, 0); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("expected at most 1073741824 cells")));
}

TEST(Moves3, AreTheSixFacesThenTheTwentyDiagonals) {
  const std::vector<Move3>& six = Moves3(false);
  const std::vector<Move3>& all = Moves3(true);
  ASSERT_EQ(six.size(), 6u);
  ASSERT_EQ(all.size(), 26u);
  std::set<std::tuple<int, int, int>> distinct;
  for (size_t i = 0; i < all.size(); ++i) {
    const Move3& m = all[i];
    distinct.insert({m.dl, m.dr, m.dc});
    EXPECT_EQ(m.axes(), i < 6 ? 1 : i < 18 ? 2 : 3) << i;
    EXPECT_DOUBLE_EQ(m.cost(), std::sqrt(static_cast<double>(m.axes())));
    if (i < 6)
      EXPECT_EQ(std::tie(m.dl, m.dr, m.dc),
                std::tie(six[i].dl, six[i].dr, six[i].dc));
  }
  EXPECT_EQ(distinct.size(), 26u);
  EXPECT_EQ(distinct.count({0, 0, 0}), 0u);
}

// A corner move is clear only when all seven other cells of its 2 x 2 x 2 box
// are free: each one alone blocks it.
TEST(MoveIsClear, NeedsEveryCellOfTheMovesBoundingBox) {
  const Cell3 from{0, 0, 0};
  const Move3 corner{1, 1, 1};
  const auto free_but = [](Cell3 blocked) {
    return [blocked](Cell3 c) {
      return c != blocked && c.layer >= 0 && c.layer <= 1 && c.row >= 0 &&
             c.row <= 1 && c.col >= 0 && c.col <= 1;
    };
  };
  EXPECT_TRUE(MoveIsClear(from, corner, free_but({5, 5, 5})));
  for (int l = 0; l <= 1; ++l) {
    for (int r = 0; r <= 1; ++r) {
      for (int c = 0; c <= 1; ++c) {
        if (l + r + c == 0) continue;  // the cell it leaves
        EXPECT_FALSE(MoveIsClear(from, corner, free_but({l, r, c})))
            << Cell3{l, r, c};
      }
    }
  }
  // A face move looks at its target only.
  EXPECT_TRUE(MoveIsClear(from, Move3{0, 0, 1}, free_but({0, 1, 1})));
  EXPECT_FALSE(MoveIsClear(from, Move3{0, 0, 1}, free_but({0, 0, 1})));
}

}  // namespace
}  // namespace volohm::core
