// The scenarios compiled into the binary, so that every command runs with no
// files at all: the paper's lakes lifted into 3D, Sutton and Barto's
// blocking and shortcut mazes, a warehouse, and OctoMap's geb079 (read from
// the shared data).
#pragma once

#include <string>
#include <vector>

#include "navigation/scenario.h"

namespace volohm::navigation {

// "frozenlake4x4", "frozenlake8x8", "blocking-maze", "shortcut-maze",
// "warehouse", "geb079".
std::vector<std::string> BuiltinScenarioNames();
// `data_dir` is where ../shared/data lies (geb079 reads octomap/geb079.bt
// from it). Throws InputError for an unknown name, listing the known ones.
NavScenario BuiltinScenario(const std::string& name,
                            const std::string& data_dir);
// One line per built-in: "builtin:NAME  ROWSxCOLS  description", or why it
// is unavailable (geb079 without `data_dir`'s octree).
std::string DescribeBuiltinScenarios(const std::string& data_dir);

}  // namespace volohm::navigation
