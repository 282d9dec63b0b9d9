#include "learning/compare_store.h"

#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/json_file.h"
#include "core/text_file.h"

namespace volohm::learning {

nlohmann::json CompareManifest::ToJson() const {
  return {{"suite", suite},
          {"scenarios", scenarios},
          {"controllers", controllers},
          {"trials", trials},
          {"seed", seed},
          {"episodes", episodes},
          {"shard", shard}};
}

CompareManifest CompareManifest::FromJson(const nlohmann::json& j,
                                          const std::string& source) {
  try {
    CompareManifest m;
    m.suite = j.at("suite").get<std::string>();
    m.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    m.controllers = j.at("controllers").get<std::string>();
    m.trials = j.at("trials").get<int>();
    m.seed = j.at("seed").get<uint64_t>();
    m.episodes = j.at("episodes").get<int>();
    m.shard = j.at("shard").get<std::string>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    VOLOHM_THROW_UNLESS(false,
                        source << ": not a compare manifest: " << e.what());
  }
  return {};
}

bool CompareManifest::SameSweep(const CompareManifest& o) const {
  return suite == o.suite && scenarios == o.scenarios &&
         controllers == o.controllers && trials == o.trials && seed == o.seed &&
         episodes == o.episodes;
}

std::vector<RunRecord> ReadRunRecords(const std::string& path) {
  std::istringstream in(core::ReadTextFile(path, "runs file"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::vector<RunRecord> records;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    if (j.is_discarded()) {
      if (i + 1 == lines.size()) break;  // torn by a kill
      VOLOHM_THROW_UNLESS(false, where << ": not a JSON line");
    }
    records.push_back(RunRecordFromJson(j, where));
  }
  return records;
}

RunStore::RunStore(const std::string& dir, const CompareManifest& manifest,
                   bool resume) {
  const std::string manifest_path = dir + "/manifest.json";
  const std::string runs_path = dir + "/runs.jsonl";
  const bool has_runs = std::filesystem::exists(runs_path);
  if (resume && has_runs) {
    const CompareManifest old = CompareManifest::FromJson(
        nlohmann::json::parse(core::ReadTextFile(manifest_path, "manifest"),
                              nullptr, false),
        manifest_path);
    VOLOHM_THROW_UNLESS(old.SameSweep(manifest),
                        dir << " holds another sweep (" << manifest_path
                            << "); --resume continues the same suite, "
                               "scenarios, controllers, trials, seed and "
                               "episodes");
    finished_ = ReadRunRecords(runs_path);
    // Rewrite the file without a torn last line before appending to it.
    std::ostringstream clean;
    for (const RunRecord& r : finished_) clean << RunRecordToJson(r) << "\n";
    core::WriteFileAtomically(runs_path, clean.str());
  } else {
    VOLOHM_THROW_UNLESS(!has_runs, dir << " already holds runs (" << runs_path
                                       << "); pass --resume to continue "
                                          "them, or choose another --out");
    core::EnsureDirectory(dir);
    core::WriteFileAtomically(runs_path, "");
  }
  core::WriteJsonAtomically(manifest_path, manifest.ToJson());
  out_.open(runs_path, std::ios::app);
  VOLOHM_THROW_UNLESS(out_.good(), "cannot append to " << runs_path);
}

void RunStore::Append(const RunRecord& record) {
  const std::string line = RunRecordToJson(record).dump() + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << line;
  out_.flush();
}

}  // namespace volohm::learning
