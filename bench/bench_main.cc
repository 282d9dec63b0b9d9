// volohm_bench: every speed figure of the project, measured with Google
// Benchmark.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
