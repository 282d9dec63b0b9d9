find_package(benchmark REQUIRED)
add_executable(volohm_bench
  bench_main.cc
  learning_bench.cc
  mapping_bench.cc
  metrics_bench.cc)
find_package(octomap REQUIRED)
# octomap is linked here only for the raw-OctoMap reference of mapping_bench.cc.
target_link_libraries(volohm_bench PRIVATE volohm_learning volohm_mapping volohm_core octomap
                      octomath benchmark::benchmark)
