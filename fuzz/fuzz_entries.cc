#include "fuzz/fuzz_entries.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/frozen_lake_map.h"
#include "experiments/compare/compare_runs.h"
#include "experiments/compare/compare_store.h"
#include "experiments/replicate/replicate_config.h"
#include "experiments/tune/tune_data.h"
#include "mapping/map_image.h"
#include "mapping/movingai.h"
#include "mapping/world_model.h"
#include "navigation/navigation_config.h"
#include "navigation/scenario.h"

namespace volohm::fuzz {
namespace {

// Runs `parse`, accepting a rejection by InputError only.
template <typename Parse>
void Expect(Parse&& parse) {
  try {
    parse();
  } catch (const core::InputError&) {
  }
}

// A scratch directory of this process (RAM-backed when /dev/shm exists),
// created once rather than on every input.
const std::string& Scratch() {
  static const std::string dir = [] {
    const std::string base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
    const std::string d = base + "/volohm_fuzz_" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

void Write(const std::string& path, std::string_view data) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
}

}  // namespace

void FrozenLakeMap(std::string_view data) {
  Expect([&] { core::ParseFrozenLakeMap(data, "fuzz"); });
}

void MovingAiMap(std::string_view data) {
  Expect([&] { mapping::ParseMovingAiMap(data, "fuzz"); });
}

void MovingAiScenario(std::string_view data) {
  Expect([&] { mapping::ParseMovingAiScenario(data, "fuzz"); });
}

void ScenarioYaml(std::string_view data) {
  Expect(
      [&] { navigation::ParseScenario(std::string(data), "fuzz").Validate(); });
}

void ReplicateConfig(std::string_view data) {
  Expect([&] {
    replicate::ReplicateOptions options;
    replicate::ApplyReplicateConfig(std::string(data), "fuzz", options);
    options.Validate();
  });
}

void NavConfig(std::string_view data) {
  Expect([&] {
    navigation::NavOptions options;
    navigation::ApplyNavConfig(std::string(data), "fuzz", options);
    options.ValidateSettings();
  });
}

void CompareLogs(std::string_view data) {
  const nlohmann::json j = nlohmann::json::parse(data, nullptr, false);
  if (j.is_discarded()) return;
  Expect([&] { compare::CompareManifest::FromJson(j, "fuzz"); });
  Expect([&] { compare::RunRecordFromJson(j, "fuzz"); });
}

void OctreeFile(std::string_view data) {
  const std::string path = Scratch() + "/input.bt";
  Write(path, data);
  Expect([&] { mapping::WorldModel::Load(path); });
}

void MapImage(std::string_view data) {
  Expect([&] { mapping::DecodeMapImage(std::string(data), "image"); });
}

void TuneLogs(std::string_view data) {
  const std::string dir = Scratch() + "/tune";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const char* names[] = {"summary.json", "trials.csv", "episodes.csv"};
  for (const char* name : names) {
    const size_t end = std::min(data.find('\0'), data.size());
    Write(dir + "/" + name, data.substr(0, end));
    data.remove_prefix(std::min(end + 1, data.size()));
  }
  Expect([&] { tune::ReadTuneData({dir}, "volitional"); });
}

const std::vector<NamedEntry>& Entries() {
  static const std::vector<NamedEntry> entries = {
      {"frozen_lake_map", FrozenLakeMap},
      {"movingai_map", MovingAiMap},
      {"movingai_scen", MovingAiScenario},
      {"scenario_yaml", ScenarioYaml},
      {"replicate_config", ReplicateConfig},
      {"nav_config", NavConfig},
      {"compare_logs", CompareLogs},
      {"octree_file", OctreeFile},
      {"map_image", MapImage},
      {"tune_logs", TuneLogs}};
  return entries;
}

Entry FindEntry(const std::string& name) {
  for (const NamedEntry& e : Entries()) {
    if (name == e.name) return e.entry;
  }
  return nullptr;
}

}  // namespace volohm::fuzz
