// Grid A* against the optimal lengths of the Moving AI scenario files in
// ../shared/data/movingai. The fast suite checks every problem of the small
// maps and a spread of the 512x512 ones; built with VOLOHM_EVERY_PROBLEM (the
// `slow` ctest label), it checks all 18,449 problems.
#include <gtest/gtest.h>

#include <string>

#include "mapping/movingai.h"
#include "planning/grid_astar.h"

namespace volohm::planning {
namespace {

#ifdef VOLOHM_EVERY_PROBLEM
constexpr bool kEveryProblem = true;
#else
constexpr bool kEveryProblem = false;
#endif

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
  size_t checked = 0;
  const size_t stride = kEveryProblem ? 1 : GetParam().stride;
  for (size_t i = 0; i < problems.size(); i += stride) {
    const auto& p = problems[i];
    const auto r =
        GridAStar(blocked, {p.start_y, p.start_x}, {p.goal_y, p.goal_x});
    ASSERT_TRUE(r.found) << GetParam().scen << ":" << p.line;
    // The files print 8 decimals, and their generator's diagonal cost falls
    // short of sqrt(2) by about 6e-10 (a path of 17 diagonals and 4 straight
    // moves is printed 28.04163055; exactly, it is 28.0416305603): one unit of
    // the 8th decimal, plus 1e-9 per diagonal.
    int diagonals = 0;
    for (size_t k = 1; k < r.path.size(); ++k) {
      diagonals += r.path[k].row != r.path[k - 1].row &&
                   r.path[k].col != r.path[k - 1].col;
    }
    EXPECT_NEAR(r.length, p.optimal_length, 1e-8 + 1e-9 * diagonals)
        << GetParam().scen << ":" << p.line;
    ++checked;
  }
  EXPECT_GT(checked, kEveryProblem ? problems.size() - 1 : 40);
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
