// Grid A* query time on the Moving AI benchmarks.
#include <benchmark/benchmark.h>

#include <string>

#include "bench/movingai_maps.h"
#include "mapping/movingai.h"
#include "planning/grid_astar.h"

namespace volohm {
namespace {

using bench::kMovingAiMaps;

// Cycles through every 10th problem of a map's scenario file; items are
// queries.
void BM_GridAStarMovingAi(benchmark::State& state) {
  const std::string data = std::string(VOLOHM_SHARED_DATA) + "/movingai/";
  const auto* entry = kMovingAiMaps[state.range(0)];
  const auto blocked = mapping::LoadMovingAiMap(data + entry[0]).Blocked();
  const auto problems = mapping::LoadMovingAiScenario(data + entry[1]);
  state.SetLabel(entry[0]);
  size_t i = 0;
  long expansions = 0;
  for (auto _ : state) {
    const auto& p = problems[i];
    i = (i + 10) % problems.size();
    const auto r = planning::GridAStar(blocked, {p.start_y, p.start_x},
                                       {p.goal_y, p.goal_x});
    expansions += r.expansions;
    benchmark::DoNotOptimize(r.length);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["expansions_per_query"] =
      static_cast<double>(expansions) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_GridAStarMovingAi)
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
