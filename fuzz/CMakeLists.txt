# The parsers' fuzz entries (always built: the regression test replays the
# crash corpus through them) and, with VOLOHM_BUILD_FUZZERS, one libFuzzer
# binary per entry (clang; scripts/fuzz.sh builds and runs them).
add_library(volohm_fuzz_entries fuzz_entries.cc)
target_link_libraries(volohm_fuzz_entries
  PUBLIC volohm_tune volohm_compare volohm_replicate volohm_navigation volohm_learning volohm_planning volohm_mapping volohm_core)

if(VOLOHM_BUILD_FUZZERS)
  set(VOLOHM_FUZZ_TARGETS
    frozen_lake_map:FrozenLakeMap
    movingai_map:MovingAiMap
    movingai_scen:MovingAiScenario
    scenario_yaml:ScenarioYaml
    replicate_config:ReplicateConfig
    nav_config:NavConfig
    compare_logs:CompareLogs
    octree_file:OctreeFile
    map_image:MapImage
    tune_logs:TuneLogs)
  foreach(pair ${VOLOHM_FUZZ_TARGETS})
    string(REPLACE ":" ";" parts ${pair})
    list(GET parts 0 target)
    list(GET parts 1 entry)
    add_executable(fuzz_${target} fuzz_main.cc)
    target_compile_definitions(fuzz_${target} PRIVATE VOLOHM_FUZZ_ENTRY=${entry})
    target_link_libraries(fuzz_${target} PRIVATE volohm_fuzz_entries)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
