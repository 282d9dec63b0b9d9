// A scenario as a scenario file: every key written, defaults included, so
// that the file documents the run it stands for and ParseScenario reads it
// back to the same scenario. Backs `volohm navigate --print-scenario`.
#pragma once

#include <string>

#include "navigation/scenario.h"

namespace volohm::navigation {

// YAML that ParseScenario reads back to `scenario` (its spec and the lines
// where a file set things aside). The octree path is written absolute, so
// that the file reads back from any directory.
std::string FormatScenario(const NavScenario& scenario);

}  // namespace volohm::navigation
