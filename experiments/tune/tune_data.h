// What `volohm tune` fits: the post-event traces and the recovery costs of a
// volitional learner, read from the outputs of earlier `replicate`,
// `navigate` and `compare` runs, or taken from a sweep's results.
//
// The swept meta-parameter is the decay rate of the volitional rule, lambda:
// per episode for the multiplicative decay (factor = exp(-lambda)), per step
// for the exponential one (its `rate`). Logs of the two decays cannot share a
// surface.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/replicate/replicate_experiment.h"
#include "learning/volitional_rule.h"

namespace volohm::tune {

// One post-event trace: index i is post-event episode i + 1.
struct TuneTrace {
  std::string source;  // "DIR: agent trial 3"
  std::string agent;
  std::vector<double> entropy;  // policy entropy, bits; empty when not logged
  std::vector<double> returns;
};

// One run's recovery cost at one decay rate.
struct TuneRun {
  std::string source;
  double rate = 0;  // lambda
  double cost = 0;  // post-event episodes to recovery; the budget if censored
  bool censored = false;
};

struct TuneData {
  std::string kind;   // replicate, navigate or compare (the first input's)
  std::string agent;  // the rule whose runs enter the surface
  learning::VolitionalDecay decay = learning::VolitionalDecay::kMultiplicative;
  double base_rate = 0;  // lambda of `config`: the default the tuning beats
  // The first input's `config` block (replicate, navigate) or its settings
  // (compare): the base of tuned.json and of the validation runs.
  nlohmann::json config;
  std::vector<std::string> sources;
  // navigate and compare logs: the scenarios they ran (builtin:NAME or paths).
  std::vector<std::string> scenarios;
  std::vector<TuneTrace> traces;  // every agent's
  std::vector<TuneRun> runs;      // `agent`'s only
};

// lambda of a volitional configuration: -ln(factor) or rate.
double DecayRateOf(const learning::VolitionalOptions& options);
// The name of lambda for `decay`: "per-episode decay rate -ln(factor)" or
// "per-step decay rate".
const char* DecayRateName(learning::VolitionalDecay decay);

// Reads every directory (a replicate, navigate or compare output) and merges
// them. Throws InputError naming the file when a directory is none of them,
// its schema is not core::kOutputSchema, a value is missing or not finite, or
// the directories mix decays.
TuneData ReadTuneData(const std::vector<std::string>& dirs,
                      const std::string& agent);

// The traces and runs of a finished replicate run (a sweep's at decay rate
// `rate`), tagged with `source`. Runs are those of `agent`.
void AppendReplicate(const replicate::ReplicateResult& result,
                     const std::string& agent, double rate,
                     const std::string& source, TuneData& data);

}  // namespace volohm::tune
