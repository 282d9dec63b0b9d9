#include "experiments/compare/compare_runs.h"

#include <glob.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/json_file.h"
#include "core/rng.h"
#include "core/split.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/run_flight.h"
#include "navigation/scenario_preview.h"

namespace volohm::compare {
namespace {

double NumberOr(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? NAN : it->get<double>();
}

std::vector<std::string> Glob(const std::string& pattern) {
  glob_t found{};
  std::vector<std::string> paths;
  if (glob(pattern.c_str(), 0, nullptr, &found) == 0) {
    for (size_t i = 0; i < found.gl_pathc; ++i)
      paths.push_back(found.gl_pathv[i]);
  }
  globfree(&found);
  std::sort(paths.begin(), paths.end());
  return paths;
}

}  // namespace

std::vector<std::string> KnownSuiteNames() {
  return {"builtin", "drones", "movingai", "sutton-barto"};
}

std::vector<SuiteScenario> SuiteScenarios(const std::string& suite,
                                          const std::string& data_dir) {
  if (suite == "builtin") {
    std::vector<std::string> specs;
    for (const std::string& name : navigation::BuiltinScenarioNames()) {
      specs.push_back("builtin:" + name);
    }
    return ScenarioList(specs, data_dir);
  }
  if (suite == "drones") {
    std::vector<std::string> specs;
    for (const std::string& name : navigation::FlightScenarioNames()) {
      specs.push_back("builtin:" + name);
    }
    return ScenarioList(specs, data_dir);
  }
  std::string known;
  for (const std::string& name : KnownSuiteNames()) known += " " + name;
  VOLOHM_THROW_UNLESS(
      false, "unknown suite '" << suite << "'; expected one of:" << known);
  return {};
}

std::vector<SuiteScenario> ScenarioList(const std::vector<std::string>& specs,
                                        const std::string& data_dir) {
  std::vector<SuiteScenario> scenarios;
  for (const std::string& spec : specs) {
    if (navigation::IsFlightScenario(spec)) {
      SuiteScenario flight;
      flight.id = spec;
      flight.flight = navigation::ResolveFlightScenario(spec, data_dir);
      scenarios.push_back(std::move(flight));
      continue;
    }
    if (spec.find_first_of("*?[") == std::string::npos) {
      scenarios.push_back({spec, navigation::ResolveScenario(spec, data_dir),
                           "", std::nullopt});
      continue;
    }
    const std::vector<std::string> paths = Glob(spec);
    VOLOHM_THROW_UNLESS(!paths.empty(),
                        "scenario pattern '" << spec << "' matches no file");
    for (const std::string& path : paths) {
      if (navigation::IsFlightScenarioFile(path)) {
        SuiteScenario flight;
        flight.id = path;
        flight.flight = navigation::ResolveFlightScenario(path, data_dir);
        scenarios.push_back(std::move(flight));
        continue;
      }
      scenarios.push_back(
          {path, navigation::LoadScenarioFile(path), "", std::nullopt});
    }
  }
  VOLOHM_THROW_UNLESS(!scenarios.empty(), "no scenario chosen");
  return scenarios;
}

std::vector<CompareRun> RunList(const std::vector<std::string>& scenario_ids,
                                int trials, uint64_t seed) {
  VOLOHM_THROW_UNLESS(trials >= 1, "trials = " << trials << ", expected >= 1");
  std::vector<CompareRun> runs;
  for (int s = 0; s < static_cast<int>(scenario_ids.size()); ++s) {
    for (int t = 0; t < trials; ++t) {
      CompareRun run;
      run.index = static_cast<int>(runs.size());
      run.scenario = s;
      run.trial = t;
      run.seed = core::DeriveSeed(seed, "compare", scenario_ids[s],
                                  static_cast<uint64_t>(t));
      runs.push_back(run);
    }
  }
  return runs;
}

Shard ParseShard(const std::string& text) {
  Shard shard;
  char slash = 0;
  std::istringstream in(text);
  const bool parsed = static_cast<bool>(in >> shard.k >> slash >> shard.n) &&
                      slash == '/' && in.peek() == EOF;
  VOLOHM_THROW_UNLESS(
      parsed && shard.n >= 1 && shard.k >= 1 && shard.k <= shard.n,
      "--shard '" << text << "': expected K/N with 1 <= K <= N, as 1/4");
  return shard;
}

navigation::NavOptions CompareRunOptions(
    const SuiteScenario& scenario,
    const std::vector<navigation::NavController>& controllers,
    const navigation::NavOptions& settings, uint64_t seed) {
  navigation::NavOptions options = settings;
  if (!scenario.flight) options.scenario = scenario.scenario;
  options.controllers = controllers;
  options.seed = seed;
  return options;
}

void RequireRunnable(const SuiteScenario& scenario,
                     const navigation::NavOptions& options) {
  if (scenario.flight) {
    navigation::FlightOptions flight;
    flight.scenario = *scenario.flight;
    flight.settings = options;
    flight.Validate();
    navigation::RequireFlyable(flight.scenario);
    return;
  }
  options.Validate();
  navigation::RequireFeasible(scenario.scenario);
}

namespace {

// The figures a ground and a flight controller's results share.
template <class Result>
ControllerOutcome OutcomeOf(const Result& c, int budget) {
  ControllerOutcome o;
  o.name = c.controller.name;
  o.recovered = c.recovered;
  o.recovery_time = c.recovery_time;
  o.post_time = c.post_time;
  o.recovery_episodes = c.recovery_episodes;
  o.episode_budget = !c.controller.learns() ? 0 : budget;
  o.hazards = c.hazards;
  o.collisions = c.collisions;
  o.path_length = c.path_length;
  o.optimal_length = c.optimal_length;
  o.compute_ms = c.compute_ms;
  return o;
}

// A flight scenario's run (navigation/run_flight.h), in the same record. A
// flight's events are one change whose detection is an Om event near it; the
// ground's other detection figures (range, repeats by change) are not kept.
RunRecord RunFlightRun(const CompareRun& run, const SuiteScenario& scenario,
                       const navigation::NavOptions& settings) {
  navigation::FlightOptions options;
  options.scenario = *scenario.flight;
  options.settings = settings;
  const navigation::FlightResult result = navigation::RunFlight(options);
  RunRecord record;
  record.run = run;
  record.scenario_id = scenario.id;
  record.stratum = scenario.stratum;
  const int budget = options.EpisodeBudget();
  for (const navigation::FlightControllerResult& c : result.controllers) {
    ControllerOutcome o = OutcomeOf(c, budget);
    o.changes = std::isfinite(c.change_time) ? 1 : 0;
    o.detected = c.detections > 0 ? 1 : 0;
    o.in_range = true;
    o.detection_latency = c.detection_latency;
    o.repeats = std::max(0, c.detections - 1);
    o.true_events = c.detections;
    o.false_alarms_before = c.false_alarms_before;
    o.false_alarms_after = c.false_alarms_after;
    o.scans_before = c.scans_before;
    record.controllers.push_back(o);
  }
  return record;
}

}  // namespace

RunRecord RunCompareRun(
    const CompareRun& run, const SuiteScenario& scenario,
    const std::vector<navigation::NavController>& controllers,
    const navigation::NavOptions& settings) {
  const navigation::NavOptions options =
      CompareRunOptions(scenario, controllers, settings, run.seed);
  if (scenario.flight) return RunFlightRun(run, scenario, options);
  const navigation::NavResult result = navigation::RunNavigation(options);
  RunRecord record;
  record.run = run;
  record.scenario_id = scenario.id;
  record.stratum = scenario.stratum;
  const int budget = options.EpisodeBudget();
  for (const navigation::NavControllerResult& c : result.controllers) {
    ControllerOutcome o = OutcomeOf(c, budget);
    o.goal_distance = c.goal_distance;
    o.goal_optimum = c.goal_optimum;
    o.changes = c.detection.changes;
    o.detected = c.detection.detected;
    o.in_range = c.detection.in_range;
    o.detection_latency = c.detection.latency;
    o.repeats = c.detection.repeats;
    o.true_events = c.detection.true_events;
    o.false_alarms_before = c.detection.false_alarms_before;
    o.false_alarms_after = c.detection.false_alarms_after;
    o.scans_before = c.detection.scans_before;
    record.controllers.push_back(o);
  }
  return record;
}

nlohmann::json RunRecordToJson(const RunRecord& r) {
  nlohmann::json controllers = nlohmann::json::object();
  for (const ControllerOutcome& o : r.controllers) {
    controllers[o.name] = {
        {"recovered", o.recovered},
        {"recovery_time", core::JsonNumber(o.recovery_time)},
        {"post_time", core::JsonNumber(o.post_time)},
        {"recovery_episodes", o.recovery_episodes},
        {"episode_budget", o.episode_budget},
        {"hazards", o.hazards},
        {"collisions", o.collisions},
        {"path_length", core::JsonNumber(o.path_length)},
        {"optimal_length", core::JsonNumber(o.optimal_length)},
        {"goal_distance", core::JsonNumber(o.goal_distance)},
        {"goal_optimum", core::JsonNumber(o.goal_optimum)},
        {"compute_ms", o.compute_ms},
        {"detection",
         {{"changes", o.changes},
          {"detected", o.detected},
          {"in_range", o.in_range},
          {"latency", core::JsonNumber(o.detection_latency)},
          {"repeats", o.repeats},
          {"true_events", o.true_events},
          {"false_alarms_before", o.false_alarms_before},
          {"false_alarms_after", o.false_alarms_after},
          {"scans_before_change", o.scans_before}}}};
  }
  nlohmann::json json = {{"run", r.run.index},
                         {"scenario", r.scenario_id},
                         {"trial", r.run.trial},
                         {"seed", r.run.seed},
                         {"controllers", controllers}};
  if (!r.stratum.empty()) json["stratum"] = r.stratum;
  return json;
}

RunRecord RunRecordFromJson(const nlohmann::json& j,
                            const std::string& source) {
  try {
    RunRecord r;
    r.run.index = core::JsonInteger<int>(j.at("run"), source + ": run");
    r.run.trial = core::JsonInteger<int>(j.at("trial"), source + ": trial");
    r.run.seed = core::JsonInteger<uint64_t>(j.at("seed"), source + ": seed");
    r.scenario_id = j.at("scenario").get<std::string>();
    if (j.contains("stratum")) r.stratum = j.at("stratum").get<std::string>();
    for (const auto& [name, c] : j.at("controllers").items()) {
      ControllerOutcome o;
      o.name = name;
      o.recovered = c.at("recovered").get<bool>();
      o.recovery_time = NumberOr(c, "recovery_time");
      o.post_time = NumberOr(c, "post_time");
      o.recovery_episodes = core::JsonInteger<int>(
          c.at("recovery_episodes"), source + ": recovery_episodes");
      o.episode_budget = core::JsonInteger<int>(c.at("episode_budget"),
                                                source + ": episode_budget");
      o.hazards = core::JsonInteger<int>(c.at("hazards"), source + ": hazards");
      o.collisions =
          core::JsonInteger<long>(c.at("collisions"), source + ": collisions");
      o.path_length = NumberOr(c, "path_length");
      o.optimal_length = NumberOr(c, "optimal_length");
      o.goal_distance = NumberOr(c, "goal_distance");
      o.goal_optimum = NumberOr(c, "goal_optimum");
      o.compute_ms = c.at("compute_ms").get<double>();
      const auto& d = c.at("detection");
      const auto count = [&](const char* key) {
        return core::JsonInteger<long>(d.at(key), source + ": " + key);
      };
      o.changes = static_cast<int>(count("changes"));
      o.detected = static_cast<int>(count("detected"));
      o.in_range = d.at("in_range").get<bool>();
      o.detection_latency = NumberOr(d, "latency");
      o.repeats = static_cast<int>(count("repeats"));
      o.true_events = static_cast<int>(count("true_events"));
      o.false_alarms_before = static_cast<int>(count("false_alarms_before"));
      o.false_alarms_after = static_cast<int>(count("false_alarms_after"));
      o.scans_before = count("scans_before_change");
      r.controllers.push_back(o);
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    VOLOHM_THROW_UNLESS(false, source << ": not a run record: " << e.what());
  }
  return {};
}

}  // namespace volohm::compare
