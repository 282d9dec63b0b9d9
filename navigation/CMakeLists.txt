# The navigation stack: scenarios and built-ins, NavWorld, the subgoal
# environment, the value prior, the controllers and RunNavigation.
add_library(volohm_navigation
  builtin_scenarios.cc
  change_attribution.cc
  flight_controllers.cc
  flight_cube_route.cc
  flight_optima.cc
  flight_preview.cc
  flight_scenario.cc
  flight_scenario_file.cc
  flight_scenario_writer.cc
  flight_summary.cc
  flight_world.cc
  internal/controller_support.cc
  learner_controller.cc
  nav_world.cc
  navigation_config.cc
  navigation_summary.cc
  planner_controller.cc
  planner_recovery.cc
  run_flight.cc
  run_navigation.cc
  scenario.cc
  scenario_preview.cc
  scenario_writer.cc
  subgoal_flight_env.cc
  subgoal_nav_env.cc
  value_prior.cc)
target_link_libraries(volohm_navigation
  PUBLIC volohm_learning volohm_planning volohm_mapping volohm_core)
