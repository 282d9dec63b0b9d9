// The volohm command line: one binary, one subcommand per job.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "apps/closest_command.h"
#include "apps/compare_command.h"
#include "apps/map_command.h"
#include "apps/navigate_command.h"
#include "apps/plan_command.h"
#include "apps/replicate_command.h"
#include "apps/strict_numbers.h"
#include "apps/tune_command.h"
#include "core/check.h"
#include "core/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "volohm: a planning-augmented hybrid navigation stack, and the "
      "FrozenLake replication of "
      "'Volitional Ohm' (Ohm 2025).\nRun `volohm <command> --help` for a "
      "command's flags."};
  app.set_version_flag("--version", std::string(volohm::core::Version()));
  app.require_subcommand(1);
  const auto replicate = volohm::apps::AddReplicateCommand(app);
  const auto map = volohm::apps::AddMapCommand(app);
  const auto plan = volohm::apps::AddPlanCommand(app);
  const auto navigate = volohm::apps::AddNavigateCommand(app);
  const auto compare = volohm::apps::AddCompareCommand(app);
  const auto tune = volohm::apps::AddTuneCommand(app);
  volohm::apps::MakeNumbersStrict(app);
  const std::string unknown =
      volohm::apps::UnknownCommandMessage(app, argc, argv);
  if (!unknown.empty()) {
    std::cerr << "volohm: " << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as every input error.
    std::cerr << "volohm: " << e.what() << " (see --help)\n";
    return 2;
  }
  try {
    if (app.got_subcommand("replicate")) return replicate();
    if (app.got_subcommand("map")) return map();
    if (app.got_subcommand("plan")) return plan();
    if (app.got_subcommand("navigate")) return navigate();
    if (app.got_subcommand("compare")) return compare();
    if (app.got_subcommand("tune")) return tune();
  } catch (const volohm::core::InputError& e) {
    std::cerr << "volohm: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "volohm: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
