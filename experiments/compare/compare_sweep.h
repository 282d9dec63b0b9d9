// `volohm compare` as one library call: the sweep of a suite's runs
// (scenarios x trials), run on several threads, kept in a run store when
// given a directory (resumable, shardable), and summed up; and the merge of
// the stores of a sweep's shards into one.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "experiments/compare/compare_store.h"
#include "experiments/compare/compare_summary.h"
#include "experiments/compare/movingai_suite.h"
#include "experiments/compare/sutton_barto_suite.h"

namespace volohm::compare {

// The controllers of a navigation suite when none are chosen.
constexpr const char* kNavigationControllers =
    "planner,dstar,hybrid,fixed,volitional";
// The same for the drones suite: D* Lite plans on the ground's cells.
constexpr const char* kFlightControllers = "planner,hybrid,fixed,volitional";

// A stated bound on the runs a sweep asks for: seeds per scenario.
inline constexpr int kMaxCompareTrials = 10000;

struct SweepOptions {
  // builtin (the default), sutton-barto or movingai; the movingai suite also
  // follows from `movingai.map` or `.scen`.
  std::string suite;
  // Comma-separated builtin:NAME entries, files or globs instead of a suite.
  std::string scenarios;
  std::string controllers;  // empty: the suite's default
  int trials = 20;          // seeds per scenario
  uint64_t seed = 1;
  int threads = 1;   // results do not depend on it
  int episodes = 0;  // post-event budget; 0: each scenario's
  std::string shard = "1/1";
  MovingAiSuiteOptions movingai;  // its seed is the sweep's
  std::string config;  // navigation suites: a `navigate --config` file
  // Navigation suites: none, flag or cells (NotifyLevel); empty: the
  // config's, else cells.
  std::string notify;
  std::string data_dir = core::DefaultDataDir();
  // The run store (manifest.json, runs.jsonl); empty: none.
  std::string out;
  bool resume = false;  // keep the runs already in `out`
  bool force = false;   // start again without them
  EarlierRuns earlier_runs() const {
    return resume  ? EarlierRuns::kResume
           : force ? EarlierRuns::kReplace
                   : EarlierRuns::kRefuse;
  }
  // The checks that need no file; throws InputError naming the option.
  void Validate() const;
};

// What a sweep's lines sum up to: the navigation summary, or the mazes' for
// the sutton-barto suite.
struct SweepSummary {
  CompareManifest manifest;
  std::vector<nlohmann::json> lines;  // one per run summed up
  size_t expected_runs = 0;           // the sweep's whole run list
  std::optional<CompareSummary> navigation;
  std::optional<SuttonBartoSummary> mazes;
  // The text report of whichever summary it holds.
  std::string FormatReport() const;
  // Its summary.json (SweepSummaryJson of the summary and the manifest).
  nlohmann::json ToJson() const;
};

// A sweep's summary.json: its suite's summary with the command, the sweep's
// config (the manifest), the output schema and the version.
nlohmann::json SweepSummaryJson(nlohmann::json suite_summary,
                                const nlohmann::json& config);

struct SweepHooks {
  // Once, before the first run: the runs to go and those the store had.
  std::function<void(long todo, long resumed)> start;
  // After every run, from the thread that ran it.
  std::function<void()> run_finished;
};

// Checks everything before anything is written, then runs the shard's runs
// not yet in the store and sums up every finished one.
SweepSummary RunSweep(const SweepOptions& options,
                      const SweepHooks& hooks = {});

// Combines the run stores of one sweep's shards (`dirs`) into a store in
// `out`. Throws InputError naming a directory that holds another sweep, or
// `out` when it holds runs and `earlier` is not kReplace.
SweepSummary MergeSweeps(const std::vector<std::string>& dirs,
                         const std::string& out,
                         EarlierRuns earlier = EarlierRuns::kRefuse);

}  // namespace volohm::compare
