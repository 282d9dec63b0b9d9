// Sample entropy: the exact-match fast path against the O(N^2) pair count, on
// action-like data.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/info_metrics.h"
#include "core/rng.h"

namespace volohm {
namespace {

std::vector<double> Actions(int n) {
  core::Rng rng(3);
  std::vector<double> x(n);
  for (double& v : x) v = rng.UniformInt(4);
  return x;
}

// Integer data with a tolerance below 1: the sorted exact-match count.
void BM_SampleEntropyActions(benchmark::State& state) {
  const auto x = Actions(static_cast<int>(state.range(0)));
  core::SampleEntropyOptions options;
  for (auto _ : state)
    benchmark::DoNotOptimize(core::SampleEntropy(x, options));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_SampleEntropyActions)->Arg(100)->Arg(1000)->Arg(10000);

// The same data shifted by 0.5 is no longer integer: the O(N^2) count, same
// answer.
void BM_SampleEntropyPairCount(benchmark::State& state) {
  auto x = Actions(static_cast<int>(state.range(0)));
  for (double& v : x) v += 0.5;
  core::SampleEntropyOptions options;
  for (auto _ : state)
    benchmark::DoNotOptimize(core::SampleEntropy(x, options));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_SampleEntropyPairCount)->Arg(100)->Arg(1000)->Arg(10000);

}  // namespace
}  // namespace volohm
