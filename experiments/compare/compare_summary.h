// The statistics of `volohm compare`: per controller over every run of a
// suite, and pairwise comparisons against the volitional learner and the
// planners (OMPL's and D* Lite). A run that did not recover counts at its
// censoring time (the simulated seconds it ran after the change) in the
// medians, IQMs and Mann-Whitney tests, which makes them lower bounds for it;
// the log-rank test and the Kaplan-Meier curves treat it as censored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/statistics.h"
#include "experiments/compare/compare_runs.h"

namespace volohm::compare {

struct ControllerStats {
  std::string name;
  int n = 0;
  int recovered = 0;
  double time_median = NAN;  // simulated seconds, censored at post_time
  double time_iqm = NAN;
  core::Interval time_iqm_ci95;
  bool learner = false;          // episodes apply
  double episodes_median = NAN;  // censored at the budget + 1
  double episodes_iqm = NAN;
  double hazards_mean = NAN;
  double path_ratio_median = NAN;  // recovered runs: path / optimum
  // Runs that reached the goal after the change: metres driven over the
  // optimum from where the robot stood (NavControllerResult::goal_distance).
  int reached_goal = 0;
  double goal_ratio_median = NAN;
  double compute_ms_median = NAN;
  // Change detection over the runs (navigation/change_attribution.h).
  int changes = 0;            // true map changes made
  int detected = 0;           // of them, detected
  int changes_in_range = 0;   // changes the robot came within range of
  int detected_in_range = 0;  // of them, detected
  int true_events = 0;        // Om events after the change that saw it
  int events = 0;             // every Om event
  int false_alarms_before = 0;
  long scans_before = 0;  // scans of the static world
  double latency_median = NAN;
  double precision() const {
    return events > 0 ? double(true_events) / events : NAN;
  }
  double recall() const {
    return changes > 0 ? double(detected) / changes : NAN;
  }
  double recall_in_range() const {
    return changes_in_range > 0 ? double(detected_in_range) / changes_in_range
                                : NAN;
  }
  // False alarms per 1,000 scans of the static world.
  double false_alarm_rate() const {
    return scans_before > 0 ? 1000.0 * false_alarms_before / scans_before : NAN;
  }
  core::CensoredSample times;       // for the curves and the log-rank test
  std::vector<double> time_values;  // censored ones at their post_time
};

// Pooled over the scenarios but stratified by them: Van Elteren's rank-sum
// test and the stratified log-rank test (core/statistics.h), so that a
// controller is not credited with a scenario's being easy.
struct ControllerComparison {
  std::string controller;
  std::string against;
  double van_elteren_p = NAN;
  // P(controller recovers sooner than `against`) over pairs of runs of one
  // scenario, ties halved.
  double probability_of_improvement = NAN;
  double log_rank_p = NAN;
};

struct ScenarioStats {
  std::string id;
  int runs = 0;
  std::vector<ControllerStats> controllers;  // in the order asked for
};

struct CompareSummary {
  std::string suite;
  int runs = 0;
  std::vector<ControllerStats> controllers;  // pooled, in the order asked for
  std::vector<ScenarioStats> scenarios;      // in the order first run
  // Pooled per stratum (SuiteScenario::stratum: near, mid, far, then others
  // as first run), when the suite has strata; `id` is the stratum.
  std::vector<ScenarioStats> strata;
  std::vector<ControllerComparison> comparisons;
};

// `records` may come in any order; the result depends on their contents only.
CompareSummary SummarizeCompare(
    const std::string& suite,
    const std::vector<navigation::NavController>& controllers,
    std::vector<RunRecord> records, uint64_t seed);

// suite, runs, controllers.<name>.{n, recovered, recovery_time.{median, iqm,
// ci95}, recovery_episodes.{median, iqm}, hazards.{mean},
// path_ratio.{median}, goal_ratio.{median, n}, detection.{...},
// compute_ms.{median}} (compute_ms the only wall-clock figure), the same per
// scenario under scenarios.<id> and per stratum under strata.<name>, and
// comparisons[].
nlohmann::json CompareSummaryToJson(const CompareSummary& summary);

// The recovery tables (per scenario, then pooled), change detection and
// the comparisons, for the terminal.
std::string FormatCompareReport(const CompareSummary& summary);

}  // namespace volohm::compare
