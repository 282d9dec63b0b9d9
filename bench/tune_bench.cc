// Ceres fit times of `volohm tune`: 1,000 decay fits of synthetic traces, the
// whole analysis of a real FrozenLake sweep of 1,000 traces, and one surface.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/rng.h"
#include "experiments/tune/decay_fit.h"
#include "experiments/tune/response_surface.h"
#include "experiments/tune/tune_analysis.h"
#include "experiments/tune/tune_target.h"

namespace volohm {
namespace {

// 1,000 traces of 100 episodes, H(t) = 0.3 + 1.5 exp(-0.08 t) + noise.
void BM_DecayFit1000SyntheticTraces(benchmark::State& state) {
  core::Rng rng(1);
  std::vector<std::vector<double>> ys(1000);
  std::vector<double> t(100);
  for (int i = 0; i < 100; ++i) t[i] = i;
  for (auto& y : ys) {
    for (int i = 0; i < 100; ++i) {
      y.push_back(0.3 + 1.5 * std::exp(-0.08 * i) + 0.1 * rng.Normal());
    }
  }
  int64_t fits = 0;
  for (auto _ : state) {
    for (const auto& y : ys) {
      benchmark::DoNotOptimize(tune::FitDecay(t, y, {}, "bench"));
      ++fits;
    }
  }
  state.SetItemsProcessed(fits);
}
BENCHMARK(BM_DecayFit1000SyntheticTraces)->Unit(benchmark::kMillisecond);

// AnalyzeTune on a FrozenLake sweep of 7 rates x 143 trials (1,001 traces:
// an entropy and a return fit each, and the surface), one thread.
void BM_AnalyzeTune1000Traces(benchmark::State& state) {
  const tune::TuneData data = tune::RunRateSweep(
      tune::FrozenLakeTarget(replicate::ReplicateOptions(), "volitional"),
      tune::LogSpacedRates(0.005, 0.5, 7), 20250831, 143, tune::Traces::kKeep);
  int64_t traces = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tune::AnalyzeTune(data, {}));
    traces += static_cast<int64_t>(data.traces.size());
  }
  state.SetItemsProcessed(traces);
}
BENCHMARK(BM_AnalyzeTune1000Traces)->Unit(benchmark::kMillisecond);

// One inverse-linear surface over 8 rates x 30 runs.
void BM_ResponseSurfaceFit(benchmark::State& state) {
  core::Rng rng(2);
  std::vector<tune::SurfacePoint> points;
  for (int i = 0; i < 8; ++i) {
    const double x = 0.01 * std::pow(100.0, i / 7.0);
    for (int k = 0; k < 30; ++k) {
      points.push_back({x, 0.5 / x + 200 * x + 10 + 8 * rng.Normal(), false});
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(tune::FitResponseSurface(points, {}, "bench"));
  }
}
BENCHMARK(BM_ResponseSurfaceFit)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace volohm
