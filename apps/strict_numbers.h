// Every numeric flag of the command line read strictly (core/decimal.h):
// CLI11 alone reads "010" as octal, "0x10" as hex, "" as 0, "-1" into an
// unsigned as 2^64 - 1 and an overflowing integer as its limit.
#pragma once

#include <CLI/CLI.hpp>

namespace volohm::apps {

// Adds the strict check to every integer and real option of `app` and of
// its subcommands, all the way down. Call it once every option is added.
void MakeNumbersStrict(CLI::App& app);

}  // namespace volohm::apps
