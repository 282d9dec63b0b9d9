// The simulated robot's costs: one scan into the belief (sensing, mapping,
// change detection and the abstraction's update), and one subgoal motion.
#include <benchmark/benchmark.h>

#include <string>

#include "navigation/builtin_scenarios.h"
#include "navigation/nav_world.h"

namespace volohm {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;

// Items are scans, from the warehouse start after the map is known.
void BM_NavWorldScanWarehouse(benchmark::State& state) {
  navigation::NavWorld world(navigation::BuiltinScenario("warehouse", kData),
                             1);
  for (int i = 0; i < 5; ++i) world.Scan();
  for (auto _ : state) benchmark::DoNotOptimize(world.Scan());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NavWorldScanWarehouse)->Unit(benchmark::kMicrosecond);

// Items are one-cell motions along the bottom aisle and back, each checked on
// the belief, executed against the truth and followed by a scan.
void BM_NavWorldSubgoalMotionWarehouse(benchmark::State& state) {
  navigation::NavWorld world(navigation::BuiltinScenario("warehouse", kData),
                             1);
  world.Scan();
  int col = 10, step = 1;
  for (auto _ : state) {
    if (col + step < 1 || col + step > 20) step = -step;
    col += step;
    benchmark::DoNotOptimize(world.MoveTo(world.Centre({12, col})));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NavWorldSubgoalMotionWarehouse)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
