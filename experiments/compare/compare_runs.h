// `volohm compare` as library calls: the suites of scenarios, the list of
// runs (scenario x trial, each with its own seed), one run of every
// controller on one scenario and seed, and its record as one JSON line.
// A run is the unit of resuming and sharding: its seed depends on the
// scenario's id and the trial alone, never on the order or thread it runs in.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "navigation/flight_scenario.h"
#include "navigation/run_navigation.h"
#include "navigation/scenario.h"

namespace volohm::compare {

struct SuiteScenario {
  std::string id;  // "builtin:warehouse", or the file's path
  navigation::NavScenario scenario;
  // A group the summary also pools by (the movingai suite's: where on the
  // route the change lies, near, mid or far); empty for none.
  std::string stratum;
  // A flight scenario (builtin:drone-forest, ...): run by RunFlight, and
  // `scenario` is not read.
  std::optional<navigation::FlightScenario> flight;
};

// "builtin" (every built-in ground scenario), "drones" (the flight
// built-ins) and "sutton-barto" (the mazes of learning/sutton_barto.h).
std::vector<std::string> KnownSuiteNames();
// A navigation suite's scenarios. Throws InputError naming the suite and
// the known ones.
std::vector<SuiteScenario> SuiteScenarios(const std::string& suite,
                                          const std::string& data_dir);
// "builtin:NAME" or scenario files; a `*` or `?` in an entry is a glob over
// files (sorted). Throws InputError for an entry that matches nothing.
std::vector<SuiteScenario> ScenarioList(const std::vector<std::string>& specs,
                                        const std::string& data_dir);

struct CompareRun {
  int index = 0;     // position in the whole run list
  int scenario = 0;  // index into the suite's scenarios
  int trial = 0;
  uint64_t seed = 0;
};

// Scenarios x trials, scenario-major, seeds derived from `seed`, the
// scenario's id and the trial.
std::vector<CompareRun> RunList(const std::vector<std::string>& scenario_ids,
                                int trials, uint64_t seed);

// `--shard K/N`: runs whose index % N == K - 1.
struct Shard {
  int k = 1;
  int n = 1;
  bool Contains(const CompareRun& run) const { return run.index % n == k - 1; }
};
// Throws InputError unless "K/N" with 1 <= K <= N.
Shard ParseShard(const std::string& text);

// What one controller did in one run (NavControllerResult's figures).
struct ControllerOutcome {
  std::string name;
  bool recovered = false;
  double recovery_time = NAN;  // simulated seconds
  double post_time = NAN;      // the censoring time when not recovered
  int recovery_episodes = -1;  // learners; -1 when not recovered or planner
  int episode_budget = 0;      // learners: post-change episodes allowed
  int hazards = 0;
  long collisions = 0;
  double path_length = NAN;
  double optimal_length = NAN;
  double goal_distance = NAN;  // metres from the change to the goal
  double goal_optimum = NAN;
  double compute_ms = 0;
  // Change detection (navigation::NavDetection) and the Om events' count.
  int changes = 0;
  int detected = 0;
  bool in_range = false;
  double detection_latency = NAN;
  int repeats = 0;
  int true_events = 0;  // Om events that saw the change
  int false_alarms_before = 0;
  int false_alarms_after = 0;
  long scans_before = 0;
};

struct RunRecord {
  CompareRun run;
  std::string scenario_id;
  std::string stratum;  // the scenario's (SuiteScenario::stratum)
  std::vector<ControllerOutcome> controllers;
};

// The navigation options of one run of `scenario` (for a flight scenario,
// its settings: FlightOptions::settings).
navigation::NavOptions CompareRunOptions(
    const SuiteScenario& scenario,
    const std::vector<navigation::NavController>& controllers,
    const navigation::NavOptions& settings, uint64_t seed);

// Throws InputError when `scenario` cannot run with `options` (its
// CompareRunOptions): settings and memory on the ground
// (NavOptions::Validate), FlightOptions::Validate in flight, and a route
// from the start to the goal (RequireFeasible, RequireFlyable). A sweep
// (compare's, tune's) checks every scenario so before it writes anything.
void RequireRunnable(const SuiteScenario& scenario,
                     const navigation::NavOptions& options);

// Runs every controller on the run's scenario and seed, with `settings`'s
// agent, rewards, planner limits and post-change budget (episodes > 0
// overrides the scenario's); its scenario, controllers and seed are the
// run's.
RunRecord RunCompareRun(
    const CompareRun& run, const SuiteScenario& scenario,
    const std::vector<navigation::NavController>& controllers,
    const navigation::NavOptions& settings);

nlohmann::json RunRecordToJson(const RunRecord& record);
// Throws InputError (naming `source`) on a line that is not a record.
RunRecord RunRecordFromJson(const nlohmann::json& json,
                            const std::string& source);

}  // namespace volohm::compare
