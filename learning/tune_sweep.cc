#include "learning/tune_sweep.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/check.h"
#include "core/rng.h"
#include "core/split.h"

namespace volohm::learning {
namespace {

constexpr double kAlpha = 0.05;

double ParseRate(const std::string& text, const std::string& flag) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  VOLOHM_THROW_UNLESS(!text.empty() && end == text.c_str() + text.size() &&
                          std::isfinite(v) && v > 0,
                      flag << ": '" << text
                           << "' is not a decay rate; expected a number > 0");
  return v;
}

ReplicateOptions ForAgent(const ReplicateOptions& base,
                          const std::string& agent) {
  ReplicateOptions o = base;
  o.agents = {agent};
  o.keep_traces = true;
  return o;
}

}  // namespace

void SetDecayRate(double lambda, VolitionalOptions& options) {
  if (options.decay == VolitionalDecay::kMultiplicative) {
    options.factor = std::exp(-lambda);
  } else {
    options.rate = lambda;
  }
}

std::vector<double> LogSpacedRates(double low, double high, int n) {
  VOLOHM_THROW_UNLESS(n >= 2 && low > 0 && high > low,
                      "a log-spaced grid needs n >= 2 and 0 < low < high; got "
                          << low << ":" << high << ":" << n);
  std::vector<double> rates;
  for (int i = 0; i < n; ++i) {
    rates.push_back(low * std::pow(high / low, i / (n - 1.0)));
  }
  return rates;
}

std::vector<double> ParseRateGrid(const std::string& text,
                                  const std::string& flag) {
  if (text.find(':') != std::string::npos) {
    std::istringstream in(text);
    std::string low, high, n;
    std::getline(in, low, ':');
    std::getline(in, high, ':');
    std::getline(in, n);
    char* end = nullptr;
    const long count = std::strtol(n.c_str(), &end, 10);
    VOLOHM_THROW_UNLESS(!n.empty() && end == n.c_str() + n.size() &&
                            count >= 4 && count <= 1000,
                        flag << ": '" << text
                             << "': expected LOW:HIGH:N with 4 <= N <= 1000");
    const double lo = ParseRate(low, flag), hi = ParseRate(high, flag);
    VOLOHM_THROW_UNLESS(hi > lo, flag << ": '" << text
                                      << "': expected LOW < HIGH");
    return LogSpacedRates(lo, hi, static_cast<int>(count));
  }
  std::vector<double> rates;
  for (const std::string& item : core::SplitCommaList(text)) {
    rates.push_back(ParseRate(item, flag));
  }
  VOLOHM_THROW_UNLESS(rates.size() >= 4,
                      flag << ": '" << text
                           << "': a surface needs at least 4 rates");
  return rates;
}

TuneData RunRateSweep(const ReplicateOptions& base, const std::string& agent,
                      const std::vector<double>& rates,
                      const std::function<void()>& on_trial_done) {
  TuneData data;
  data.kind = "replicate";
  data.agent = agent;
  data.decay = base.agent.volitional.decay;
  data.config = ConfigToJson(base);
  for (const double rate : rates) {
    ReplicateOptions o = ForAgent(base, agent);
    SetDecayRate(rate, o.agent.volitional);
    std::ostringstream source;
    source << "sweep rate " << rate;
    AppendReplicate(RunReplicate(o, on_trial_done), agent, source.str(), data);
    data.sources.push_back(source.str());
  }
  return data;
}

Validation RunValidation(const ReplicateOptions& base, const std::string& agent,
                         const std::vector<ValidationArm>& arms, int trials,
                         const std::function<void()>& on_trial_done) {
  VOLOHM_THROW_UNLESS(trials >= 2, "--validate needs at least 2 held-out "
                                   "trials per arm, got "
                                       << trials);
  Validation v;
  v.seed = core::DeriveSeed(base.seed, "tune", "validate", 0);
  v.trials = trials;
  v.arms = arms;
  ReplicateOptions o = ForAgent(base, agent);
  o.seed = v.seed;
  o.trials = trials;
  v.result.options = o;
  v.result.options.agents.clear();
  for (const ValidationArm& arm : arms) {
    ReplicateOptions armed = o;
    SetDecayRate(arm.rate, armed.agent.volitional);
    // The same agent name, hence the same trial seeds: the arms are paired.
    ReplicateResult r = RunReplicate(armed, on_trial_done);
    for (TrialResult& t : r.trials) {
      t.agent = arm.name;
      v.result.trials.push_back(std::move(t));
    }
    v.result.options.agents.push_back(arm.name);
    v.result.wall_seconds += r.wall_seconds;
  }
  v.result.map = LoadReplicateMap(o.map);
  v.summary = Summarize(v.result);
  for (const ValidationArm& arm : arms) {
    if (arm.name == "tuned") continue;
    v.comparisons.push_back(
        CompareAgents(v.result, "tuned", arm.name, o.criterion));
  }
  v.verdict = "equal";
  for (const Comparison& c : v.comparisons) {
    if (c.b != "default") continue;
    if (c.mann_whitney.p < kAlpha) {
      v.verdict = c.mann_whitney.prob_a_less > 0.5 ? "better" : "worse";
    }
  }
  return v;
}

}  // namespace volohm::learning
