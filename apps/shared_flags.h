// Flags that mean the same in every command that takes them.
//  --force: one rule for every command that writes an --out directory: an
//    --out that holds an earlier run's results (its summary.json, or
//    compare's runs.jsonl) is refused unless --force says to write over them.
//  --scenario: navigation scenarios, repeated or comma-listed (compare and
//    tune also read it as --scenarios).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/output_dir.h"

namespace volohm::apps {

inline void AddForceFlag(CLI::App* command, bool* force) {
  command->add_flag("--force", *force,
                    "write over an earlier run's results in --out (without "
                    "it, an --out holding a summary.json is refused)");
}

inline core::EarlierResults EarlierResultsOf(bool force) {
  return force ? core::EarlierResults::kOverwrite
               : core::EarlierResults::kRefuse;
}

// Binds `--scenario` (and `also`, another name for it, if given) to
// `list`: every occurrence joined by commas.
inline CLI::Option* AddScenarioListOption(CLI::App* command, std::string* list,
                                          const std::string& help,
                                          const std::string& also = "") {
  return command
      ->add_option(also.empty() ? "--scenario" : "--scenario," + also, *list,
                   help + " (repeat the flag or list them with commas)")
      ->multi_option_policy(CLI::MultiOptionPolicy::Join)
      ->delimiter(',');
}

}  // namespace volohm::apps
