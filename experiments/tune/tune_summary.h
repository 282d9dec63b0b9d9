// What `volohm tune` found, as tuned.json, summary.json and the terminal
// report.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/tune/tune_analysis.h"
#include "experiments/tune/tune_target.h"

namespace volohm::tune {

// The exhaustive comparison: a finer grid over the same range, same trials.
struct GridSearch {
  bool ran = false;                  // false: the logged grid itself stands in
  std::vector<SurfaceGroup> groups;  // the fine grid's rates and mean costs
  GridBest best;
  int fit_evaluations = 0;  // runs behind the surface fit
  // The fine-grid rate nearest the fitted optimum (in log) and its mean cost.
  double rate_near_fitted = 0;
  double cost_near_fitted = 0;
};

struct TuneOutcome {
  std::string target;  // what ran or was logged: "FrozenLake 4x4", ...
  TuneData data;
  TuneAnalysis analysis;
  GridSearch grid_search;
  std::optional<Validation> validation;
  // The default arm: the paper's factor 0.95 (its rate for the decay
  // logged), unless TuneOptions::default_rate sets it.
  double default_rate = 0;
  double tuned_rate = 0;  // the surface's optimum over the swept range
  // Whether the tuned rate can be recommended (JudgeRecommendation()), and if
  // not, why.
  bool recommended = false;
  std::string caveat;
  nlohmann::json invocation;  // the options that ran, as resolved
  double wall_seconds = 0;
};

// Whether `outcome`'s tuned rate can be recommended: the surface placed its
// optimum (inside the swept range, with a 95% interval inside it too) and
// the held-out check, when it ran, found the tuned rate better than the
// default. Sets `recommended` and `caveat` (why not; empty when it can).
void JudgeRecommendation(TuneOutcome& outcome);

// The fine grid's summary: groups by rate (unfitted), best, nearest rate.
GridSearch SummarizeGridSearch(const TuneData& fine, const SurfaceFit& fitted);

// tuned.json: the volitional decay (and its tuned factor or rate) only, so
// that each command keeps its own other settings. `volohm replicate
// --config`, `navigate --config` and `compare --config` accept it as it is.
nlohmann::json TunedConfigJson(const TuneOutcome& outcome);

// summary.json: command, schema, version, `invocation` (the resolved
// options), data, fits[], entropy_rates, surface, grid_search, validation,
// tuned.
nlohmann::json TuneSummaryToJson(const TuneOutcome& outcome);

// The terminal report (also the body of report.md).
std::string FormatTuneReport(const TuneOutcome& outcome);

}  // namespace volohm::tune
