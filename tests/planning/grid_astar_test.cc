#include "planning/grid_astar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mapping/movingai.h"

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

// Every problem of the smaller benchmarks, and a spread of the 512x512 ones,
// must come out at the optimal length the scenario file gives.
struct Benchmark {
  const char* map;
  const char* scen;
  int stride;
};

void PrintTo(const Benchmark& b, std::ostream* os) { *os << b.map; }

class MovingAiOptima : public ::testing::TestWithParam<Benchmark> {};

TEST_P(MovingAiOptima, MatchTheScenarioFile) {
  const std::string data = std::string(VOLOHM_SHARED_DATA) + "/movingai/";
  const auto map = mapping::LoadMovingAiMap(data + GetParam().map);
  const auto blocked = map.Blocked();
  const auto problems = mapping::LoadMovingAiScenario(data + GetParam().scen);
  int checked = 0;
  for (size_t i = 0; i < problems.size(); i += GetParam().stride) {
    const auto& p = problems[i];
    const auto r =
        GridAStar(blocked, {p.start_y, p.start_x}, {p.goal_y, p.goal_x});
    ASSERT_TRUE(r.found) << GetParam().scen << ":" << p.line;
    EXPECT_NEAR(r.length, p.optimal_length, 1e-6)
        << GetParam().scen << ":" << p.line;
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, MovingAiOptima,
    ::testing::Values(
        Benchmark{"dao/arena.map", "dao/arena.map.scen", 1},
        Benchmark{"mapf/random-32-32-20.map",
                  "mapf/random-32-32-20-random-1.scen", 1},
        Benchmark{"maze/maze512-1-0.map", "maze/maze512-1-0.map.scen", 240},
        Benchmark{"random/random512-10-0.map", "random/random512-10-0.map.scen",
                  35},
        Benchmark{"room/8room_000.map", "room/8room_000.map.scen", 42},
        Benchmark{"street/Berlin_0_512.map", "street/Berlin_0_512.map.scen",
                  37}));

}  // namespace
}  // namespace volohm::planning
