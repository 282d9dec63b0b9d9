// The grid planners behind the Planner interface: D* Lite's repairs follow
// the borrowed grid as it changes between calls.
#include "planning/grid_planner.h"

#include <gtest/gtest.h>

namespace volohm::planning {
namespace {

mapping::CellFrame FrameOf(const core::Grid<uint8_t>& grid) {
  mapping::CellFrame frame;
  frame.rows = grid.rows();
  frame.cols = grid.cols();
  frame.cell_size = 0.5;
  return frame;
}

TEST(DStarLitePlanner, FollowsTheBorrowedGridBetweenCalls) {
  core::Grid<uint8_t> grid(6, 10, 0);
  const mapping::CellFrame frame = FrameOf(grid);
  GridPlanner astar(grid, frame);
  DStarLitePlanner dstar(grid, frame);
  const PlanRequest request{{0.25, 1.25}, {4.75, 1.25}};  // row 2, cols 0-9
  EXPECT_DOUBLE_EQ(dstar.Plan(request).length, 4.5);
  for (int row = 0; row < 5; ++row) grid.at({row, 5}) = 1;  // a wall, gap row 5
  const PlanResult walled = dstar.Plan(request);
  ASSERT_TRUE(walled.solved());
  EXPECT_NEAR(walled.length, astar.Plan(request).length, 1e-9);
  EXPECT_GT(walled.length, 5.5);
  grid.at({5, 5}) = 1;  // cut off
  EXPECT_EQ(dstar.Plan(request).status, PlanStatus::kNoSolution);
  grid.at({2, 5}) = 0;
  EXPECT_DOUBLE_EQ(dstar.Plan(request).length, 4.5);
}

TEST(DStarLitePlanner, ANewGoalOrAMovedStartCostsWhatAStarDoes) {
  core::Grid<uint8_t> grid(8, 8, 0);
  for (int col = 1; col < 8; ++col) grid.at({4, col}) = 1;
  const mapping::CellFrame frame = FrameOf(grid);
  GridPlanner astar(grid, frame);
  DStarLitePlanner dstar(grid, frame);
  for (const PlanRequest& request :
       {PlanRequest{{3.75, 3.75}, {3.75, 0.25}},
        PlanRequest{{1.25, 3.25}, {3.75, 0.25}},     // the start moved
        PlanRequest{{1.25, 3.25}, {0.25, 0.25}}}) {  // and the goal
    const PlanResult a = astar.Plan(request), d = dstar.Plan(request);
    ASSERT_TRUE(d.solved());
    EXPECT_NEAR(d.length, a.length, 1e-9);
    EXPECT_EQ(d.path.front(), a.path.front());
    EXPECT_EQ(d.path.back(), a.path.back());
  }
}

TEST(DStarLitePlanner, RefusesAGridThatIsNotItsFrames) {
  core::Grid<uint8_t> grid(3, 4, 0);
  mapping::CellFrame frame = FrameOf(grid);
  frame.cols = 5;
  try {
    DStarLitePlanner planner(grid, frame);
    FAIL() << "no throw";
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(),
                 "grid planner: the grid is 3x4 cells but its frame is 3x5");
  }
}

}  // namespace
}  // namespace volohm::planning
