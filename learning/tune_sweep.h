// The runs `volohm tune` makes itself on FrozenLake (replicate's experiment):
// a sweep of the volitional decay rate, an exhaustive finer grid to compare
// the fitted optimum against, and the held-out validation of default, tuned
// and grid-best rates on seeds no fit saw.
//
// Every rate runs the same trial seeds (those of `base.seed`), so the
// comparison between rates is paired; the validation uses the seed
// DeriveSeed(base.seed, "tune", "validate", 0), disjoint from the sweep's.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "learning/replicate_experiment.h"
#include "learning/replicate_summary.h"
#include "learning/tune_data.h"

namespace volohm::learning {

// `options` with the volitional decay rate lambda (factor = exp(-lambda) for
// the multiplicative decay, rate = lambda for the exponential one).
void SetDecayRate(double lambda, VolitionalOptions& options);

// n rates spaced evenly in log between low and high (n >= 2, 0 < low < high).
std::vector<double> LogSpacedRates(double low, double high, int n);

// Parses "LOW:HIGH:N" (log-spaced) or a comma list of rates "0.02,0.05,0.1".
// Throws InputError naming `flag` and what was expected.
std::vector<double> ParseRateGrid(const std::string& text,
                                  const std::string& flag);

// Runs `agent` at each rate with base's trials and seed; traces kept.
// `on_trial_done` is called once per trial (possibly from several threads).
TuneData RunRateSweep(const ReplicateOptions& base, const std::string& agent,
                      const std::vector<double>& rates,
                      const std::function<void()>& on_trial_done = {});

struct ValidationArm {
  std::string name;  // default, tuned, grid-best
  double rate = 0;
};

struct Validation {
  uint64_t seed = 0;  // the held-out base seed
  int trials = 0;
  std::vector<ValidationArm> arms;
  ReplicateResult result;  // agents named after the arms
  ReplicateSummary summary;
  std::vector<Comparison> comparisons;  // tuned vs each other arm
  // tuned against default: "better", "equal" or "worse" (Mann-Whitney p <
  // 0.05 and the direction of P(tuned needs fewer episodes)).
  std::string verdict;
};

Validation RunValidation(const ReplicateOptions& base, const std::string& agent,
                         const std::vector<ValidationArm>& arms, int trials,
                         const std::function<void()>& on_trial_done = {});

}  // namespace volohm::learning
