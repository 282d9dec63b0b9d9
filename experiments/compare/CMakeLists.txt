# Suites, the run list, the run store, shards, resume, merge and the recovery
# statistics of `volohm compare`.
add_library(volohm_compare
  compare_runs.cc
  compare_store.cc
  compare_summary.cc
  compare_sweep.cc
  movingai_suite.cc
  sutton_barto_suite.cc)
target_link_libraries(volohm_compare PUBLIC volohm_navigation volohm_learning volohm_core)
