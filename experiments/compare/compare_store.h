// Where a `volohm compare` run keeps its work: DIR/manifest.json (what is
// being run: suite, scenarios, controllers, trials, seed, episodes; its
// shard apart) and DIR/runs.jsonl, one finished run per line, appended and
// flushed as each run finishes. A run killed at any point loses at most the
// runs in flight; a torn last line is dropped when the store is reopened.
#pragma once

#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/compare/compare_runs.h"

namespace volohm::compare {

struct CompareManifest {
  std::string suite;
  std::vector<std::string> scenarios;  // ids, in run-list order
  std::string controllers;
  int trials = 0;
  uint64_t seed = 0;
  int episodes = 0;
  std::string shard = "1/1";  // informational: shards of one sweep differ
  // The run settings (NavConfigToJson of --config's options); null when
  // they do not apply (sutton-barto).
  nlohmann::json settings;

  nlohmann::json ToJson() const;
  static CompareManifest FromJson(const nlohmann::json& j,
                                  const std::string& source);
  // DIR/manifest.json; throws InputError naming it when it is missing or
  // not a manifest.
  static CompareManifest Load(const std::string& dir);
  // Everything but the shard.
  bool SameSweep(const CompareManifest& other) const;
};

// The lines of a runs.jsonl, each an object with its run's index under
// "run"; a line that does not parse is an error, except the last, which a
// kill may have torn and which is dropped.
std::vector<nlohmann::json> ReadRunLines(const std::string& path);
// The same lines as navigation records.
std::vector<RunRecord> ReadRunRecords(const std::string& path);

// What a store does with the runs its directory already holds.
enum class EarlierRuns {
  kRefuse,   // throw: the default, as every command's --out
  kResume,   // keep them, when they are the same sweep's (--resume)
  kReplace,  // start again without them (--force)
};

class RunStore {
 public:
  // Creates DIR's manifest and an empty runs.jsonl; or, with kResume, checks
  // that DIR holds the same sweep and keeps its finished runs. Throws
  // InputError, before writing anything, when DIR already holds runs and
  // `earlier` is kRefuse, or holds another sweep and `earlier` is kResume.
  RunStore(const std::string& dir, const CompareManifest& manifest,
           EarlierRuns earlier);

  const std::vector<nlohmann::json>& finished() const { return finished_; }
  // Appends one line and flushes it; safe from several threads. Throws
  // std::runtime_error naming the file when the write fails (a full disk).
  void Append(const nlohmann::json& line);

 private:
  std::mutex mutex_;
  std::string path_;  // of runs.jsonl
  std::ofstream out_;
  std::vector<nlohmann::json> finished_;
};

}  // namespace volohm::compare
