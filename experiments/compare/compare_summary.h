// The statistics of `volohm compare`: per controller over every run of a
// suite, and pairwise comparisons against the volitional learner and the
// planner. A run that did not recover counts at its censoring time (the
// simulated seconds it ran after the change) in the medians, IQMs and
// Mann-Whitney tests, which makes them lower bounds for it; the log-rank
// test and the Kaplan-Meier curves treat it as censored.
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
  double compute_ms_median = NAN;
  core::CensoredSample times;       // for the curves and the log-rank test
  std::vector<double> time_values;  // censored ones at their post_time
};

struct ControllerComparison {
  std::string controller;
  std::string against;
  double mann_whitney_p = NAN;
  // P(controller recovers sooner than `against`), ties halved.
  double probability_of_improvement = NAN;
  double log_rank_p = NAN;
};

struct CompareSummary {
  std::string suite;
  int runs = 0;
  std::vector<ControllerStats> controllers;  // in the order asked for
  std::vector<ControllerComparison> comparisons;
};

// `records` may come in any order; the result depends on their contents only.
CompareSummary SummarizeCompare(
    const std::string& suite,
    const std::vector<navigation::NavController>& controllers,
    std::vector<RunRecord> records, uint64_t seed);

// The keys of the issue: suite, controllers.<name>.{n, recovered,
// recovery_time.{median, iqm, ci95}, recovery_episodes.{median, iqm},
// hazards.{mean}, path_ratio.{median}}, comparisons[]; and
// controllers.<name>.compute_ms.{median}, the only wall-clock figure.
nlohmann::json CompareSummaryToJson(const CompareSummary& summary);

// The recovery table and the comparisons, for the terminal.
std::string FormatCompareReport(const CompareSummary& summary);

}  // namespace volohm::compare
