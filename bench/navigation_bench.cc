// The simulated robot's costs: one scan into the belief (sensing, mapping,
// change detection and the abstraction's update), one subgoal motion, and a
// learner's decisions on the ground and in flight.
#include <benchmark/benchmark.h>

#include <string>

#include "learning/agent_factory.h"
#include "learning/episode.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/flight_scenario.h"
#include "navigation/flight_world.h"
#include "navigation/nav_world.h"
#include "navigation/run_navigation.h"
#include "navigation/subgoal_flight_env.h"
#include "navigation/subgoal_nav_env.h"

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

// Items are a learner's decisions (subgoals), each a motion and a scan or a
// refusal, and its Q update: the volitional learner of `navigate` through
// its first episodes from an empty belief, in the 2D warehouse (flight:0) or
// in drone-forest (flight:1); an iteration is one episode.
template <class World, class Env>
void RunLearnerEpisodes(benchmark::State& state, World& world) {
  Env env(world);
  learning::Agent agent =
      learning::MakeAgent("volitional", env.NumStates(), env.NumActions(),
                          navigation::NavOptions::DefaultNavAgentConfig());
  core::Rng rng(1);
  long decisions = 0;
  for (auto _ : state) {
    decisions += learning::RunEpisode(env, agent, rng).steps;
  }
  state.SetItemsProcessed(decisions);
}

void BM_LearnerDecisions(benchmark::State& state) {
  if (state.range(0) == 0) {
    navigation::NavWorld world(navigation::BuiltinScenario("warehouse", kData),
                               1);
    RunLearnerEpisodes<navigation::NavWorld, navigation::SubgoalNavEnv>(state,
                                                                        world);
  } else {
    navigation::FlightWorld world(
        navigation::ResolveFlightScenario("builtin:drone-forest", kData), 1);
    RunLearnerEpisodes<navigation::FlightWorld, navigation::SubgoalFlightEnv>(
        state, world);
  }
}
BENCHMARK(BM_LearnerDecisions)
    ->ArgName("flight")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(100);

}  // namespace
}  // namespace volohm
