#include "experiments/compare/compare_store.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/json_file.h"
#include "core/text_file.h"
#include "core/version.h"

namespace volohm::compare {

nlohmann::json CompareManifest::ToJson() const {
  return {{"schema", core::kOutputSchema},
          {"suite", suite},
          {"scenarios", scenarios},
          {"controllers", controllers},
          {"trials", trials},
          {"seed", seed},
          {"episodes", episodes},
          {"shard", shard},
          {"settings", settings}};
}

CompareManifest CompareManifest::FromJson(const nlohmann::json& j,
                                          const std::string& source) {
  try {
    CompareManifest m;
    m.suite = j.at("suite").get<std::string>();
    m.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    m.controllers = j.at("controllers").get<std::string>();
    m.trials = core::JsonInteger<int>(j.at("trials"), source + ": trials");
    m.seed = core::JsonInteger<uint64_t>(j.at("seed"), source + ": seed");
    m.episodes =
        core::JsonInteger<int>(j.at("episodes"), source + ": episodes");
    m.shard = j.at("shard").get<std::string>();
    m.settings = j.at("settings");
    return m;
  } catch (const nlohmann::json::exception& e) {
    VOLOHM_THROW_UNLESS(false,
                        source << ": not a compare manifest: " << e.what());
  }
  return {};
}

CompareManifest CompareManifest::Load(const std::string& dir) {
  const std::string path = dir + "/manifest.json";
  return FromJson(core::ParseJsonObject(core::ReadTextFile(path, "manifest"),
                                        path, "manifest"),
                  path);
}

bool CompareManifest::SameSweep(const CompareManifest& o) const {
  return suite == o.suite && scenarios == o.scenarios &&
         controllers == o.controllers && trials == o.trials && seed == o.seed &&
         episodes == o.episodes && settings == o.settings;
}

std::vector<nlohmann::json> ReadRunLines(const std::string& path) {
  std::istringstream in(core::ReadTextFile(path, "runs file"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::vector<nlohmann::json> parsed;
  for (size_t i = 0; i < lines.size(); ++i) {
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    const bool ok = !j.is_discarded() && j.is_object() && j.contains("run") &&
                    j["run"].is_number_integer();
    if (!ok && i + 1 == lines.size()) break;  // torn by a kill
    VOLOHM_THROW_UNLESS(ok, path << ":" << i + 1 << ": not a run line");
    parsed.push_back(std::move(j));
  }
  return parsed;
}

std::vector<RunRecord> ReadRunRecords(const std::string& path) {
  std::vector<RunRecord> records;
  int line = 0;
  for (const nlohmann::json& j : ReadRunLines(path)) {
    records.push_back(
        RunRecordFromJson(j, path + ":" + std::to_string(++line)));
  }
  return records;
}

RunStore::RunStore(const std::string& dir, const CompareManifest& manifest,
                   EarlierRuns earlier) {
  const bool resume = earlier == EarlierRuns::kResume;
  const std::string manifest_path = dir + "/manifest.json";
  const std::string runs_path = dir + "/runs.jsonl";
  const bool has_runs = std::filesystem::exists(runs_path);
  if (resume && has_runs) {
    finished_ = ReadRunLines(runs_path);
    // A run killed while it set the directory up may leave runs.jsonl
    // without a manifest; with no runs in it, there is nothing to check.
    if (std::filesystem::exists(manifest_path)) {
      const CompareManifest old = CompareManifest::Load(dir);
      VOLOHM_THROW_UNLESS(old.SameSweep(manifest),
                          dir << " holds another sweep (" << manifest_path
                              << "); --resume continues the same suite, "
                                 "scenarios, controllers, trials, seed and "
                                 "episodes");
      VOLOHM_THROW_UNLESS(old.shard == manifest.shard,
                          dir << " holds shard " << old.shard
                              << " of this sweep, not " << manifest.shard
                              << "; --resume continues the same shard (--shard "
                              << old.shard << ")");
    } else {
      VOLOHM_THROW_UNLESS(finished_.empty(),
                          runs_path << " holds runs but " << manifest_path
                                    << " is missing, so they cannot be "
                                       "checked against this sweep");
    }
    // Rewrite the file without a torn last line before appending to it.
    std::ostringstream clean;
    for (const nlohmann::json& line : finished_) clean << line.dump() << "\n";
    core::WriteFileAtomically(runs_path, clean.str());
    core::WriteJsonAtomically(manifest_path, manifest.ToJson());
  } else {
    VOLOHM_THROW_UNLESS(!has_runs || earlier == EarlierRuns::kReplace,
                        dir << " already holds runs (" << runs_path
                            << "); pass --resume to continue them, --force to "
                               "start again without them, or choose another "
                               "--out");
    core::EnsureDirectory(dir);
    // The manifest first: runs.jsonl never exists without it.
    core::WriteJsonAtomically(manifest_path, manifest.ToJson());
    core::WriteFileAtomically(runs_path, "");
  }
  path_ = runs_path;
  out_.open(runs_path, std::ios::app);
  VOLOHM_THROW_UNLESS(out_.good(), "cannot append to " << runs_path);
}

void RunStore::Append(const nlohmann::json& line) {
  const std::string text = line.dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << text;
  out_.flush();
  // A full disk: the run is lost, and the sweep stops rather than go on
  // computing what it cannot keep.
  if (!out_.good()) {
    throw std::runtime_error(path_ + ": cannot append a run (disk full?)");
  }
}

}  // namespace volohm::compare
