# Ceres decay fits, the response surface, the log readers and the tune
# pipeline (sweep -> fit -> grid search -> held-out validation). Ceres is
# private: no header here includes it.
add_library(volohm_tune
  decay_fit.cc
  internal/quiet_ceres.cc
  response_surface.cc
  tune_analysis.cc
  tune_data.cc
  tune_pipeline.cc
  tune_summary.cc
  tune_target.cc)
target_link_libraries(volohm_tune
  PUBLIC volohm_compare volohm_replicate volohm_navigation volohm_learning volohm_core
  PRIVATE Threads::Threads Ceres::ceres)
