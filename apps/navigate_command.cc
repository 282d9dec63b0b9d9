#include "apps/navigate_command.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "apps/flight_report.h"
#include "apps/navigate_report.h"
#include "apps/shared_flags.h"
#include "core/atomic_file.h"
#include "core/check.h"
#include "core/data_dir.h"
#include "core/output_dir.h"
#include "core/progress.h"
#include "core/split.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/flight_preview.h"
#include "navigation/flight_scenario.h"
#include "navigation/flight_summary.h"
#include "navigation/navigation_config.h"
#include "navigation/navigation_summary.h"
#include "navigation/run_flight.h"
#include "navigation/run_navigation.h"
#include "navigation/scenario_preview.h"
#include "navigation/scenario_writer.h"

namespace volohm::apps {
namespace {

struct NavigateFlags {
  std::string scenario = "builtin:warehouse";
  std::string controllers = "planner,learner,hybrid";
  uint64_t seed = 1;
  int episodes = 0;
  std::string notify = "cells";
  std::string data_dir = core::DefaultDataDir();
  std::string config;
  std::string out;
  bool list = false;
  bool print_scenario = false;
  bool dry_run = false;
  bool quiet = false;
  // Controllers in parallel: the machine's cores (results do not depend on
  // it).
  int threads =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool force = false;
  // Flags given on the command line win over the config file.
  CLI::Option* seed_flag = nullptr;
  CLI::Option* episodes_flag = nullptr;
  CLI::Option* controllers_flag = nullptr;
  CLI::Option* notify_flag = nullptr;
};

// A scenario's name as one directory under --out: letters, digits, '.',
// '-' and '_' kept, anything else (a '/', say) '_', so that no name reaches
// outside --out.
std::string DirectoryNameOf(const std::string& name) {
  std::string dir = name;
  for (char& c : dir) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' &&
        c != '_') {
      c = '_';
    }
  }
  return dir.empty() || dir == "." || dir == ".." ? "scenario" : dir;
}

// Everything but the scenario: the config file, then the flags.
navigation::NavOptions SettingsFor(const NavigateFlags& flags) {
  navigation::NavOptions options;
  if (!flags.config.empty()) navigation::LoadNavConfig(flags.config, options);
  const bool no_config = flags.config.empty();
  if (no_config || flags.controllers_flag->count() > 0) {
    options.controllers = navigation::ParseNavControllers(flags.controllers);
  }
  if (no_config || flags.seed_flag->count() > 0) options.seed = flags.seed;
  if (no_config || flags.episodes_flag->count() > 0) {
    options.episodes = flags.episodes;
  }
  if (no_config || flags.notify_flag->count() > 0) {
    options.notify =
        *core::ValueNamed(flags.notify, navigation::NotifyLevelNames());
  }
  options.keep_beliefs = !flags.out.empty();
  options.ValidateSettings();
  return options;
}

// The options of one scenario's run on the ground.
navigation::NavOptions OptionsFor(const NavigateFlags& flags,
                                  navigation::NavScenario scenario) {
  navigation::NavOptions options = SettingsFor(flags);
  options.scenario = std::move(scenario);
  options.Validate();
  return options;
}

// One scenario to run: on the ground, or in flight (issue 20).
struct NavigateRun {
  std::string name;
  std::optional<navigation::NavOptions> ground;
  std::optional<navigation::FlightOptions> flight;
};

// A flight scenario's run: its report on stdout and its files in `out`.
void RunFlightScenario(const NavigateFlags& flags,
                       const navigation::FlightOptions& options,
                       const std::string& out) {
  navigation::FlightResult result;
  {
    core::Progress progress("navigate", options.ProgressUnits(), !flags.quiet);
    result = navigation::RunFlight(
        options, [&](long units) { progress.Tick(units); }, flags.threads);
  }
  std::cout << navigation::FormatFlightReport(result);
  if (out.empty()) return;
  const auto files = WriteFlightOutputs(out, result);
  std::cout << "Wrote " << out << "/";
  for (size_t i = 0; i < files.size(); ++i) {
    std::cout << (i ? ", " : "") << files[i];
  }
  std::cout << " (the routes after the change: " << FlightPictureKey(result)
            << ")\n";
}

// One scenario's run, its report on stdout and its files in `out`.
void RunOne(const NavigateFlags& flags, const navigation::NavOptions& options,
            const std::string& out) {
  navigation::NavResult result;
  {
    core::Progress progress("navigate", options.ProgressUnits(), !flags.quiet);
    result = navigation::RunNavigation(
        options, [&](long units) { progress.Tick(units); }, flags.threads);
  }
  std::cout << navigation::FormatNavigateReport(result);
  if (out.empty()) return;
  const auto files = WriteNavigateOutputs(out, result);
  std::cout << "Wrote " << out << "/";
  for (size_t i = 0; i < files.size(); ++i) {
    std::cout << (i ? ", " : "") << files[i];
  }
  std::cout << " and the beliefs (*_belief_before.bt, *_belief_after.bt)\n";
}

int RunNavigate(const NavigateFlags& flags) {
  if (flags.list) {
    std::cout << navigation::DescribeBuiltinScenarios(flags.data_dir);
    return 0;
  }
  // Every scenario and its options are checked before the first one runs.
  VOLOHM_THROW_UNLESS(flags.threads >= 1,
                      "--threads " << flags.threads << ": expected >= 1");
  std::vector<NavigateRun> runs;
  for (const std::string& spec : core::SplitCommaList(flags.scenario)) {
    NavigateRun run;
    if (navigation::IsFlightScenario(spec)) {
      navigation::FlightOptions options;
      options.scenario =
          navigation::ResolveFlightScenario(spec, flags.data_dir);
      if (flags.print_scenario) {
        std::cout << (runs.empty() ? "" : "---\n")
                  << navigation::FormatFlightScenario(options.scenario);
      }
      options.settings = SettingsFor(flags);
      options.Validate();
      run.name = options.scenario.name;
      run.flight = std::move(options);
      runs.push_back(std::move(run));
      continue;
    }
    navigation::NavScenario scenario =
        navigation::ResolveScenario(spec, flags.data_dir);
    if (flags.print_scenario) {
      std::cout << (runs.empty() ? "" : "---\n")
                << navigation::FormatScenario(scenario);
    }
    run.name = scenario.name;
    run.ground = OptionsFor(flags, std::move(scenario));
    runs.push_back(std::move(run));
  }
  if (flags.print_scenario) return 0;
  if (flags.dry_run) {
    for (const NavigateRun& run : runs) {
      if (run.flight) {
        const navigation::NavOptions& settings = run.flight->settings;
        std::cout << navigation::FormatFlightPreview(navigation::PreviewFlight(
            run.flight->scenario, settings.episodes, settings.seed));
        continue;
      }
      const navigation::NavOptions& options = *run.ground;
      std::cout << navigation::FormatScenarioPreview(
          navigation::PreviewScenario(options.scenario, options.episodes,
                                      options.seed));
    }
    return 0;
  }
  for (const NavigateRun& run : runs) {
    if (run.ground) navigation::RequireFeasible(run.ground->scenario);
    if (run.flight) navigation::RequireFlyable(run.flight->scenario);
  }
  // Several scenarios write into --out's subdirectories, one per scenario
  // name; every one is claimed first.
  std::vector<std::string> dirs;
  std::vector<std::unique_ptr<core::OutputDir>> claims;
  for (const NavigateRun& run : runs) {
    const std::string name = DirectoryNameOf(run.name);
    std::string dir = flags.out;
    if (!dir.empty() && runs.size() > 1) {
      VOLOHM_THROW_UNLESS(
          std::find(dirs.begin(), dirs.end(), dir + "/" + name) == dirs.end(),
          "two scenarios go to " << flags.out << "/" << name << " (scenario '"
                                 << run.name
                                 << "'); --out keeps one directory per "
                                    "scenario name");
      dir += "/" + name;
    }
    dirs.push_back(dir);
    if (!dir.empty()) {
      claims.push_back(std::make_unique<core::OutputDir>(
          dir, std::vector<std::string>{}, EarlierResultsOf(flags.force)));
    }
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    if (i > 0) std::cout << "\n";
    if (runs[i].flight) {
      RunFlightScenario(flags, *runs[i].flight, dirs[i]);
    } else {
      RunOne(flags, *runs[i].ground, dirs[i]);
    }
  }
  return 0;
}

}  // namespace

std::function<int()> AddNavigateCommand(CLI::App& app) {
  auto flags = std::make_shared<NavigateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "navigate",
      "A robot maps its world from lidar scans; an Om event changes it; the "
      "planner, the subgoal learner and the hybrid recover.");
  AddScenarioListOption(cmd, &flags->scenario,
                        "builtin:NAME (see --list; builtin:drone-forest, "
                        "builtin:drone-warehouse and builtin:geb079-3d fly a "
                        "drone in 3D) or a "
                        "scenario YAML file; several run in turn, each into "
                        "--out/NAME")
      ->capture_default_str();
  flags->controllers_flag = cmd->add_option("--controllers", flags->controllers,
                                            std::string("comma-separated: ") +
                                                navigation::kControllersHelp)
                                ->capture_default_str();
  flags->seed_flag = cmd->add_option("--seed", flags->seed,
                                     "seed of the sensor, learners and planner")
                         ->capture_default_str();
  flags->episodes_flag =
      cmd->add_option("--episodes", flags->episodes,
                      "post-event episode budget (0: the scenario's)")
          ->capture_default_str()
          ->check(CLI::NonNegativeNumber);
  flags->notify_flag =
      cmd->add_option("--notify", flags->notify,
                      "what learners and hybrids are told of a change the "
                      "map sees: cells (an Om event with its cells), flag "
                      "(that something changed: a global spike), or none "
                      "(they find it from their returns: the volitional "
                      "drop rule, Page-Hinkley)")
          ->capture_default_str()
          ->check(CLI::IsMember({"none", "flag", "cells"}));
  cmd->add_option("--data-dir", flags->data_dir,
                  "the shared data (builtin:geb079 reads octomap/geb079.bt "
                  "from it); default: $VOLOHM_DATA_DIR, else the data beside "
                  "the installed or built binary")
      ->capture_default_str();
  cmd->add_option("--config", flags->config,
                  "YAML or JSON file of options: seed, episodes, controllers, "
                  "rewards, planner, learner, volitional and the other rules "
                  "(the `config` block of a summary.json works); flags given "
                  "here win")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", flags->out,
                  "directory for summary.json, trajectory.csv, episodes.csv, "
                  "the beliefs (.bt), map.png, traces.png and replay.html (the "
                  "run to watch in a browser); in flight summary.json, "
                  "trajectory.csv, episodes.csv, replay.html, top.png and "
                  "side.png");
  AddForceFlag(cmd, &flags->force);
  cmd->add_flag("--list", flags->list, "list the built-in scenarios and exit");
  cmd->add_flag("--print-scenario", flags->print_scenario,
                "write --scenario as a scenario file (every key, defaults "
                "included; see docs/scenarios.md) to stdout and exit");
  cmd->add_flag("--dry-run", flags->dry_run,
                "check --scenario (and --config) and exit: print the world, "
                "the true shortest routes before and after the events, and "
                "the most a run can cost, from scans timed here");
  cmd->add_option("--threads", flags->threads,
                  "controllers run in parallel (results do not depend on "
                  "it); default: the machine's cores")
      ->capture_default_str();
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [flags] { return RunNavigate(*flags); };
}

}  // namespace volohm::apps
