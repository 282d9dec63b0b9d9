// Answers a mistyped subcommand with the one meant ("replicat": replicate),
// instead of CLI11's "A subcommand is required".
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace volohm::apps {

// Empty when `argv` names a subcommand of `app` at every level (or none, or
// asks for help); else one line naming the unknown word and the closest
// subcommand at that level.
std::string UnknownCommandMessage(CLI::App& app, int argc, char** argv);

}  // namespace volohm::apps
