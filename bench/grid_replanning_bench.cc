// D* Lite's repair against A* from scratch, after one cell of the current
// path is blocked: near the robot (10% of the way), halfway, or near the goal
// (90%). The robot stands at the problem's start. Items are replans; the
// untimed part of each iteration lifts the block again (and D* Lite repairs
// back), so every timed replan sees the same change.
#include <benchmark/benchmark.h>

#include <memory>
#include <string>
#include <vector>

#include "bench/movingai_maps.h"
#include "mapping/movingai.h"
#include "planning/dstar_lite.h"
#include "planning/grid_astar.h"

namespace volohm {
namespace {

using bench::kMovingAiMaps;
constexpr double kAlong[] = {0.1, 0.5, 0.9};
const char* const kAlongNames[] = {"near", "mid", "far"};
constexpr int kProblems = 8;  // the longest of each map's file

struct Problem {
  core::Cell start, goal, block;
};

// The map and its problems, each with the cell its change blocks.
struct ReplanCase {
  core::Grid<uint8_t> blocked;
  std::vector<Problem> problems;
};

ReplanCase LoadCase(int map, int along) {
  const std::string data = std::string(VOLOHM_SHARED_DATA) + "/movingai/";
  ReplanCase c;
  c.blocked = mapping::LoadMovingAiMap(data + kMovingAiMaps[map][0]).Blocked();
  const auto scen = mapping::LoadMovingAiScenario(data + kMovingAiMaps[map][1]);
  for (size_t i = scen.size(); i-- > 0 && c.problems.size() < kProblems;) {
    const core::Cell start{scen[i].start_y, scen[i].start_x};
    const core::Cell goal{scen[i].goal_y, scen[i].goal_x};
    const auto path = planning::GridAStar(c.blocked, start, goal).path;
    if (path.size() < 20) continue;
    const size_t at = static_cast<size_t>(kAlong[along] * (path.size() - 1));
    c.problems.push_back({start, goal, path[at]});
  }
  return c;
}

void Label(benchmark::State& state) {
  state.SetLabel(std::string(kMovingAiMaps[state.range(0)][0]) + ", " +
                 kAlongNames[state.range(1)]);
}

void BM_AStarReplanMovingAi(benchmark::State& state) {
  ReplanCase c = LoadCase(state.range(0), state.range(1));
  Label(state);
  size_t i = 0;
  long expansions = 0;
  for (auto _ : state) {
    const Problem& p = c.problems[i++ % c.problems.size()];
    c.blocked.at(p.block) = 1;
    const auto r = planning::GridAStar(c.blocked, p.start, p.goal);
    benchmark::DoNotOptimize(r.length);
    expansions += r.expansions;
    state.PauseTiming();
    c.blocked.at(p.block) = 0;
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["expansions"] =
      static_cast<double>(expansions) / static_cast<double>(state.iterations());
}

void BM_DStarLiteReplanMovingAi(benchmark::State& state) {
  const ReplanCase c = LoadCase(state.range(0), state.range(1));
  Label(state);
  std::vector<std::unique_ptr<planning::DStarLite>> searches;
  for (const Problem& p : c.problems) {
    searches.push_back(
        std::make_unique<planning::DStarLite>(c.blocked, p.goal));
    searches.back()->PlanFrom(p.start);
  }
  size_t i = 0;
  long expansions = 0;
  for (auto _ : state) {
    const Problem& p = c.problems[i % c.problems.size()];
    planning::DStarLite& search = *searches[i++ % c.problems.size()];
    search.SetBlocked(p.block, true);
    const auto r = search.PlanFrom(p.start);
    benchmark::DoNotOptimize(r.length);
    expansions += r.expansions;
    state.PauseTiming();
    search.SetBlocked(p.block, false);
    search.PlanFrom(p.start);
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["expansions"] =
      static_cast<double>(expansions) / static_cast<double>(state.iterations());
}

BENCHMARK(BM_AStarReplanMovingAi)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DStarLiteReplanMovingAi)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
