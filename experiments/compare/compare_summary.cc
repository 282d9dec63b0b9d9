#include "experiments/compare/compare_summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/json_file.h"
#include "core/rng.h"
#include "core/text_table.h"

namespace volohm::compare {
namespace {

constexpr int kResamples = 2000;

const ControllerOutcome* Find(const RunRecord& r, const std::string& name) {
  for (const ControllerOutcome& o : r.controllers) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

// `stream` names the bootstrap's random stream (the pooled runs', or a
// scenario's).
ControllerStats StatsOf(const navigation::NavController& controller,
                        const std::vector<RunRecord>& records, uint64_t seed,
                        const std::string& stream) {
  ControllerStats s;
  s.name = controller.name;
  s.learner = controller.learns();
  std::vector<double> episodes, hazards, ratios, goal_ratios, compute,
      latencies;
  for (const RunRecord& r : records) {
    const ControllerOutcome* o = Find(r, controller.name);
    VOLOHM_THROW_UNLESS(o != nullptr, "run " << r.run.index << " ("
                                             << r.scenario_id
                                             << ") has no controller '"
                                             << controller.name << "'");
    ++s.n;
    s.recovered += o->recovered;
    const double time = o->recovered ? o->recovery_time : o->post_time;
    if (std::isfinite(time)) {
      s.time_values.push_back(time);
      s.times.time.push_back(time);
      s.times.observed.push_back(o->recovered);
    }
    if (s.learner) {
      episodes.push_back(o->recovered ? o->recovery_episodes
                                      : o->episode_budget + 1);
    }
    hazards.push_back(o->hazards);
    if (o->recovered && o->optimal_length > 0) {
      ratios.push_back(o->path_length / o->optimal_length);
    }
    if (std::isfinite(o->goal_distance) && o->goal_optimum > 0) {
      ++s.reached_goal;
      goal_ratios.push_back(o->goal_distance / o->goal_optimum);
    }
    compute.push_back(o->compute_ms);
    s.changes += o->changes;
    s.detected += o->detected;
    if (o->in_range) {
      s.changes_in_range += o->changes;
      s.detected_in_range += o->detected;
    }
    s.true_events += o->true_events;
    s.events += o->true_events + o->false_alarms_before + o->false_alarms_after;
    s.false_alarms_before += o->false_alarms_before;
    s.scans_before += o->scans_before;
    if (std::isfinite(o->detection_latency)) {
      latencies.push_back(o->detection_latency);
    }
  }
  if (!goal_ratios.empty()) s.goal_ratio_median = core::Median(goal_ratios);
  if (!latencies.empty()) s.latency_median = core::Median(latencies);
  if (!s.time_values.empty()) {
    s.time_median = core::Median(s.time_values);
    s.time_iqm = core::InterquartileMean(s.time_values);
    core::Rng rng(core::DeriveSeed(seed, stream, controller.name, 0));
    s.time_iqm_ci95 = core::BootstrapCi(
        s.time_values, core::InterquartileMeanOfSorted, kResamples, 0.95, rng);
  }
  if (!episodes.empty()) {
    s.episodes_median = core::Median(episodes);
    s.episodes_iqm = core::InterquartileMean(episodes);
  }
  if (!hazards.empty()) s.hazards_mean = core::Mean(hazards);
  if (!ratios.empty()) s.path_ratio_median = core::Median(ratios);
  if (!compute.empty()) s.compute_ms_median = core::Median(compute);
  return s;
}

// Controller `a` against `b`, stratified by scenario.
ControllerComparison Compare(const std::vector<ScenarioStats>& scenarios,
                             size_t a, size_t b) {
  ControllerComparison c;
  c.controller = scenarios.front().controllers[a].name;
  c.against = scenarios.front().controllers[b].name;
  core::Strata<std::vector<double>> times;
  core::Strata<core::CensoredSample> survival;
  for (const ScenarioStats& s : scenarios) {
    const ControllerStats &x = s.controllers[a], &y = s.controllers[b];
    if (x.time_values.empty() || y.time_values.empty()) continue;
    times.push_back({x.time_values, y.time_values});
    survival.push_back({x.times, y.times});
  }
  if (times.empty()) return c;
  const core::MannWhitneyResult rank = core::VanElterenTest(times);
  c.van_elteren_p = rank.p;
  c.probability_of_improvement = rank.prob_a_less;
  c.log_rank_p = core::StratifiedLogRankTest(survival).p;
  return c;
}

// `wall_clock`: with compute_ms, which differs from run to run (the pooled
// stats only).
nlohmann::json StatsToJson(const ControllerStats& s, bool wall_clock) {
  nlohmann::json c = {
      {"n", s.n},
      {"recovered", s.recovered},
      {"recovery_time",
       {{"median", core::JsonNumber(s.time_median)},
        {"iqm", core::JsonNumber(s.time_iqm)},
        {"ci95", std::isfinite(s.time_iqm)
                     ? nlohmann::json{s.time_iqm_ci95.low, s.time_iqm_ci95.high}
                     : nlohmann::json()}}},
      {"hazards", {{"mean", core::JsonNumber(s.hazards_mean)}}},
      {"path_ratio", {{"median", core::JsonNumber(s.path_ratio_median)}}},
      {"goal_ratio",
       {{"median", core::JsonNumber(s.goal_ratio_median)},
        {"n", s.reached_goal}}},
      {"detection",
       {{"changes", s.changes},
        {"detected", s.detected},
        {"recall", core::JsonNumber(s.recall())},
        {"changes_in_range", s.changes_in_range},
        {"recall_in_range", core::JsonNumber(s.recall_in_range())},
        {"events", s.events},
        {"true_events", s.true_events},
        {"precision", core::JsonNumber(s.precision())},
        {"latency_median", core::JsonNumber(s.latency_median)},
        {"false_alarms_before", s.false_alarms_before},
        {"scans_before_change", s.scans_before},
        {"false_alarms_per_1000_scans",
         core::JsonNumber(s.false_alarm_rate())}}}};
  if (wall_clock) {
    c["compute_ms"] = {{"median", core::JsonNumber(s.compute_ms_median)}};
  }
  c["recovery_episodes"] =
      s.learner
          ? nlohmann::json{{"median", core::JsonNumber(s.episodes_median)},
                           {"iqm", core::JsonNumber(s.episodes_iqm)}}
          : nlohmann::json();
  return c;
}

nlohmann::json StatsToJson(const std::vector<ControllerStats>& stats,
                           bool wall_clock) {
  nlohmann::json out = nlohmann::json::object();
  for (const ControllerStats& s : stats) {
    out[s.name] = StatsToJson(s, wall_clock);
  }
  return out;
}

std::string Share(int part, int whole) {
  return std::to_string(part) + "/" + std::to_string(whole);
}

// One row per controller (per scenario and controller when `scenario` is
// given) of the recovery table.
void AddRecoveryRow(core::TextTable& table, const std::string* scenario,
                    const ControllerStats& s) {
  std::vector<std::string> row;
  if (scenario) row.push_back(*scenario);
  row.insert(
      row.end(),
      {s.name, Share(s.recovered, s.n), core::Fixed(s.time_median, 1),
       core::Fixed(s.time_iqm, 1),
       s.learner ? core::Fixed(s.episodes_median, 1) : "-",
       core::Fixed(s.hazards_mean, 2), core::Fixed(s.goal_ratio_median, 2),
       s.changes > 0 ? Share(s.detected, s.changes) : "-",
       core::Fixed(s.latency_median, 1),
       std::to_string(s.false_alarms_before)});
  table.AddRow(row);
}

}  // namespace

CompareSummary SummarizeCompare(
    const std::string& suite,
    const std::vector<navigation::NavController>& controllers,
    std::vector<RunRecord> records, uint64_t seed) {
  std::sort(records.begin(), records.end(),
            [](const RunRecord& a, const RunRecord& b) {
              return a.run.index < b.run.index;
            });
  CompareSummary summary;
  summary.suite = suite;
  summary.runs = static_cast<int>(records.size());
  for (const navigation::NavController& c : controllers) {
    summary.controllers.push_back(StatsOf(c, records, seed, "compare-ci"));
  }
  // The runs whose `field` is `value`, per controller.
  const auto pool = [&](std::string RunRecord::*field, const std::string& value,
                        const std::string& stream) {
    ScenarioStats group;
    group.id = value;
    std::vector<RunRecord> runs;
    for (const RunRecord& r : records) {
      if (r.*field == value) runs.push_back(r);
    }
    group.runs = static_cast<int>(runs.size());
    for (const navigation::NavController& c : controllers) {
      group.controllers.push_back(StatsOf(c, runs, seed, stream));
    }
    return group;
  };
  // The values of `field`, `first` ahead (those that occur), then the rest
  // as first run; an empty one is no group.
  const auto values = [&](std::string RunRecord::*field,
                          std::vector<std::string> first) {
    std::vector<std::string> found;
    for (const std::string& v : first) {
      for (const RunRecord& r : records) {
        if (r.*field == v) {
          found.push_back(v);
          break;
        }
      }
    }
    for (const RunRecord& r : records) {
      if (!(r.*field).empty() &&
          std::find(found.begin(), found.end(), r.*field) == found.end()) {
        found.push_back(r.*field);
      }
    }
    return found;
  };
  for (const std::string& id : values(&RunRecord::scenario_id, {})) {
    summary.scenarios.push_back(
        pool(&RunRecord::scenario_id, id, "compare-ci:" + id));
  }
  for (const std::string& name :
       values(&RunRecord::stratum, {"near", "mid", "far"})) {
    summary.strata.push_back(
        pool(&RunRecord::stratum, name, "compare-ci:stratum:" + name));
  }
  if (summary.scenarios.empty()) return summary;
  // Each controller against the volitional learner and the two planners;
  // a pair of references once.
  const std::vector<std::string> references = {"volitional", "planner",
                                               "dstar"};
  for (size_t k = 0; k < references.size(); ++k) {
    for (size_t r = 0; r < controllers.size(); ++r) {
      if (controllers[r].name != references[k]) continue;
      for (size_t c = 0; c < controllers.size(); ++c) {
        const auto earlier = references.begin() + k;
        if (c == r || std::find(references.begin(), earlier,
                                controllers[c].name) != earlier) {
          continue;
        }
        summary.comparisons.push_back(Compare(summary.scenarios, c, r));
      }
    }
  }
  return summary;
}

nlohmann::json CompareSummaryToJson(const CompareSummary& summary) {
  nlohmann::json scenarios = nlohmann::json::object();
  for (const ScenarioStats& s : summary.scenarios) {
    scenarios[s.id] = {{"runs", s.runs},
                       {"controllers", StatsToJson(s.controllers, false)}};
  }
  nlohmann::json strata = nlohmann::json::object();
  for (const ScenarioStats& s : summary.strata) {
    strata[s.id] = {{"runs", s.runs},
                    {"controllers", StatsToJson(s.controllers, false)}};
  }
  nlohmann::json comparisons = nlohmann::json::array();
  for (const ControllerComparison& c : summary.comparisons) {
    comparisons.push_back({{"controller", c.controller},
                           {"against", c.against},
                           {"stratified_by", "scenario"},
                           {"van_elteren_p", core::JsonNumber(c.van_elteren_p)},
                           {"probability_of_improvement",
                            core::JsonNumber(c.probability_of_improvement)},
                           {"log_rank_p", core::JsonNumber(c.log_rank_p)}});
  }
  return {{"suite", summary.suite},
          {"runs", summary.runs},
          {"controllers", StatsToJson(summary.controllers, true)},
          {"scenarios", scenarios},
          {"strata", strata},
          {"comparisons", comparisons}};
}

std::string FormatCompareReport(const CompareSummary& summary) {
  std::ostringstream out;
  out << "suite " << summary.suite << ": " << summary.runs << " run(s)\n\n";
  const std::vector<std::string> columns = {
      "controller", "recovered",  "median s", "IQM s",     "episodes",
      "hazards",    "driven/opt", "detected", "latency s", "false alarms"};
  // A recovery table of `groups`, each row headed by its group's id.
  const auto grouped = [&](const char* heading,
                           const std::vector<ScenarioStats>& groups) {
    std::vector<std::string> headed = {heading};
    headed.insert(headed.end(), columns.begin(), columns.end());
    core::TextTable table(headed);
    for (const ScenarioStats& s : groups) {
      for (const ControllerStats& c : s.controllers) {
        AddRecoveryRow(table, &s.id, c);
      }
    }
    return table.Render();
  };
  if (summary.scenarios.size() > 1) {
    out << "per scenario\n" << grouped("scenario", summary.scenarios) << "\n";
  }
  if (!summary.strata.empty()) {
    out << "per stratum (where on the route ahead of the planners the "
           "change lies: near, mid, far)\n"
        << grouped("change at", summary.strata) << "\n";
  }
  if (summary.scenarios.size() > 1) out << "all scenarios\n";
  core::TextTable pooled(columns);
  for (const ControllerStats& s : summary.controllers) {
    AddRecoveryRow(pooled, nullptr, s);
  }
  out << pooled.Render();
  out << "\nchange detection (Om events against the true change)\n";
  core::TextTable detection({"controller", "precision", "recall",
                             "recall in range", "latency s",
                             "false alarms / 1000 static scans"});
  for (const ControllerStats& s : summary.controllers) {
    detection.AddRow(
        {s.name,
         core::Fixed(s.precision(), 2) + " (" + Share(s.true_events, s.events) +
             ")",
         core::Fixed(s.recall(), 2) + " (" + Share(s.detected, s.changes) + ")",
         core::Fixed(s.recall_in_range(), 2) + " (" +
             Share(s.detected_in_range, s.changes_in_range) + ")",
         core::Fixed(s.latency_median, 1),
         core::Fixed(s.false_alarm_rate(), 2) + " (" +
             std::to_string(s.false_alarms_before) + " in " +
             std::to_string(s.scans_before) + ")"});
  }
  out << detection.Render();
  if (!summary.comparisons.empty()) {
    out << "\ncomparisons, stratified by scenario\n";
    core::TextTable pairs(
        {"controller", "against", "Van Elteren p", "P(sooner)", "log-rank p"});
    for (const ControllerComparison& c : summary.comparisons) {
      pairs.AddRow({c.controller, c.against,
                    core::FormatPValue(c.van_elteren_p),
                    core::Fixed(c.probability_of_improvement, 2),
                    core::FormatPValue(c.log_rank_p)});
    }
    out << pairs.Render();
  }
  out << "\nTimes are simulated seconds from the true change to recovery, on "
         "one clock for every controller; a run that did not recover counts "
         "at the time it ran (a lower bound), except in the log-rank test, "
         "where it is censored. Episodes: learners, censored at the budget "
         "+ 1. driven/opt: metres driven from the change to the goal over the "
         "optimum from where the robot stood, in its own motions (learners: "
         "their neighbours; OMPL's planners: any-angle; dstar: its "
         "neighbours), median over runs that "
         "reached the goal. Detection: precision is the share of Om events "
         "that saw the true change; recall the share of changes detected (in "
         "range: of those the robot came within the lidar's range of); false "
         "alarms before the change, in the static world. Comparisons pair "
         "runs of one scenario only (Van Elteren's test, the stratified "
         "log-rank test).\n";
  return out.str();
}

}  // namespace volohm::compare
