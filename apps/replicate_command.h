// `volohm replicate`: flags -> ReplicateOptions -> RunReplicate -> terminal
// table and files.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace volohm::apps {

// Registers the subcommand on `app`; the returned callable runs it after
// parsing and returns the process exit code.
std::function<int()> AddReplicateCommand(CLI::App& app);

}  // namespace volohm::apps
