#include "apps/compare_command.h"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "apps/compare_report.h"
#include "core/check.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/split.h"
#include "experiments/compare/compare_store.h"
#include "experiments/compare/compare_summary.h"
#include "experiments/compare/movingai_suite.h"
#include "experiments/compare/sutton_barto_suite.h"
#include "navigation/navigation_config.h"

namespace volohm::apps {
namespace {

struct CompareFlags {
  std::string suite;
  std::string scenarios;
  std::string controllers;  // empty: the suite's default
  int trials = 20;
  uint64_t seed = 1;
  int threads = 1;
  int episodes = 0;
  std::string shard = "1/1";
  std::vector<std::string> merge;
  compare::MovingAiSuiteOptions movingai;
  std::string config;
  std::string data_dir = "../shared/data";
  std::string out;
  bool resume = false;
  bool quiet = false;
};

constexpr const char* kNavigationControllers =
    "planner,hybrid,fixed,volitional";

// The tabular agents of the sutton-barto suite.
std::vector<std::string> MazeAgents(const std::string& list) {
  const std::vector<std::string> agents = core::SplitCommaList(list);
  const std::vector<std::string>& known = learning::KnownAgentNames();
  for (const std::string& a : agents) {
    std::string names;
    for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
    VOLOHM_THROW_UNLESS(std::find(known.begin(), known.end(), a) != known.end(),
                        "unknown controller '"
                            << a
                            << "' for the sutton-barto suite, which runs "
                               "tabular agents; expected "
                            << names);
  }
  VOLOHM_THROW_UNLESS(!agents.empty(), "no controller in '" << list << "'");
  return agents;
}

void PrintWritten(const std::string& dir,
                  const std::vector<std::string>& files) {
  std::cout << "Wrote " << dir << "/runs.jsonl";
  for (const std::string& f : files) std::cout << ", " << f;
  std::cout << "\n";
}

// What differs between suites: the runs, and what their lines sum up to.
struct SuiteDriver {
  std::vector<std::string> scenario_ids;
  std::function<nlohmann::json(const compare::CompareRun&)> run;
  // Prints the summary of `lines` and, with --out, writes it (set once the
  // manifest is complete: summary.json records it).
  std::function<void(const std::vector<nlohmann::json>&)> report;
  nlohmann::json settings;  // what the runs use beyond the manifest's keys
};

// The report side of a suite, from what a manifest holds (for --merge too).
std::function<void(const std::vector<nlohmann::json>&)> SuiteReport(
    const CompareFlags& flags, const compare::CompareManifest& m) {
  const std::string out = flags.out;
  const nlohmann::json config = m.ToJson();
  if (m.suite == "sutton-barto") {
    const std::vector<std::string> agents = MazeAgents(m.controllers);
    return [out, agents, config](const std::vector<nlohmann::json>& lines) {
      const compare::SuttonBartoSummary summary =
          compare::SummarizeSuttonBarto(lines, agents);
      std::cout << compare::FormatSuttonBartoReport(summary);
      if (!out.empty())
        PrintWritten(out, WriteSuttonBartoOutputs(out, summary, config));
    };
  }
  const auto controllers = compare::ParseCompareControllers(m.controllers);
  const std::string suite = m.suite;
  const uint64_t seed = m.seed;
  return [out, controllers, suite, seed,
          config](const std::vector<nlohmann::json>& lines) {
    std::vector<compare::RunRecord> records;
    for (const nlohmann::json& line : lines) {
      records.push_back(compare::RunRecordFromJson(line, "runs.jsonl"));
    }
    const compare::CompareSummary summary =
        compare::SummarizeCompare(suite, controllers, records, seed);
    std::cout << compare::FormatCompareReport(summary);
    if (!out.empty())
      PrintWritten(out, WriteCompareOutputs(out, summary, config));
  };
}

SuiteDriver MakeDriver(const CompareFlags& flags,
                       const compare::CompareManifest& manifest) {
  SuiteDriver driver;
  if (manifest.suite == "sutton-barto") {
    VOLOHM_THROW_UNLESS(flags.config.empty(),
                        "--config does not apply to the sutton-barto suite, "
                        "which runs the settings of learning/sutton_barto.h");
    const std::vector<std::string> agents = MazeAgents(manifest.controllers);
    const std::vector<learning::SuttonBartoMaze> mazes =
        learning::SuttonBartoMazes();
    for (const auto& m : mazes) driver.scenario_ids.push_back(m.name);
    driver.run = [mazes, agents](const compare::CompareRun& run) {
      return compare::RunSuttonBarto(run.index, mazes[run.scenario], run.trial,
                                     run.seed, agents);
    };
    return driver;
  }
  // The cheap checks (controllers, --config) before the scenarios load.
  const auto controllers =
      compare::ParseCompareControllers(manifest.controllers);
  navigation::NavOptions settings;
  if (!flags.config.empty()) navigation::LoadNavConfig(flags.config, settings);
  settings.episodes = flags.episodes;
  compare::MovingAiSuiteOptions movingai = flags.movingai;
  movingai.seed = manifest.seed;
  const auto scenarios = std::make_shared<std::vector<compare::SuiteScenario>>(
      manifest.suite == "movingai" ? compare::MovingAiScenarios(movingai)
      : flags.scenarios.empty()
          ? compare::SuiteScenarios(manifest.suite, flags.data_dir)
          : compare::ScenarioList(core::SplitCommaList(flags.scenarios),
                                  flags.data_dir));
  for (const auto& s : *scenarios) driver.scenario_ids.push_back(s.id);
  driver.settings = navigation::NavConfigToJson(settings);
  driver.run = [scenarios, controllers,
                settings](const compare::CompareRun& run) {
    return compare::RunRecordToJson(compare::RunCompareRun(
        run, (*scenarios)[run.scenario], controllers, settings));
  };
  return driver;
}

// Combines the run stores of shards into one.
int RunMerge(const CompareFlags& flags) {
  VOLOHM_THROW_UNLESS(!flags.out.empty(), "--merge needs --out DIR");
  compare::CompareManifest manifest =
      compare::CompareManifest::Load(flags.merge[0]);
  std::map<int, nlohmann::json> lines;
  for (const std::string& dir : flags.merge) {
    VOLOHM_THROW_UNLESS(compare::CompareManifest::Load(dir).SameSweep(manifest),
                        dir << "/manifest.json is another sweep than "
                            << flags.merge[0] << "/manifest.json");
    for (nlohmann::json& line : compare::ReadRunLines(dir + "/runs.jsonl")) {
      lines.emplace(line["run"].get<int>(), std::move(line));
    }
  }
  manifest.shard = "1/1";
  const auto report = SuiteReport(flags, manifest);
  compare::RunStore store(flags.out, manifest, /*resume=*/false);
  std::vector<nlohmann::json> merged;
  for (auto& [index, line] : lines) {
    store.Append(line);
    merged.push_back(line);
  }
  const size_t expected = manifest.scenarios.size() * manifest.trials;
  if (merged.size() < expected) {
    std::cerr << "volohm compare: " << merged.size() << " of " << expected
              << " runs merged; the summary covers those\n";
  }
  report(merged);
  return 0;
}

int RunCompare(const CompareFlags& flags) {
  if (!flags.merge.empty()) return RunMerge(flags);
  // Everything is checked before anything is written.
  VOLOHM_THROW_UNLESS(flags.suite.empty() || flags.scenarios.empty(),
                      "--suite and --scenarios exclude each other");
  VOLOHM_THROW_UNLESS(flags.threads >= 1,
                      "--threads " << flags.threads << ": expected >= 1");
  VOLOHM_THROW_UNLESS(flags.trials >= 1,
                      "--trials " << flags.trials << ": expected >= 1");
  VOLOHM_THROW_UNLESS(!flags.resume || !flags.out.empty(),
                      "--resume needs --out DIR");
  compare::CompareManifest manifest;
  const bool movingai = !flags.movingai.map.empty() ||
                        !flags.movingai.scen.empty() ||
                        flags.suite == "movingai";
  VOLOHM_THROW_UNLESS(
      !movingai || (flags.scenarios.empty() &&
                    (flags.suite.empty() || flags.suite == "movingai")),
      "--map and --scen make the movingai suite; they go with neither "
      "--scenarios nor another --suite");
  manifest.suite = movingai ? "movingai"
                   : flags.scenarios.empty()
                       ? (flags.suite.empty() ? "builtin" : flags.suite)
                       : "scenarios";
  manifest.controllers = !flags.controllers.empty() ? flags.controllers
                         : manifest.suite == "sutton-barto"
                             ? learning::SuttonBartoDefaultAgents()
                             : kNavigationControllers;
  manifest.trials = flags.trials;
  manifest.seed = flags.seed;
  manifest.episodes = flags.episodes;
  manifest.shard = flags.shard;
  const compare::Shard shard = compare::ParseShard(flags.shard);
  SuiteDriver driver = MakeDriver(flags, manifest);
  manifest.scenarios = driver.scenario_ids;
  manifest.settings = driver.settings;
  driver.report = SuiteReport(flags, manifest);
  const std::vector<compare::CompareRun> all =
      compare::RunList(driver.scenario_ids, flags.trials, flags.seed);

  std::unique_ptr<compare::RunStore> store;
  std::vector<nlohmann::json> lines;
  std::set<int> done;
  if (!flags.out.empty()) {
    store =
        std::make_unique<compare::RunStore>(flags.out, manifest, flags.resume);
    for (const nlohmann::json& line : store->finished()) {
      if (done.insert(line["run"].get<int>()).second) lines.push_back(line);
    }
  }
  std::vector<compare::CompareRun> todo;
  for (const compare::CompareRun& run : all) {
    if (shard.Contains(run) && !done.count(run.index)) todo.push_back(run);
  }
  if (!flags.quiet && !done.empty()) {
    std::cerr << "volohm compare: " << done.size() << " run(s) already in "
              << flags.out << "/runs.jsonl, " << todo.size() << " to go\n";
  }
  std::vector<nlohmann::json> fresh(todo.size());
  {
    core::Progress progress("compare", static_cast<long>(todo.size()),
                            !flags.quiet);
    core::ParallelFor(static_cast<int>(todo.size()), flags.threads, [&](int i) {
      fresh[i] = driver.run(todo[i]);
      if (store) store->Append(fresh[i]);
      progress.Tick();
    });
  }
  lines.insert(lines.end(), fresh.begin(), fresh.end());
  driver.report(lines);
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
  cmd->add_option("--suite", flags->suite,
                  "builtin (every built-in navigation scenario; the default), "
                  "sutton-barto (the blocking and shortcut mazes, step-wise, "
                  "cumulative reward) or movingai (see --map)");
  cmd->add_option("--map", flags->movingai.map,
                  "a Moving AI .map: the movingai suite, with --scen");
  cmd->add_option("--scen", flags->movingai.scen, "the .scen of --map's map");
  cmd->add_option("--problems", flags->movingai.problems,
                  "movingai: problems spread over the .scen, an obstacle "
                  "dropped on each one's A* route")
      ->capture_default_str();
  cmd->add_option("--cell-size", flags->movingai.cell_size,
                  "movingai: map cells per abstract cell side")
      ->capture_default_str();
  cmd->add_option("--scenarios", flags->scenarios,
                  "comma-separated builtin:NAME entries, scenario files or "
                  "globs (quote them), instead of a suite");
  cmd->add_option("--controllers", flags->controllers,
                  std::string("comma-separated: planner, hybrid[:RULE], and "
                              "learners by rule: fixed, random, volitional, "
                              "volitional-local, vdbe, ph-reset, dyna-q, "
                              "dyna-q-plus (default ") +
                      kNavigationControllers + "; sutton-barto: " +
                      learning::SuttonBartoDefaultAgents() + ")");
  cmd->add_option("--trials", flags->trials, "seeds per scenario")
      ->capture_default_str();
  cmd->add_option("--seed", flags->seed, "the sweep's seed")
      ->capture_default_str();
  cmd->add_option("--threads", flags->threads,
                  "runs in parallel (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--episodes", flags->episodes,
                  "post-event episode budget (0: each scenario's)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", flags->shard,
                  "K/N: run only the K-th of N disjoint slices of the runs")
      ->capture_default_str();
  cmd->add_option("--merge", flags->merge,
                  "DIR...: combine the run stores of shards into --out")
      ->expected(1, -1);
  cmd->add_option("--data-dir", flags->data_dir,
                  "where ../shared/data lies (builtin:geb079 reads it)")
      ->capture_default_str();
  cmd->add_option("--config", flags->config,
                  "navigation suites: a `volohm navigate --config` file "
                  "(rewards, planner limits, every rule's keys); its seed, "
                  "episodes and controllers give way to this command's flags")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", flags->out,
                  "directory for manifest.json, runs.jsonl (appended as runs "
                  "finish), summary.json, report.md and the plots");
  cmd->add_flag("--resume", flags->resume,
                "skip the runs already in --out's runs.jsonl");
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [flags] { return RunCompare(*flags); };
}

}  // namespace volohm::apps
