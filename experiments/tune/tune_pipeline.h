// `volohm tune` as one library call: the data (a fresh sweep of decay rates,
// or earlier runs' logs), the decay fits and the response surface, the
// exhaustive grid search beside it, and the held-out validation of the
// default, tuned, grid-best and entropy-matched rates.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/data_dir.h"
#include "experiments/tune/tune_summary.h"

namespace volohm::tune {

// Stated bounds on the work a number asks for.
inline constexpr int kMaxTuneTrials = 10000;  // per rate, and per arm
inline constexpr int kMaxGridSearchRates = 1000;

struct TuneOptions {
  // Exactly one source: earlier replicate, navigate or compare output
  // directories, or `sweep`.
  std::vector<std::string> from;
  bool sweep = false;
  // Navigation scenarios for the sweep (builtin:NAME or files,
  // comma-separated); empty: FrozenLake.
  std::string scenario;
  // The sweep's settings; unset means the default, and setting one without
  // `sweep` is an error (the logs give them).
  std::optional<std::string> map;     // FrozenLake map; default 4x4
  std::optional<std::string> grid;    // LOW:HIGH:N or a comma list
  std::optional<int> trials;          // per rate; default 30 or 4
  std::optional<int> grid_search;     // fine-grid rates; 0: none
  std::optional<std::string> config;  // replicate's or navigate's keys
  std::string agent = "volitional";   // or volitional-local
  uint64_t seed = 1;  // the validation derives its held-out seed
  int validate = 0;   // held-out trials per arm; 0: none
  // The default arm's rate, in the logged decay's units; unset: the paper's
  // (factor 0.95, -ln 0.95 = 0.0513 per episode; for the additive decay,
  // VolitionalOptions' rate).
  std::optional<double> default_rate;
  std::string model = "inverse-linear";  // or log-quadratic
  int threads = 1;                       // results do not depend on it
  std::string data_dir = core::DefaultDataDir();

  // Throws InputError naming the option and what was expected. The default
  // is not valid: it names no source (neither `from` nor `sweep`).
  void Validate() const;
};

struct TuneHooks {
  // At the start of each phase that runs trials ("sweep", "grid search",
  // "validation"): its name and its number of runs.
  std::function<void(const std::string& phase, long runs)> phase;
  // After every run, from the thread that ran it.
  std::function<void()> run_finished;
};

// The grid when `grid` is unset: seven log-spaced rates over two decades.
constexpr const char* kDefaultTuneGrid = "0.005:0.5:7";

// Runs the whole pipeline; `invocation` in the outcome is the options as
// resolved (the trials and grid-search size that ran).
TuneOutcome RunTune(const TuneOptions& options, const TuneHooks& hooks = {});

}  // namespace volohm::tune
