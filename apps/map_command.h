// `volohm map info|render|convert`: look at and convert grids, Moving AI maps
// and octrees.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

// Registers the subcommand on `app`; the returned callable runs it after
// parsing.
std::function<int()> AddMapCommand(CLI::App& app);

}  // namespace volohm::apps
