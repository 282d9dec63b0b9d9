add_library(volohm_planning
  grid_astar.cc)
target_link_libraries(volohm_planning PUBLIC volohm_mapping volohm_core)
