#include "planning/grid_astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace volohm::planning {
namespace {

core::Grid<uint8_t> Parse(const std::vector<std::string>& rows) {
  core::Grid<uint8_t> g(static_cast<int>(rows.size()),
                        static_cast<int>(rows[0].size()), 0);
  for (int r = 0; r < g.rows(); ++r) {
    for (int c = 0; c < g.cols(); ++c) g.at({r, c}) = rows[r][c] == '@' ? 1 : 0;
  }
  return g;
}

TEST(GridAStar, OpenGridUsesDiagonals) {
  const auto g = Parse({".....", ".....", "....."});
  const auto r = GridAStar(g, {0, 0}, {2, 4});
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, 2 * std::sqrt(2.0) + 2, 1e-12);
  EXPECT_EQ(r.path.front(), (core::Cell{0, 0}));
  EXPECT_EQ(r.path.back(), (core::Cell{2, 4}));
  EXPECT_EQ(GridAStar(g, {0, 0}, {2, 4}, Connectivity::kFour).length, 6);
}

TEST(GridAStar, NoCornerCutting) {
  // The only move from (1,0) to (0,1) is the diagonal between two blocked
  // cells.
  const auto g = Parse({"@.", ".@"});
  EXPECT_FALSE(GridAStar(g, {1, 0}, {0, 1}).found);
  const auto h = Parse({"..", ".@"});
  const auto r = GridAStar(h, {1, 0}, {0, 1});
  ASSERT_TRUE(r.found);
  EXPECT_DOUBLE_EQ(r.length, 2.0);  // around the corner, not across it
}

TEST(GridAStar, StartEqualsGoalAndBlockedEnds) {
  const auto g = Parse({"..@"});
  EXPECT_TRUE(GridAStar(g, {0, 1}, {0, 1}).found);
  EXPECT_EQ(GridAStar(g, {0, 1}, {0, 1}).length, 0);
  EXPECT_FALSE(GridAStar(g, {0, 0}, {0, 2}).found);
  EXPECT_FALSE(GridAStar(g, {0, 0}, {5, 5}).found);
}

}  // namespace
}  // namespace volohm::planning
