find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)
add_library(volohm_planning
  any_angle_path.cc
  dstar_lite.cc
  grid_astar.cc
  grid_astar_3d.cc
  grid_planner.cc
  ompl_benchmark.cc
  ompl_planner.cc
  ompl_planner_3d.cc
  path_check.cc
  plan_job.cc
  plan_run.cc
  plan_summary.cc
  planner.cc
  planning_world.cc
  replanner.cc
  state_validity.cc
  internal/ompl_search.cc)
target_link_libraries(volohm_planning
  PUBLIC volohm_mapping volohm_core
  PRIVATE fcl octomap octomath ${OMPL_LIBRARIES})
target_include_directories(volohm_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
