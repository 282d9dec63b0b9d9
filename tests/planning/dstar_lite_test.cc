// D* Lite against grid A* (planning/grid_astar.h): the same cost after every
// change, on small grids made to test one case each and on every shared
// Moving AI map with random blocks and unblocks while the robot moves.
#include "planning/dstar_lite.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/rng.h"
#include "mapping/movingai.h"
#include "planning/grid_astar.h"

namespace volohm::planning {
namespace {

// The cost of a path's moves, octile or 4-connected.
double CostOf(const std::vector<core::Cell>& path) {
  double cost = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const bool diagonal =
        path[i].row != path[i - 1].row && path[i].col != path[i - 1].col;
    cost += diagonal ? std::sqrt(2.0) : 1.0;
  }
  return cost;
}

// D* Lite from `start` agrees with A* on `grid` (which D* Lite should hold
// too): found or not, the cost, and its path is one of that cost, free and
// without corner cutting.
void ExpectSameAsAStar(DStarLite& dstar, core::Cell start,
                       Connectivity connectivity, const std::string& where) {
  const GridPathResult a =
      GridAStar(dstar.blocked(), start, dstar.goal(), connectivity);
  const GridPathResult d = dstar.PlanFrom(start);
  ASSERT_EQ(d.found, a.found) << where;
  if (!a.found) return;
  EXPECT_NEAR(d.length, a.length, 1e-9) << where;
  ASSERT_FALSE(d.path.empty()) << where;
  EXPECT_EQ(d.path.front(), start) << where;
  EXPECT_EQ(d.path.back(), dstar.goal()) << where;
  EXPECT_NEAR(CostOf(d.path), a.length, 1e-9) << where;
  for (size_t i = 1; i < d.path.size(); ++i) {
    const core::Cell p = d.path[i - 1], q = d.path[i];
    ASSERT_EQ(dstar.blocked().at(q), 0) << where << ": step " << i;
    ASSERT_LE(std::abs(p.row - q.row) + std::abs(p.col - q.col),
              connectivity == Connectivity::kEight ? 2 : 1)
        << where;
    if (p.row != q.row && p.col != q.col) {
      ASSERT_EQ(dstar.blocked().at({p.row, q.col}), 0) << where;
      ASSERT_EQ(dstar.blocked().at({q.row, p.col}), 0) << where;
    }
  }
}

core::Grid<uint8_t> Open(int rows, int cols) { return {rows, cols, 0}; }

TEST(DStarLite, OpenGridCostsWhatAStarDoes) {
  DStarLite dstar(Open(8, 11), {6, 9});
  ExpectSameAsAStar(dstar, {1, 1}, Connectivity::kEight, "open");
  EXPECT_NEAR(dstar.PlanFrom({1, 1}).length, 5 * std::sqrt(2.0) + 3, 1e-12);
}

TEST(DStarLite, ABlockOnThePathIsRoutedAroundAndItsRemovalUndone) {
  DStarLite dstar(Open(5, 9), {2, 8});
  const GridPathResult before = dstar.PlanFrom({2, 0});
  ASSERT_TRUE(before.found);
  EXPECT_DOUBLE_EQ(before.length, 8);
  // A wall across the middle but for its top cell.
  for (int row = 1; row < 5; ++row) dstar.SetBlocked({row, 4}, true);
  ExpectSameAsAStar(dstar, {2, 0}, Connectivity::kEight, "walled");
  EXPECT_GT(dstar.PlanFrom({2, 0}).length, 8.5);
  for (int row = 1; row < 5; ++row) dstar.SetBlocked({row, 4}, false);
  EXPECT_DOUBLE_EQ(dstar.PlanFrom({2, 0}).length, 8);
}

TEST(DStarLite, ACutOffGoalIsNotFoundUntilAGapOpens) {
  DStarLite dstar(Open(4, 6), {0, 5});
  for (int row = 0; row < 4; ++row) dstar.SetBlocked({row, 3}, true);
  EXPECT_FALSE(dstar.PlanFrom({3, 0}).found);
  dstar.SetBlocked({3, 3}, false);
  ExpectSameAsAStar(dstar, {3, 0}, Connectivity::kEight, "gap");
}

TEST(DStarLite, NoCornerCuttingPastAChangedCell) {
  // A diagonal move from (1,1) to (0,2) runs past (0,1) and (1,2).
  DStarLite dstar(Open(2, 3), {0, 2});
  EXPECT_NEAR(dstar.PlanFrom({1, 1}).length, std::sqrt(2.0), 1e-12);
  dstar.SetBlocked({0, 1}, true);
  EXPECT_DOUBLE_EQ(dstar.PlanFrom({1, 1}).length, 2);
  ExpectSameAsAStar(dstar, {1, 1}, Connectivity::kEight, "corner");
}

TEST(DStarLite, BlockedOrOffGridEndsFindNothing) {
  DStarLite dstar(Open(3, 3), {2, 2});
  EXPECT_FALSE(dstar.PlanFrom({-1, 0}).found);
  dstar.SetBlocked({0, 0}, true);
  EXPECT_FALSE(dstar.PlanFrom({0, 0}).found);
  dstar.SetBlocked({2, 2}, true);
  EXPECT_FALSE(dstar.PlanFrom({1, 0}).found);
  dstar.SetBlocked({2, 2}, false);
  EXPECT_TRUE(dstar.PlanFrom({1, 0}).found);
  DStarLite off(Open(3, 3), {5, 5});
  EXPECT_FALSE(off.PlanFrom({0, 0}).found);
}

TEST(DStarLite, ACellOffTheGridIsRefusedByName) {
  DStarLite dstar(Open(3, 4), {0, 0});
  try {
    dstar.SetBlocked({3, 0}, true);
    FAIL() << "no throw";
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "D* Lite: cell [3, 0] is off the 3x4 grid");
  }
}

TEST(DStarLite, FourConnectedCostsWhatAStarDoes) {
  core::Grid<uint8_t> grid = Open(6, 6);
  for (int col = 0; col < 5; ++col) grid.at({3, col}) = 1;
  DStarLite dstar(grid, {5, 0}, Connectivity::kFour);
  ExpectSameAsAStar(dstar, {0, 0}, Connectivity::kFour, "4-connected");
  EXPECT_DOUBLE_EQ(dstar.PlanFrom({0, 0}).length, 15);
  dstar.SetBlocked({3, 5}, true);
  EXPECT_FALSE(dstar.PlanFrom({0, 0}).found);
}

TEST(DStarLite, ARepairBesideTheRobotCostsLessThanTheFirstSearch) {
  // A wall down the middle with a gap at the bottom: the first search fills
  // most of the grid, a block beside the robot changes a few values.
  core::Grid<uint8_t> grid = Open(60, 60);
  for (int row = 0; row < 59; ++row) grid.at({row, 30}) = 1;
  DStarLite dstar(grid, {0, 59});
  const GridPathResult first = dstar.PlanFrom({0, 0});
  ASSERT_TRUE(first.found);
  dstar.SetBlocked(first.path[3], true);
  const long repair = dstar.PlanFrom(first.path[1]).expansions;
  EXPECT_LT(repair * 10, first.expansions)
      << first.expansions << " then " << repair;
  ExpectSameAsAStar(dstar, first.path[1], Connectivity::kEight, "repair");
}

// Small random grids, where ties between paths of equal cost are everywhere
// (floating-point keys failed here on a 7x7 grid: a stale value on the path
// gave a route shorter than the truth).
TEST(DStarLite, MatchesAStarOnThousandsOfSmallRandomGrids) {
  for (uint64_t seed = 1; seed <= 20000; ++seed) {
    core::Rng rng(seed);
    core::Grid<uint8_t> grid = Open(7 + seed % 5, 9 - seed % 3);
    for (int i = 0; i < grid.size(); ++i) grid[i] = rng.Bernoulli(0.25);
    const auto random_cell = [&] {
      return core::Cell{static_cast<int>(rng.UniformInt(grid.rows())),
                        static_cast<int>(rng.UniformInt(grid.cols()))};
    };
    const core::Cell goal = random_cell();
    core::Cell start = random_cell();
    grid.at(goal) = grid.at(start) = 0;
    const Connectivity connectivity =
        seed % 4 == 0 ? Connectivity::kFour : Connectivity::kEight;
    DStarLite dstar(grid, goal, connectivity);
    for (int round = 0; round < 6; ++round) {
      ExpectSameAsAStar(
          dstar, start, connectivity,
          "seed " + std::to_string(seed) + " round " + std::to_string(round));
      if (HasFatalFailure() || HasNonfatalFailure()) return;
      const GridPathResult path = dstar.PlanFrom(start);
      if (path.found && path.path.size() > 4) {
        start = path.path[1 + rng.UniformInt(3)];
      }
      const core::Cell cell = random_cell();
      if (cell != start && cell != goal) {
        dstar.SetBlocked(cell, rng.Bernoulli(0.5));
      }
    }
  }
}

struct MapCase {
  const char* map;
  const char* scen;
};
void PrintTo(const MapCase& m, std::ostream* os) { *os << m.map; }

class DStarLiteMovingAi : public ::testing::TestWithParam<MapCase> {};

// Three of the map's longest problems; on each, twelve rounds of: D* Lite
// must cost what A* does; the robot moves a few cells along its path; one to
// three cells change (a block on the path, one near it, a wall of the map
// near it lifted, or an earlier block lifted).
TEST_P(DStarLiteMovingAi, MatchesAStarAfterRandomBlocksAndUnblocks) {
  const std::string data = std::string(VOLOHM_SHARED_DATA) + "/movingai/";
  const auto blocked =
      mapping::LoadMovingAiMap(data + GetParam().map).Blocked();
  const auto problems = mapping::LoadMovingAiScenario(data + GetParam().scen);
  ASSERT_GE(problems.size(), 3u);
  core::Rng rng(20261217);
  int compared = 0;
  for (size_t n = 0; n < 3; ++n) {
    const auto& p = problems[problems.size() - 1 - n * 7];
    core::Cell start{p.start_y, p.start_x};
    DStarLite dstar(blocked, {p.goal_y, p.goal_x});
    std::vector<core::Cell> placed;
    for (int round = 0; round < 12; ++round) {
      const std::string where = std::string(GetParam().scen) + ":" +
                                std::to_string(p.line) + " round " +
                                std::to_string(round);
      ExpectSameAsAStar(dstar, start, Connectivity::kEight, where);
      ++compared;
      const GridPathResult path = dstar.PlanFrom(start);
      if (path.found && path.path.size() > 4) {
        start = path.path[1 + rng.UniformInt(3)];
      }
      if (!path.found) continue;  // cut off: the next change may reopen
      const auto near_path = [&] {
        const core::Cell on = path.path[rng.UniformInt(path.path.size())];
        return core::Cell{on.row + static_cast<int>(rng.UniformInt(17)) - 8,
                          on.col + static_cast<int>(rng.UniformInt(17)) - 8};
      };
      const int changes = 1 + rng.UniformInt(3);
      for (int c = 0; c < changes; ++c) {
        core::Cell cell;
        bool block = true;
        switch (rng.UniformInt(4)) {
          case 0:  // on the path ahead
            cell = path.path[rng.UniformInt(path.path.size())];
            break;
          case 1:  // near it
            cell = near_path();
            break;
          case 2:  // a wall of the map near the path lifted, or nothing
            cell = near_path();
            block = false;
            break;
          default:  // an earlier block lifted
            if (placed.empty()) continue;
            cell = placed[rng.UniformInt(placed.size())];
            block = false;
        }
        if (!blocked.Contains(cell) || cell == start || cell == dstar.goal()) {
          continue;
        }
        dstar.SetBlocked(cell, block);
        if (block) placed.push_back(cell);
      }
    }
  }
  EXPECT_EQ(compared, 36);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, DStarLiteMovingAi,
    ::testing::Values(
        MapCase{"dao/arena.map", "dao/arena.map.scen"},
        MapCase{"mapf/random-32-32-20.map",
                "mapf/random-32-32-20-random-1.scen"},
        MapCase{"maze/maze512-1-0.map", "maze/maze512-1-0.map.scen"},
        MapCase{"random/random512-10-0.map", "random/random512-10-0.map.scen"},
        MapCase{"room/8room_000.map", "room/8room_000.map.scen"},
        MapCase{"street/Berlin_0_512.map", "street/Berlin_0_512.map.scen"}));

}  // namespace
}  // namespace volohm::planning
