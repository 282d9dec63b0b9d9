# navigate's replay page, compiled in as one string (apps/replay/replay.html).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/replay/replay.html VOLOHM_REPLAY_HTML)
configure_file(replay/replay_html.cc.in ${CMAKE_CURRENT_BINARY_DIR}/replay_html.cc @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS replay/replay.html)

add_executable(volohm
  closest_command.cc
  compare_command.cc
  compare_report.cc
  main.cc
  strict_numbers.cc
  map_command.cc
  navigate_command.cc
  navigate_map.cc
  navigate_replay.cc
  navigate_report.cc
  flight_report.cc
  plan_command.cc
  plan_report.cc
  replicate_command.cc
  replicate_report.cc
  tune_command.cc
  tune_report.cc
  ${CMAKE_CURRENT_BINARY_DIR}/replay_html.cc)
target_link_libraries(volohm PRIVATE volohm_tune volohm_compare volohm_replicate volohm_navigation volohm_learning volohm_planning volohm_mapping volohm_core CLI11::CLI11)
set_target_properties(volohm PROPERTIES OUTPUT_NAME volohm)
