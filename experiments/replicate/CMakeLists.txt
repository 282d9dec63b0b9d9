# The paper's FrozenLake experiment, its summary, claims and config.
add_library(volohm_replicate
  replicate_config.cc
  replicate_experiment.cc
  replicate_options.cc
  replicate_report.cc
  replicate_summary.cc)
target_link_libraries(volohm_replicate PUBLIC volohm_learning volohm_core)
