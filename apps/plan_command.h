// `volohm plan`: OMPL and grid planners on a map or scenario file, and OMPL's
// benchmark log.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

// Registers the subcommand on `app`; the returned callable runs it after
// parsing.
std::function<int()> AddPlanCommand(CLI::App& app);

}  // namespace volohm::apps
