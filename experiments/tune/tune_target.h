// What `volohm tune` runs itself: the experiment whose volitional decay rate
// is tuned (replicate's FrozenLake, or navigation scenarios), run at a given
// rate for a given number of trials; the rate sweep; and the held-out
// validation of the default, tuned and grid-best rates.
//
// Every rate runs the same trial seeds, so the comparison between rates is
// paired. The validation uses the base seed DeriveSeed(seed, "tune",
// "validate", 0), disjoint from the sweep's.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiments/compare/compare_runs.h"
#include "experiments/replicate/replicate_options.h"
#include "experiments/replicate/replicate_summary.h"
#include "experiments/tune/tune_data.h"
#include "navigation/run_navigation.h"

namespace volohm::tune {

using Tick = std::function<void()>;

// Whether a sweep keeps each run's post-event traces (the fits need them;
// a grid search, only the runs' costs).
enum class Traces { kKeep, kDrop };

struct TuneTarget {
  std::string kind;   // "replicate" or "navigate"
  std::string label;  // "FrozenLake 4x4", "builtin:warehouse", ...
  std::string agent;  // the rule being tuned
  learning::VolitionalDecay decay = learning::VolitionalDecay::kMultiplicative;
  double default_rate = 0;  // lambda of the base configuration
  nlohmann::json config;    // the base configuration (the command's keys)
  // Runs `trials` trials of `agent` at decay rate `rate` from base seed
  // `seed`, calling `tick` once per trial (possibly from several threads);
  // traces are kept when `traces` is true. The result does not depend on the
  // thread count.
  std::function<TuneData(double rate, uint64_t seed, int trials, Traces traces,
                         const Tick& tick)>
      run;
  // The traces of a learner with no spike (the fixed-epsilon agent), whose
  // policy-entropy decay measures how fast the learner itself settles: the
  // entropy-matched rate. Empty when the target has none (navigation logs no
  // policy entropy).
  std::function<std::vector<TuneTrace>(uint64_t seed, int trials,
                                       const Tick& tick)>
      reference;
};

// FrozenLake with `base`'s settings (its agents, trials and seed are
// replaced).
TuneTarget FrozenLakeTarget(const replicate::ReplicateOptions& base,
                            const std::string& agent);
// Navigation, on the ground or in flight: trial i runs scenarios[i % size]
// with base's settings and the seed DeriveSeed(seed, "tune", that
// scenario's id, i). The controller is the plain learner of `agent`; the
// cost is its post-event episodes to recovery, the budget when censored.
TuneTarget NavigationTarget(
    const navigation::NavOptions& base,
    const std::vector<compare::SuiteScenario>& scenarios,
    const std::string& agent, int threads);
// The target that produced logs read by ReadTuneData, rebuilt from their
// configuration (and, for navigate and compare logs, their scenarios, looked
// up with `data_dir`). Throws InputError when a scenario cannot be found.
TuneTarget TargetOfLogs(const TuneData& data, const std::string& data_dir,
                        int threads);

// `options` with the volitional decay rate lambda (factor = exp(-lambda) for
// the multiplicative decay, rate = lambda for the exponential one).
void SetDecayRate(double lambda, learning::VolitionalOptions& options);

// n rates spaced evenly in log between low and high (n >= 2, 0 < low < high).
std::vector<double> LogSpacedRates(double low, double high, int n);

// Parses "LOW:HIGH:N" (log-spaced) or a comma list of rates "0.02,0.05,0.1".
// Throws InputError naming `flag` and what was expected.
std::vector<double> ParseRateGrid(const std::string& text,
                                  const std::string& flag);

// The target at every rate (trials each, the same seeds), merged.
TuneData RunRateSweep(const TuneTarget& target,
                      const std::vector<double>& rates, uint64_t seed,
                      int trials, Traces traces, const Tick& tick = {});

struct ValidationArm {
  std::string name;  // default, tuned, grid-best
  double rate = 0;
  std::vector<TuneRun> runs;
  replicate::EpisodesSummary summary;
};

struct Validation {
  uint64_t seed = 0;  // the held-out base seed
  int trials = 0;
  std::vector<ValidationArm> arms;
  std::vector<replicate::Comparison>
      comparisons;  // tuned (a) against each other arm (b)
  // tuned against default: "better", "equal" or "worse" (Mann-Whitney p <
  // 0.05, and the direction of P(tuned needs fewer episodes)).
  std::string verdict;
};

// Runs every arm (name, rate) on the held-out seeds. An arm named "tuned"
// must be among them.
Validation RunValidation(
    const TuneTarget& target,
    const std::vector<std::pair<std::string, double>>& arms,
    uint64_t sweep_seed, int trials, const Tick& tick = {});

}  // namespace volohm::tune
