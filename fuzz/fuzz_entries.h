// One entry per parser the project exposes to user files, shared by the
// libFuzzer targets (fuzz_main.cc) and the regression test that replays every
// input a fuzzer ever crashed on (tests/fuzz/fuzz_regression_test.cc).
//
// An entry feeds `data` to the parser as a user's file would reach it. A
// rejection must be a core::InputError (the CLI's exit 2 with a message);
// any other exception, crash, hang or sanitizer report is a bug.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace volohm::fuzz {

using Entry = void (*)(std::string_view data);

struct NamedEntry {
  const char* name;  // the fuzz target and its corpus directory
  Entry entry;
};

// Every entry, in a fixed order.
const std::vector<NamedEntry>& Entries();
// The entry called `name`; nullptr when there is none.
Entry FindEntry(const std::string& name);

void FrozenLakeMap(std::string_view data);     // frozen_lake_map
void MovingAiMap(std::string_view data);       // movingai_map
void MovingAiScenario(std::string_view data);  // movingai_scen
void ScenarioYaml(std::string_view data);      // scenario_yaml
void ReplicateConfig(std::string_view data);   // replicate_config
void NavConfig(std::string_view data);         // nav_config
void CompareLogs(std::string_view data);       // compare_logs
void OctreeFile(std::string_view data);        // octree_file
void MapImage(std::string_view data);          // map_image: PGM or PNG
// tune_logs: summary.json, trials.csv and episodes.csv of a replicate
// output, separated by NUL bytes.
void TuneLogs(std::string_view data);

}  // namespace volohm::fuzz
