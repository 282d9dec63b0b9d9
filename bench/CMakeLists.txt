find_package(benchmark REQUIRED)
add_executable(volohm_bench
  bench_main.cc
  learning_bench.cc
  mapping_bench.cc
  metrics_bench.cc
  navigation_bench.cc
  grid_replanning_bench.cc
  planning_bench.cc
  replanning_bench.cc
  tune_bench.cc)
find_package(octomap REQUIRED)
# octomap is linked here only for the raw-OctoMap reference of mapping_bench.cc.
target_link_libraries(volohm_bench PRIVATE volohm_tune volohm_compare volohm_replicate volohm_navigation volohm_learning volohm_planning volohm_mapping volohm_core octomap
                      octomath benchmark::benchmark)
get_filename_component(VOLOHM_SHARED_DATA "${VOLOHM_ROOT}/../shared/data" ABSOLUTE)
target_compile_definitions(volohm_bench PRIVATE VOLOHM_SHARED_DATA="${VOLOHM_SHARED_DATA}")

# The README's benchmark table from a volohm_bench JSON output (scripts/bench.sh).
add_executable(volohm_bench_table bench_table.cc)
target_link_libraries(volohm_bench_table PRIVATE nlohmann_json::nlohmann_json)
