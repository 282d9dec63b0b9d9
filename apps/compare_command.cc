#include "apps/compare_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "apps/compare_report.h"
#include "apps/shared_flags.h"
#include "core/check.h"
#include "core/output_dir.h"
#include "core/progress.h"
#include "experiments/compare/compare_sweep.h"

namespace volohm::apps {
namespace {

struct CompareFlags {
  compare::SweepOptions sweep;
  std::vector<std::string> merge;
  bool quiet = false;
  std::string old_cell_size;  // --cell-size, now --coarsen
};

// --merge takes the shards' runs as they are: any flag of a sweep would be
// ignored, so it is refused.
void RefuseSweepFlagsWithMerge(const CLI::App& command) {
  for (const CLI::Option* option : command.get_options()) {
    const std::string name = option->get_name();
    if (option->count() == 0 || name == "--merge" || name == "--out" ||
        name == "--quiet" || name == "--force") {
      continue;
    }
    VOLOHM_THROW_UNLESS(false, name << " belongs to a sweep; --merge combines "
                                       "the shards' runs as they are, and "
                                       "takes only --out (and --force, "
                                       "--quiet)");
  }
}

int RunCompare(const CLI::App& command, const CompareFlags& flags) {
  VOLOHM_THROW_UNLESS(command.count("--cell-size") == 0,
                      "compare's map cells per abstract cell are now "
                      "--coarsen (--cell-size is metres, in plan and map)");
  const compare::SweepOptions& o = flags.sweep;
  if (!flags.merge.empty()) RefuseSweepFlagsWithMerge(command);
  o.Validate();
  std::optional<core::OutputDir> out;
  if (!o.out.empty()) {
    // The run store refuses earlier runs, naming --resume and --force.
    out.emplace(o.out, flags.merge, core::EarlierResults::kOverwrite);
  }
  std::unique_ptr<core::Progress> progress;
  compare::SweepHooks hooks;
  hooks.start = [&](long todo, long resumed) {
    if (!flags.quiet && resumed > 0) {
      std::cerr << "volohm compare: " << resumed << " run(s) already in "
                << o.out << "/runs.jsonl, " << todo << " to go\n";
    }
    progress = std::make_unique<core::Progress>("compare", todo, !flags.quiet);
  };
  hooks.run_finished = [&] { progress->Tick(); };
  const compare::SweepSummary summary =
      flags.merge.empty()
          ? compare::RunSweep(o, hooks)
          : compare::MergeSweeps(flags.merge, o.out, o.earlier_runs());
  progress.reset();
  if (!flags.merge.empty() && summary.lines.size() < summary.expected_runs) {
    std::cerr << "volohm compare: " << summary.lines.size() << " of "
              << summary.expected_runs
              << " runs merged; the summary covers those\n";
  }
  std::cout << summary.FormatReport();
  if (o.out.empty()) return 0;
  const nlohmann::json config = summary.manifest.ToJson();
  const std::vector<std::string> files =
      summary.mazes ? WriteSuttonBartoOutputs(o.out, *summary.mazes, config)
                    : WriteCompareOutputs(o.out, *summary.navigation, config);
  std::cout << "Wrote " << o.out << "/runs.jsonl";
  for (const std::string& f : files) std::cout << ", " << f;
  std::cout << "\n";
  return 0;
}

}  // namespace

std::function<int()> AddCompareCommand(CLI::App& app) {
  auto flags = std::make_shared<CompareFlags>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Recovery of the planner, the learners and the hybrid over a suite of "
      "scenarios and seeds, with statistics; resumable, shardable, "
      "mergeable.");
  cmd->add_option("--suite", flags->sweep.suite,
                  "builtin (every built-in ground scenario; the default), "
                  "drones (the flight built-ins, issue 20), "
                  "sutton-barto (the blocking and shortcut mazes, step-wise, "
                  "cumulative reward) or movingai (see --map)");
  cmd->add_option("--map", flags->sweep.movingai.map,
                  "a Moving AI .map: the movingai suite, with --scen");
  cmd->add_option("--scen", flags->sweep.movingai.scen,
                  "the .scen of --map's map");
  cmd->add_option("--problems", flags->sweep.movingai.problems,
                  "movingai: problems spread over the .scen, an obstacle "
                  "dropped on each one's A* route")
      ->capture_default_str();
  cmd->add_option("--change-at", flags->sweep.movingai.change_at,
                  "movingai: where on the route ahead of the planners (from "
                  "where they stand at the change) the obstacle drops: near "
                  "(its first third), mid, far (the last third, by the "
                  "goal), or all (each problem once per third); the tables "
                  "split by it")
      ->capture_default_str()
      ->check(CLI::IsMember({"near", "mid", "far", "all"}));
  // Hidden: the old name, answered with the new one (RunCompare).
  cmd->add_option("--cell-size", flags->old_cell_size)->group("");
  cmd->add_option("--coarsen", flags->sweep.movingai.cell_size,
                  "movingai: map cells per abstract cell side")
      ->capture_default_str();
  AddScenarioListOption(cmd, &flags->sweep.scenarios,
                        "builtin:NAME entries, scenario files or globs (quote "
                        "them), instead of a suite",
                        "--scenarios");
  cmd->add_option("--controllers", flags->sweep.controllers,
                  std::string("comma-separated: ") +
                      navigation::kControllersHelp + " (default " +
                      compare::kNavigationControllers +
                      "; drones: " + compare::kFlightControllers +
                      "; sutton-barto: rules alone, default " +
                      learning::SuttonBartoDefaultAgents() + ")");
  cmd->add_option("--trials", flags->sweep.trials, "seeds per scenario")
      ->capture_default_str();
  cmd->add_option("--seed", flags->sweep.seed, "the sweep's seed")
      ->capture_default_str();
  cmd->add_option("--threads", flags->sweep.threads,
                  "runs in parallel (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--episodes", flags->sweep.episodes,
                  "post-event episode budget (0: each scenario's)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--notify", flags->sweep.notify,
                  "navigation suites: what learners and hybrids are told of "
                  "a change the map sees: cells (default), flag or none (see "
                  "`volohm navigate --help`); given, it wins over --config's")
      ->check(CLI::IsMember({"none", "flag", "cells"}));
  cmd->add_option("--shard", flags->sweep.shard,
                  "K/N: run only the K-th of N disjoint slices of the runs")
      ->capture_default_str();
  cmd->add_option("--merge", flags->merge,
                  "DIR...: combine the run stores of shards into --out")
      ->expected(1, -1);
  cmd->add_option("--data-dir", flags->sweep.data_dir,
                  "the shared data (builtin:geb079 reads it); default: "
                  "$VOLOHM_DATA_DIR, else the data beside the installed or "
                  "built binary")
      ->capture_default_str();
  cmd->add_option("--config", flags->sweep.config,
                  "navigation suites: a `volohm navigate --config` file "
                  "(rewards, planner limits, every rule's keys); its seed, "
                  "episodes and controllers give way to this command's flags")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", flags->sweep.out,
                  "directory for manifest.json, runs.jsonl (appended as runs "
                  "finish), summary.json, report.md and the plots");
  cmd->add_flag("--resume", flags->sweep.resume,
                "skip the runs already in --out's runs.jsonl");
  AddForceFlag(cmd, &flags->sweep.force);
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [cmd, flags] { return RunCompare(*cmd, *flags); };
}

}  // namespace volohm::apps
