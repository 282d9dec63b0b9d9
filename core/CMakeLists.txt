add_library(volohm_core
  atomic_file.cc
  check.cc
  csv_table.cc
  data_dir.cc
  decimal.cc
  frozen_lake_map.cc
  grid3.cc
  gnuplot.cc
  info_metrics.cc
  json_file.cc
  memory_budget.cc
  output_dir.cc
  parallel.cc
  image.cc
  png_file.cc
  progress.cc
  rng.cc
  split.cc
  text_file.cc
  statistics.cc
  text_table.cc
  ${VOLOHM_VERSION_CC})
add_dependencies(volohm_core volohm_version_stamp)
set_source_files_properties(${VOLOHM_VERSION_CC} PROPERTIES GENERATED TRUE)
target_include_directories(volohm_core PUBLIC
  $<BUILD_INTERFACE:${VOLOHM_ROOT}> $<INSTALL_INTERFACE:include/volohm>)
target_link_libraries(volohm_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE Boost::boost Threads::Threads z)
# The source tree's data, found by DefaultDataDir wherever the binary runs.
get_filename_component(VOLOHM_SOURCE_DATA_DIR "${VOLOHM_ROOT}/../shared/data"
                       ABSOLUTE)
set_source_files_properties(data_dir.cc PROPERTIES COMPILE_DEFINITIONS
  "VOLOHM_SOURCE_DATA_DIR=\"${VOLOHM_SOURCE_DATA_DIR}\"")
