#include "apps/compare_command.h"

#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "apps/compare_report.h"
#include "core/atomic_file.h"
#include "core/check.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/text_file.h"
#include "learning/compare_store.h"
#include "learning/compare_summary.h"

namespace volohm::apps {
namespace {

struct CompareFlags {
  std::string suite;
  std::string scenarios;
  std::string controllers = "planner,hybrid,fixed,volitional";
  int trials = 20;
  uint64_t seed = 1;
  int threads = 1;
  int episodes = 0;
  std::string shard = "1/1";
  std::vector<std::string> merge;
  std::string data_dir = "../shared/data";
  std::string out;
  bool resume = false;
  bool quiet = false;
};

std::vector<std::string> SplitList(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

void Report(const CompareFlags& flags,
            const learning::CompareSummary& summary) {
  std::cout << learning::FormatCompareReport(summary);
  if (flags.out.empty()) return;
  const auto files = WriteCompareOutputs(flags.out, summary);
  std::cout << "Wrote " << flags.out << "/runs.jsonl";
  for (const std::string& f : files) std::cout << ", " << f;
  std::cout << "\n";
}

// Combines the run stores of shards into one.
int RunMerge(const CompareFlags& flags) {
  VOLOHM_THROW_UNLESS(!flags.out.empty(), "--merge needs --out DIR");
  learning::CompareManifest manifest;
  std::map<int, learning::RunRecord> runs;
  for (size_t i = 0; i < flags.merge.size(); ++i) {
    const std::string& dir = flags.merge[i];
    const std::string path = dir + "/manifest.json";
    const learning::CompareManifest m = learning::CompareManifest::FromJson(
        nlohmann::json::parse(core::ReadTextFile(path, "manifest"), nullptr,
                              false),
        path);
    if (i == 0) manifest = m;
    VOLOHM_THROW_UNLESS(m.SameSweep(manifest), path << " is another sweep than "
                                                    << flags.merge[0]
                                                    << "/manifest.json");
    for (learning::RunRecord& r :
         learning::ReadRunRecords(dir + "/runs.jsonl")) {
      runs.emplace(r.run.index, std::move(r));
    }
  }
  const int expected =
      static_cast<int>(manifest.scenarios.size()) * manifest.trials;
  manifest.shard = "1/1";
  learning::RunStore store(flags.out, manifest, /*resume=*/false);
  std::vector<learning::RunRecord> records;
  for (auto& [index, record] : runs) {
    store.Append(learning::RunRecordToJson(record));
    records.push_back(record);
  }
  if (static_cast<int>(records.size()) < expected) {
    std::cerr << "volohm compare: " << records.size() << " of " << expected
              << " runs merged; the summary covers those\n";
  }
  Report(flags, learning::SummarizeCompare(
                    manifest.suite,
                    learning::ParseCompareControllers(manifest.controllers),
                    records, manifest.seed));
  return 0;
}

int RunCompare(const CompareFlags& flags) {
  if (!flags.merge.empty()) return RunMerge(flags);
  // Everything is checked before anything is written.
  VOLOHM_THROW_UNLESS(flags.suite.empty() || flags.scenarios.empty(),
                      "--suite and --scenarios exclude each other");
  VOLOHM_THROW_UNLESS(flags.threads >= 1,
                      "--threads " << flags.threads << ": expected >= 1");
  const std::string suite =
      flags.scenarios.empty() ? (flags.suite.empty() ? "builtin" : flags.suite)
                              : "scenarios";
  const std::vector<learning::SuiteScenario> scenarios =
      flags.scenarios.empty()
          ? learning::SuiteScenarios(suite, flags.data_dir)
          : learning::ScenarioList(SplitList(flags.scenarios), flags.data_dir);
  const std::vector<learning::NavController> controllers =
      learning::ParseCompareControllers(flags.controllers);
  const learning::Shard shard = learning::ParseShard(flags.shard);
  const std::vector<learning::CompareRun> all =
      learning::RunList(scenarios, flags.trials, flags.seed);
  VOLOHM_THROW_UNLESS(!flags.resume || !flags.out.empty(),
                      "--resume needs --out DIR");

  learning::CompareManifest manifest;
  manifest.suite = suite;
  for (const auto& s : scenarios) manifest.scenarios.push_back(s.id);
  manifest.controllers = flags.controllers;
  manifest.trials = flags.trials;
  manifest.seed = flags.seed;
  manifest.episodes = flags.episodes;
  manifest.shard = flags.shard;
  std::unique_ptr<learning::RunStore> store;
  std::vector<learning::RunRecord> records;
  std::set<int> done;
  if (!flags.out.empty()) {
    store =
        std::make_unique<learning::RunStore>(flags.out, manifest, flags.resume);
    for (const nlohmann::json& line : store->finished()) {
      learning::RunRecord r =
          learning::RunRecordFromJson(line, flags.out + "/runs.jsonl");
      if (done.insert(r.run.index).second) records.push_back(std::move(r));
    }
  }
  std::vector<learning::CompareRun> todo;
  for (const learning::CompareRun& run : all) {
    if (shard.Contains(run) && !done.count(run.index)) todo.push_back(run);
  }
  if (!flags.quiet && !done.empty()) {
    std::cerr << "volohm compare: " << done.size() << " run(s) already in "
              << flags.out << "/runs.jsonl, " << todo.size() << " to go\n";
  }
  std::vector<learning::RunRecord> fresh(todo.size());
  {
    core::Progress progress("compare", static_cast<long>(todo.size()),
                            !flags.quiet);
    core::ParallelFor(static_cast<int>(todo.size()), flags.threads, [&](int i) {
      const learning::CompareRun& run = todo[i];
      fresh[i] = learning::RunCompareRun(run, scenarios[run.scenario],
                                         controllers, flags.episodes);
      if (store) store->Append(learning::RunRecordToJson(fresh[i]));
      progress.Tick();
    });
  }
  records.insert(records.end(), fresh.begin(), fresh.end());
  Report(flags,
         learning::SummarizeCompare(suite, controllers, records, flags.seed));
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
                  "builtin (every built-in navigation scenario; the default)");
  cmd->add_option("--scenarios", flags->scenarios,
                  "comma-separated builtin:NAME entries, scenario files or "
                  "globs (quote them), instead of a suite");
  cmd->add_option("--controllers", flags->controllers,
                  "comma-separated: planner, hybrid[:RULE], and learners by "
                  "rule: fixed, random, volitional, volitional-local, vdbe, "
                  "ph-reset, dyna-q, dyna-q-plus")
      ->capture_default_str();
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
  cmd->add_option("--out", flags->out,
                  "directory for manifest.json, runs.jsonl (appended as runs "
                  "finish), summary.json, report.md and the plots");
  cmd->add_flag("--resume", flags->resume,
                "skip the runs already in --out's runs.jsonl");
  cmd->add_flag("--quiet", flags->quiet, "no progress line");
  return [flags] { return RunCompare(*flags); };
}

}  // namespace volohm::apps
