#include "experiments/compare/compare_sweep.h"

#include <algorithm>
#include <map>
#include <memory>
#include <set>

#include "core/check.h"
#include "core/parallel.h"
#include "core/split.h"
#include "core/version.h"
#include "learning/agent_factory.h"
#include "navigation/navigation_config.h"

namespace volohm::compare {
namespace {

constexpr const char* kMazes = "sutton-barto";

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

// Sums up `lines` as the manifest's suite does.
SweepSummary Summarize(const CompareManifest& manifest,
                       std::vector<nlohmann::json> lines) {
  SweepSummary summary;
  summary.manifest = manifest;
  summary.expected_runs = manifest.scenarios.size() * manifest.trials;
  if (manifest.suite == kMazes) {
    summary.mazes =
        SummarizeSuttonBarto(lines, MazeAgents(manifest.controllers));
  } else {
    std::vector<RunRecord> records;
    for (const nlohmann::json& line : lines) {
      records.push_back(RunRecordFromJson(line, "runs.jsonl"));
    }
    summary.navigation = SummarizeCompare(
        manifest.suite, navigation::ParseNavControllers(manifest.controllers),
        records, manifest.seed);
  }
  summary.lines = std::move(lines);
  return summary;
}

// What differs between suites: their scenarios, how a run runs, and the
// settings the manifest records.
struct Suite {
  std::vector<std::string> scenario_ids;
  std::function<nlohmann::json(const CompareRun&)> run;
  nlohmann::json settings;  // null for the mazes
};

Suite MazeSuite(const SweepOptions& options, const CompareManifest& manifest) {
  VOLOHM_THROW_UNLESS(options.config.empty(),
                      "--config does not apply to the sutton-barto suite, "
                      "which runs the settings of learning/sutton_barto.h");
  const std::vector<std::string> agents = MazeAgents(manifest.controllers);
  const std::vector<learning::SuttonBartoMaze> mazes =
      learning::SuttonBartoMazes();
  Suite suite;
  for (const auto& m : mazes) suite.scenario_ids.push_back(m.name);
  suite.run = [mazes, agents](const CompareRun& run) {
    return RunSuttonBarto(run.index, mazes[run.scenario], run.trial, run.seed,
                          agents);
  };
  return suite;
}

Suite NavigationSuite(const SweepOptions& options,
                      const CompareManifest& manifest) {
  // The cheap checks (controllers, --config) before the scenarios load.
  const auto controllers =
      navigation::ParseNavControllers(manifest.controllers);
  navigation::NavOptions settings;
  if (!options.config.empty()) {
    navigation::LoadNavConfig(options.config, settings);
  }
  settings.episodes = options.episodes;
  if (!options.notify.empty()) {
    const auto notify =
        core::ValueNamed(options.notify, navigation::NotifyLevelNames());
    VOLOHM_THROW_UNLESS(notify, "notify = '" << options.notify
                                             << "'; expected none, flag or "
                                                "cells");
    settings.notify = *notify;
  }
  MovingAiSuiteOptions movingai = options.movingai;
  movingai.seed = manifest.seed;
  const auto scenarios = std::make_shared<std::vector<SuiteScenario>>(
      manifest.suite == "movingai" ? MovingAiScenarios(movingai)
      : options.scenarios.empty()
          ? SuiteScenarios(manifest.suite, options.data_dir)
          : ScenarioList(core::SplitCommaList(options.scenarios),
                         options.data_dir));
  // Every scenario's checks (its memory estimate included) before the run
  // store is written: a refused sweep leaves nothing behind.
  for (const SuiteScenario& s : *scenarios) {
    RequireRunnable(s,
                    CompareRunOptions(s, controllers, settings, manifest.seed));
  }
  Suite suite;
  for (const auto& s : *scenarios) suite.scenario_ids.push_back(s.id);
  suite.settings = navigation::NavConfigToJson(settings);
  suite.run = [scenarios, controllers, settings](const CompareRun& run) {
    return RunRecordToJson(
        RunCompareRun(run, (*scenarios)[run.scenario], controllers, settings));
  };
  return suite;
}

bool IsMovingAi(const SweepOptions& o) {
  return !o.movingai.map.empty() || !o.movingai.scen.empty() ||
         o.suite == "movingai";
}

// The manifest's keys that follow from the options alone.
CompareManifest ManifestOf(const SweepOptions& o) {
  CompareManifest manifest;
  manifest.suite = IsMovingAi(o)          ? "movingai"
                   : !o.scenarios.empty() ? "scenarios"
                   : o.suite.empty()      ? "builtin"
                                          : o.suite;
  manifest.controllers = !o.controllers.empty() ? o.controllers
                         : manifest.suite == kMazes
                             ? learning::SuttonBartoDefaultAgents()
                         : manifest.suite == "drones" ? kFlightControllers
                                                      : kNavigationControllers;
  manifest.trials = o.trials;
  manifest.seed = o.seed;
  manifest.episodes = o.episodes;
  manifest.shard = o.shard;
  return manifest;
}

// A stored run's index, checked to lie in a sweep of `total` runs.
int RunIndexIn(const nlohmann::json& line, size_t total,
               const std::string& source) {
  const int64_t index = line["run"].get<int64_t>();
  VOLOHM_THROW_UNLESS(index >= 0 && static_cast<uint64_t>(index) < total,
                      source << ": a line holds run " << index
                             << "; the sweep has runs 0 to " << total - 1);
  return static_cast<int>(index);
}

}  // namespace

void SweepOptions::Validate() const {
  VOLOHM_THROW_UNLESS(suite.empty() || scenarios.empty(),
                      "--suite and --scenarios exclude each other");
  VOLOHM_THROW_UNLESS(threads >= 1,
                      "--threads " << threads << ": expected >= 1");
  VOLOHM_THROW_UNLESS(
      trials >= 1 && trials <= kMaxCompareTrials,
      "--trials " << trials << ": expected 1 to " << kMaxCompareTrials);
  VOLOHM_THROW_UNLESS(!resume || !out.empty(), "--resume needs --out DIR");
  VOLOHM_THROW_UNLESS(!resume || !force,
                      "--resume keeps the runs in --out and --force discards "
                      "them; expected one of them");
  VOLOHM_THROW_UNLESS(
      !IsMovingAi(*this) ||
          (scenarios.empty() && (suite.empty() || suite == "movingai")),
      "--map and --scen make the movingai suite; they go with neither "
      "--scenarios nor another --suite");
}

nlohmann::json SweepSummaryJson(nlohmann::json suite_summary,
                                const nlohmann::json& config) {
  suite_summary["command"] = "compare";
  suite_summary["config"] = config;
  suite_summary["schema"] = core::kOutputSchema;
  suite_summary["version"] = core::Version();
  return suite_summary;
}

nlohmann::json SweepSummary::ToJson() const {
  return SweepSummaryJson(mazes ? SuttonBartoSummaryToJson(*mazes)
                                : CompareSummaryToJson(*navigation),
                          manifest.ToJson());
}

std::string SweepSummary::FormatReport() const {
  return mazes ? FormatSuttonBartoReport(*mazes)
               : FormatCompareReport(*navigation);
}

SweepSummary RunSweep(const SweepOptions& options, const SweepHooks& hooks) {
  options.Validate();
  CompareManifest manifest = ManifestOf(options);
  const Shard shard = ParseShard(options.shard);
  const Suite suite = manifest.suite == kMazes
                          ? MazeSuite(options, manifest)
                          : NavigationSuite(options, manifest);
  manifest.scenarios = suite.scenario_ids;
  manifest.settings = suite.settings;

  std::unique_ptr<RunStore> store;
  std::vector<nlohmann::json> lines;
  std::set<int> done;
  if (!options.out.empty()) {
    store = std::make_unique<RunStore>(options.out, manifest,
                                       options.earlier_runs());
    const size_t total = manifest.scenarios.size() * manifest.trials;
    for (const nlohmann::json& line : store->finished()) {
      const int index = RunIndexIn(line, total, options.out + "/runs.jsonl");
      if (done.insert(index).second) lines.push_back(line);
    }
  }
  std::vector<CompareRun> todo;
  for (const CompareRun& run :
       RunList(suite.scenario_ids, options.trials, options.seed)) {
    if (shard.Contains(run) && !done.count(run.index)) todo.push_back(run);
  }
  if (hooks.start) {
    hooks.start(static_cast<long>(todo.size()), static_cast<long>(done.size()));
  }
  std::vector<nlohmann::json> fresh(todo.size());
  core::ParallelFor(static_cast<int>(todo.size()), options.threads, [&](int i) {
    fresh[i] = suite.run(todo[i]);
    if (store) store->Append(fresh[i]);
    if (hooks.run_finished) hooks.run_finished();
  });
  lines.insert(lines.end(), fresh.begin(), fresh.end());
  return Summarize(manifest, std::move(lines));
}

SweepSummary MergeSweeps(const std::vector<std::string>& dirs,
                         const std::string& out, EarlierRuns earlier) {
  VOLOHM_THROW_UNLESS(!dirs.empty(), "--merge needs at least one DIR");
  VOLOHM_THROW_UNLESS(!out.empty(), "--merge needs --out DIR");
  CompareManifest manifest = CompareManifest::Load(dirs[0]);
  std::map<int, nlohmann::json> lines;
  for (const std::string& dir : dirs) {
    VOLOHM_THROW_UNLESS(CompareManifest::Load(dir).SameSweep(manifest),
                        dir << "/manifest.json is another sweep than "
                            << dirs[0] << "/manifest.json");
    const size_t total = manifest.scenarios.size() * manifest.trials;
    for (nlohmann::json& line : ReadRunLines(dir + "/runs.jsonl")) {
      const int index = RunIndexIn(line, total, dir + "/runs.jsonl");
      lines.emplace(index, std::move(line));
    }
  }
  manifest.shard = "1/1";
  // The summary's checks (its controllers) before the store is written.
  if (manifest.suite == kMazes) {
    MazeAgents(manifest.controllers);
  } else {
    navigation::ParseNavControllers(manifest.controllers);
  }
  RunStore store(out, manifest, earlier);
  std::vector<nlohmann::json> merged;
  for (auto& [index, line] : lines) {
    store.Append(line);
    merged.push_back(line);
  }
  return Summarize(manifest, std::move(merged));
}

}  // namespace volohm::compare
