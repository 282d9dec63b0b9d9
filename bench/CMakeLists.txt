find_package(benchmark REQUIRED)
add_executable(volohm_bench
  bench_main.cc
  learning_bench.cc
  metrics_bench.cc)
target_link_libraries(volohm_bench PRIVATE volohm_learning volohm_core benchmark::benchmark)
