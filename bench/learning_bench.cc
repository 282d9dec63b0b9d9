// Environment steps with Q updates, and whole replicate trials.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "core/frozen_lake_map.h"
#include "experiments/replicate/replicate_experiment.h"
#include "learning/agent_factory.h"
#include "learning/episode.h"
#include "learning/frozen_lake.h"
#include "learning/vec_frozen_lake.h"

namespace volohm {
namespace {

// volohm's own path: FrozenLake::Step + epsilon-greedy Agent::Act +
// QLearner::Update through learning::RunEpisode, on the 4x4 deterministic map
// with a fixed epsilon of 0.1.
void BM_FrozenLakeStepWithQUpdate(benchmark::State& state) {
  learning::FrozenLakeOptions env_options;
  env_options.slippery = state.range(0) != 0;
  learning::FrozenLake env(core::NamedFrozenLakeMap("4x4"), env_options);
  learning::AgentConfig config;
  learning::Agent agent =
      learning::MakeAgent("fixed", env.NumStates(), env.NumActions(), config);
  core::Rng rng(7);
  int64_t steps = 0;
  for (auto _ : state) {
    const auto outcome = learning::RunEpisode(env, agent, rng);
    steps += outcome.steps;
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FrozenLakeStepWithQUpdate)->Arg(0)->Arg(1)->ArgName("slippery");

// The reference: the same dynamics and update hand-inlined over flat arrays, no
// abstractions. Its rate divided by the one above is the cost of volohm's
// structure.
void BM_ReferenceStepWithQUpdate(benchmark::State& state) {
  const core::TileMap map = core::NamedFrozenLakeMap("4x4");
  learning::FrozenLake env(map, {});
  int next[16][4];
  double reward[16][4];
  bool done[16][4];
  for (int s = 0; s < 16; ++s) {
    for (int a = 0; a < 4; ++a) {
      const auto* t = env.TransitionsBegin(s, a);
      next[s][a] = t->next_state;
      reward[s][a] = t->reward;
      done[s][a] = t->terminated;
    }
  }
  double q[16][4] = {};
  core::Rng rng(7);
  const double alpha = 0.5, gamma = 0.99, epsilon = 0.1;
  int64_t steps = 0;
  for (auto _ : state) {
    int s = 0;
    for (int t = 0; t < 100; ++t) {
      int a;
      if (rng.Uniform01() < epsilon) {
        a = static_cast<int>(rng.UniformInt(4));
      } else {
        a = 0;
        int ties = 1;
        for (int b = 1; b < 4; ++b) {
          if (q[s][b] > q[s][a]) {
            a = b;
            ties = 1;
          } else if (q[s][b] == q[s][a]) {
            ++ties;
          }
        }
        if (ties > 1) {
          int pick = static_cast<int>(rng.UniformInt(ties));
          for (int b = a;; ++b) {
            if (q[s][b] == q[s][a] && pick-- == 0) {
              a = b;
              break;
            }
          }
        }
      }
      const int s2 = next[s][a];
      double best = q[s2][0];
      for (int b = 1; b < 4; ++b) best = q[s2][b] > best ? q[s2][b] : best;
      const double target = reward[s][a] + (done[s][a] ? 0.0 : gamma * best);
      q[s][a] += alpha * (target - q[s][a]);
      ++steps;
      const bool terminated = done[s][a];
      s = s2;
      if (terminated) break;
    }
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(steps);
  state.counters["steps_per_second"] = benchmark::Counter(
      static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceStepWithQUpdate);

// Whole replicate runs of the default experiment (three agents), one thread, no
// traces: trials per second as `items`.
void BM_ReplicateTrials(benchmark::State& state) {
  replicate::ReplicateOptions options;
  options.trials = static_cast<int>(state.range(0));
  options.keep_traces = false;
  int64_t trials = 0;
  for (auto _ : state) {
    const auto result = replicate::RunReplicate(options);
    trials += static_cast<int64_t>(result.trials.size());
    benchmark::DoNotOptimize(result.trials.data());
  }
  state.SetItemsProcessed(trials);
}
BENCHMARK(BM_ReplicateTrials)->Arg(50)->Unit(benchmark::kMillisecond);

// n slippery 4x4 lakes stepped together (learning::VecFrozenLake, what the
// Python module's VecFrozenLake calls), seeded random actions drawn
// beforehand: steps of all lakes per second.
void BM_VecFrozenLakeStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  learning::FrozenLakeOptions options;
  options.slippery = true;
  learning::VecFrozenLake lakes(n, core::NamedFrozenLakeMap("4x4"), options);
  std::vector<uint64_t> seeds(n);
  for (int i = 0; i < n; ++i) seeds[i] = i;
  lakes.Seed(seeds);
  core::Rng rng(3);
  constexpr int kRows = 1024;
  std::vector<int64_t> actions(static_cast<size_t>(n) * kRows);
  for (int64_t& a : actions) a = rng.UniformInt(4);
  std::vector<int64_t> obs(n);
  std::vector<double> rewards(n);
  std::unique_ptr<bool[]> terminated(new bool[n]), truncated(new bool[n]);
  lakes.Reset(obs.data());
  int64_t steps = 0, row = 0;
  for (auto _ : state) {
    lakes.Step(&actions[static_cast<size_t>(row) * n], obs.data(),
               rewards.data(), terminated.get(), truncated.get());
    row = (row + 1) % kRows;
    steps += n;
  }
  benchmark::DoNotOptimize(obs.data());
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_VecFrozenLakeStep)->Arg(256)->ArgName("lakes");

}  // namespace
}  // namespace volohm
