find_package(GTest REQUIRED)
include(GoogleTest)

# Real inputs from ../shared/data (beside the checkout); small fixtures in tests/data.
get_filename_component(VOLOHM_SHARED_DATA "${VOLOHM_ROOT}/../shared/data" ABSOLUTE)
set(VOLOHM_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")

# volohm_test(name [LABEL label] [LIB target] sources...): LIB
# defaults to volohm_core; a test links the layer it tests (and what that
# layer links).
function(volohm_test name)
  cmake_parse_arguments(ARG "" "LABEL;LIB" "" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  if(NOT ARG_LIB)
    set(ARG_LIB volohm_core)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIB}
                        GTest::gtest GTest::gtest_main
                        GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    VOLOHM_SHARED_DATA="${VOLOHM_SHARED_DATA}"
    VOLOHM_TEST_DATA="${VOLOHM_TEST_DATA}"
    VOLOHM_EXAMPLES="${VOLOHM_ROOT}/examples"
    VOLOHM_BINARY="$<TARGET_FILE:volohm>")
  if(ARG_LABEL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${ARG_LABEL}:"
                         PROPERTIES LABELS ${ARG_LABEL})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

volohm_test(core_tests LIB volohm_core
  core/atomic_file_test.cc
  core/csv_table_test.cc
  core/decimal_test.cc
  core/frozen_lake_map_test.cc
  core/grid3_test.cc
  core/gnuplot_test.cc
  core/image_test.cc
  core/info_metrics_test.cc
  core/memory_budget_test.cc
  core/output_dir_test.cc
  core/progress_test.cc
  core/parallel_test.cc
  core/rng_test.cc
  core/serialize_test.cc
  core/sample_entropy_cases_test.cc
  core/statistics_test.cc
  core/split_test.cc
  core/text_table_test.cc)

volohm_test(mapping_tests LIB volohm_mapping
  mapping/change_detector_3d_test.cc
  mapping/change_detector_test.cc
  mapping/forest_test.cc
  mapping/grid_abstraction_3d_test.cc
  mapping/grid_abstraction_test.cc
  mapping/map_files_test.cc
  mapping/map_image_test.cc
  mapping/map_server_test.cc
  mapping/ground_truth_world_test.cc
  mapping/movingai_test.cc
  mapping/range_sensor_test.cc
  mapping/scan_insertion_test.cc
  mapping/world_model_test.cc)
# scan_insertion_test holds the world model to OctoMap's own insertion.
target_link_libraries(mapping_tests PRIVATE octomap octomath)
find_package(PNG REQUIRED)
target_link_libraries(mapping_tests PRIVATE PNG::PNG)  # writes test PNGs

volohm_test(planning_tests LIB volohm_planning
  planning/any_angle_path_test.cc
  planning/dstar_lite_test.cc
  planning/grid_astar_movingai_test.cc
  planning/grid_astar_3d_test.cc
  planning/grid_astar_test.cc
  planning/grid_planner_test.cc
  planning/plan_job_test.cc
  planning/plan_run_test.cc
  planning/planner_contract_3d_test.cc
  planning/planner_contract_test.cc
  planning/replanner_test.cc
  planning/state_validity_test.cc)

# Every Moving AI problem (about 2 minutes on one core): label `slow`, left
# out of the sanitizer run.
volohm_test(planning_slow_tests LABEL slow LIB volohm_planning
  planning/grid_astar_movingai_test.cc)
target_compile_definitions(planning_slow_tests PRIVATE VOLOHM_EVERY_PROBLEM)

volohm_test(learning_tests LIB volohm_learning
  learning/agent_factory_test.cc
  learning/dyna_model_test.cc
  learning/environment_contract_test.cc
  learning/exploration_rules_test.cc
  learning/frozen_lake_test.cc
  learning/vec_frozen_lake_test.cc
  learning/frozen_lake_values_test.cc
  learning/maze_env_3d_test.cc
  learning/page_hinkley_test.cc
  learning/q_learner_test.cc
  learning/sutton_barto_test.cc
  learning/volitional_rule_test.cc)

volohm_test(navigation_tests LIB volohm_navigation
  navigation/change_attribution_test.cc
  navigation/flight_test.cc
  navigation/nav_world_test.cc
  navigation/navigation_config_test.cc
  navigation/run_navigation_test.cc
  navigation/scenario_test.cc
  navigation/scenario_preview_test.cc
  navigation/scenario_writer_test.cc
  navigation/subgoal_nav_env_contract_test.cc
  navigation/subgoal_nav_env_test.cc
  navigation/value_prior_test.cc)

volohm_test(navigation_slow_tests LABEL slow LIB volohm_navigation
  navigation/hybrid_seeds_test.cc)

volohm_test(replicate_tests LIB volohm_replicate
  experiments/replicate/replicate_config_test.cc
  experiments/replicate/replicate_experiment_test.cc
  experiments/replicate/replicate_options_test.cc
  experiments/replicate/replicate_summary_test.cc)

volohm_test(compare_tests LIB volohm_compare
  experiments/compare/compare_sweep_test.cc
  experiments/compare/compare_test.cc
  experiments/compare/sutton_barto_suite_test.cc)

volohm_test(tune_tests LIB volohm_tune
  experiments/tune/decay_fit_test.cc
  experiments/tune/response_surface_test.cc
  experiments/tune/tune_data_test.cc
  experiments/tune/tune_pipeline_test.cc
  experiments/tune/tune_test.cc)

volohm_test(apps_tests LIB volohm_core
  apps/cli_vocabulary_test.cc
  apps/compare_cli_test.cc
  apps/hostile_input_test.cc
  apps/map_cli_test.cc
  apps/navigate_cli_test.cc
  apps/plan_cli_test.cc
  apps/replicate_cli_test.cc
  apps/tune_cli_test.cc)
add_dependencies(apps_tests volohm)

# navigate's replay.html in headless Chromium (scripts/install_deps.sh).
volohm_test(replay_browser_tests apps/replay_browser_test.cc)
add_dependencies(replay_browser_tests volohm)

# Issue 21's adversarial matrix: every numeric flag x 17 hostile values.
volohm_test(hostile_matrix_tests LABEL slow apps/numeric_flag_matrix_test.cc)
add_dependencies(hostile_matrix_tests volohm)

# 20 random kills each of replicate and compare (about a minute), and a
# flight built-in end to end (about 20 s).
volohm_test(apps_slow_tests LABEL slow apps/crash_safety_test.cc
  apps/flight_cli_test.cc)
add_dependencies(apps_slow_tests volohm)

volohm_test(fuzz_regression_tests LIB volohm_fuzz_entries fuzz/fuzz_regression_test.cc)
target_compile_definitions(fuzz_regression_tests PRIVATE
  VOLOHM_FUZZ_DIR="${VOLOHM_ROOT}/fuzz")

# DESIGN.md's layers on the source tree (reads the checkout).
volohm_test(layering_tests layering_test.cc)
target_compile_definitions(layering_tests PRIVATE VOLOHM_ROOT="${VOLOHM_ROOT}")

# The installed tree as a library: cmake --install, then examples/consumer
# built against it with find_package(volohm) and run (about 30 s).
if(VOLOHM_PYTHON_FOUND)
  add_test(NAME slow:InstallAndConsume
           COMMAND bash ${VOLOHM_ROOT}/scripts/consumer_test.sh ${CMAKE_BINARY_DIR}
                   ${VOLOHM_PYTHON_INSTALL_DIR})
  set_tests_properties(slow:InstallAndConsume PROPERTIES LABELS slow
    PASS_REGULAR_EXPRESSION "planner: recovered.*python: installed package.*share/volohm/data")
else()
  add_test(NAME slow:InstallAndConsume
           COMMAND bash ${VOLOHM_ROOT}/scripts/consumer_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(slow:InstallAndConsume PROPERTIES LABELS slow
                       PASS_REGULAR_EXPRESSION "planner: recovered")
endif()

# The Python module (python/) under pytest, against the real Gymnasium in
# ../shared/third_party (tests only; not packaged in Debian).
if(VOLOHM_PYTHON_FOUND)
  get_filename_component(VOLOHM_GYMNASIUM
    "${VOLOHM_ROOT}/../shared/third_party/gymnasium-1.4.0" ABSOLUTE)
  foreach(suite frozen_lake vec_frozen_lake nav_env rules experiments examples)
    add_test(NAME python:${suite}
      COMMAND ${VOLOHM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python:${suite} PROPERTIES
      LABELS python
      ENVIRONMENT "PYTHONPATH=${VOLOHM_PYTHON_DIR}:${VOLOHM_GYMNASIUM};PYTHONDONTWRITEBYTECODE=1;VOLOHM_BINARY=$<TARGET_FILE:volohm>;VOLOHM_DATA_DIR=${VOLOHM_SHARED_DATA}")
  endforeach()
endif()
