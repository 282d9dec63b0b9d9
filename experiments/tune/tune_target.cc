#include "experiments/tune/tune_target.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/check.h"
#include "core/decimal.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "core/split.h"
#include "experiments/compare/compare_runs.h"
#include "experiments/replicate/replicate_config.h"
#include "navigation/navigation_config.h"
#include "navigation/run_flight.h"

namespace volohm::tune {
namespace {

constexpr double kAlpha = 0.05;
constexpr int kBootstrapResamples = 2000;

double ParseRate(const std::string& text, const std::string& flag) {
  const std::optional<double> v = core::ParseDecimalReal(text);
  VOLOHM_THROW_UNLESS(
      v && *v > 0,
      flag << ": '" << text << "' is not a decay rate; expected a number > 0");
  return *v;
}

std::string RateLabel(double rate) {
  std::ostringstream s;
  s << "rate " << rate;
  return s.str();
}

core::CensoredSample SampleOf(const std::vector<TuneRun>& runs) {
  core::CensoredSample s;
  for (const TuneRun& r : runs) {
    s.time.push_back(r.cost);
    s.observed.push_back(!r.censored);
  }
  return s;
}

}  // namespace

TuneTarget FrozenLakeTarget(const replicate::ReplicateOptions& base,
                            const std::string& agent) {
  base.Validate();
  TuneTarget t;
  t.kind = "replicate";
  t.label = "FrozenLake " + base.map;
  t.agent = agent;
  t.decay = base.agent.volitional.decay;
  t.default_rate = DecayRateOf(base.agent.volitional);
  t.config = replicate::ConfigToJson(base);
  t.run = [base, agent](double rate, uint64_t seed, int trials, Traces traces,
                        const Tick& tick) {
    replicate::ReplicateOptions o = base;
    o.agents = {agent};
    o.seed = seed;
    o.trials = trials;
    o.keep_traces = traces == Traces::kKeep;
    SetDecayRate(rate, o.agent.volitional);
    TuneData data;
    AppendReplicate(replicate::RunReplicate(o, tick), agent, rate,
                    RateLabel(rate), data);
    return data;
  };
  t.reference = [base](uint64_t seed, int trials, const Tick& tick) {
    replicate::ReplicateOptions o = base;
    o.agents = {"fixed"};
    o.seed = seed;
    o.trials = trials;
    o.keep_traces = true;
    TuneData data;
    AppendReplicate(replicate::RunReplicate(o, tick), "fixed", 0, "reference",
                    data);
    return data.traces;
  };
  return t;
}

namespace {

// One tune run and its post-event returns from a learner's result, on the
// ground or in flight.
template <typename ControllerResult>
void RecordLearnerRun(const ControllerResult& c, int budget, double rate,
                      const std::string& source, const std::string& agent,
                      Traces traces, TuneRun& run, TuneTrace& trace) {
  run = {source, rate,
         c.recovered ? static_cast<double>(c.recovery_episodes)
                     : static_cast<double>(budget),
         !c.recovered};
  if (traces == Traces::kDrop) return;
  trace.source = source;
  trace.agent = agent;
  for (const navigation::NavEpisodeRecord& e : c.episodes) {
    if (e.post_event) trace.returns.push_back(e.episode_return);
  }
}

}  // namespace

TuneTarget NavigationTarget(
    const navigation::NavOptions& base,
    const std::vector<compare::SuiteScenario>& scenarios,
    const std::string& agent, int threads) {
  VOLOHM_THROW_UNLESS(!scenarios.empty(), "tune needs at least one scenario");
  base.ValidateSettings();
  const std::vector<navigation::NavController> learner =
      navigation::ParseNavControllers("learner:" + agent);
  for (const compare::SuiteScenario& s : scenarios) {
    compare::RequireRunnable(
        s, compare::CompareRunOptions(s, learner, base, base.seed));
  }
  TuneTarget t;
  t.kind = "navigate";
  t.agent = agent;
  for (const compare::SuiteScenario& s : scenarios) {
    t.label += (t.label.empty() ? "" : ", ") + s.id;
  }
  t.decay = base.agent.volitional.decay;
  t.default_rate = DecayRateOf(base.agent.volitional);
  t.config = navigation::NavConfigToJson(base);
  t.run = [base, scenarios, agent, learner, threads](double rate, uint64_t seed,
                                                     int trials, Traces traces,
                                                     const Tick& tick) {
    std::vector<TuneRun> runs(trials);
    std::vector<TuneTrace> trace(trials);
    core::ParallelFor(trials, threads, [&](int i) {
      const compare::SuiteScenario& scenario = scenarios[i % scenarios.size()];
      navigation::NavOptions o = base;
      o.controllers = learner;
      o.seed = core::DeriveSeed(seed, "tune", scenario.id, i);
      SetDecayRate(rate, o.agent.volitional);
      const std::string source =
          RateLabel(rate) + ": " + scenario.id + " trial " + std::to_string(i);
      if (scenario.flight) {
        navigation::FlightOptions flight;
        flight.scenario = *scenario.flight;
        flight.settings = o;
        RecordLearnerRun(navigation::RunFlight(flight).controllers.front(),
                         flight.EpisodeBudget(), rate, source, agent, traces,
                         runs[i], trace[i]);
      } else {
        o.scenario = scenario.scenario;
        o.scenario.spec = scenario.id;
        RecordLearnerRun(navigation::RunNavigation(o).controllers.front(),
                         o.EpisodeBudget(), rate, source, agent, traces,
                         runs[i], trace[i]);
      }
      if (tick) tick();
    });
    TuneData data;
    data.runs = std::move(runs);
    if (traces == Traces::kKeep) data.traces = std::move(trace);
    return data;
  };
  return t;
}

TuneTarget TargetOfLogs(const TuneData& data, const std::string& data_dir,
                        int threads) {
  if (data.kind == "replicate") {
    replicate::ReplicateOptions options;
    replicate::ApplyReplicateConfig(data.config.dump(), data.sources.front(),
                                    options);
    options.threads = threads;
    return FrozenLakeTarget(options, data.agent);
  }
  navigation::NavOptions options;
  navigation::ApplyNavConfig(data.config.dump(), data.sources.front(), options);
  std::vector<std::string> specs = data.scenarios;
  std::sort(specs.begin(), specs.end());
  specs.erase(std::unique(specs.begin(), specs.end()), specs.end());
  return NavigationTarget(options, compare::ScenarioList(specs, data_dir),
                          data.agent, threads);
}

void SetDecayRate(double lambda, learning::VolitionalOptions& options) {
  if (options.decay == learning::VolitionalDecay::kMultiplicative) {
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
    const std::optional<uint64_t> count = core::ParseDecimalCount(n);
    VOLOHM_THROW_UNLESS(
        count && *count >= 4 && *count <= 1000,
        flag << ": '" << text << "': expected LOW:HIGH:N with 4 <= N <= 1000");
    const double lo = ParseRate(low, flag), hi = ParseRate(high, flag);
    VOLOHM_THROW_UNLESS(hi > lo,
                        flag << ": '" << text << "': expected LOW < HIGH");
    return LogSpacedRates(lo, hi, static_cast<int>(*count));
  }
  std::vector<double> rates;
  for (const std::string& item : core::SplitCommaList(text)) {
    rates.push_back(ParseRate(item, flag));
  }
  std::sort(rates.begin(), rates.end());
  rates.erase(std::unique(rates.begin(), rates.end()), rates.end());
  VOLOHM_THROW_UNLESS(
      rates.size() >= 4,
      flag << ": '" << text << "': a surface needs at least 4 distinct rates");
  return rates;
}

TuneData RunRateSweep(const TuneTarget& target,
                      const std::vector<double>& rates, uint64_t seed,
                      int trials, Traces traces, const Tick& tick) {
  TuneData data;
  data.kind = target.kind;
  data.agent = target.agent;
  data.decay = target.decay;
  data.config = target.config;
  data.base_rate = target.default_rate;
  for (const double rate : rates) {
    TuneData at = target.run(rate, seed, trials, traces, tick);
    for (auto& t : at.traces) data.traces.push_back(std::move(t));
    for (auto& r : at.runs) data.runs.push_back(std::move(r));
    data.sources.push_back(target.label + " " + RateLabel(rate));
  }
  return data;
}

Validation RunValidation(
    const TuneTarget& target,
    const std::vector<std::pair<std::string, double>>& arms,
    uint64_t sweep_seed, int trials, const Tick& tick) {
  VOLOHM_THROW_UNLESS(trials >= 2,
                      "--validate needs at least 2 held-out trials per arm, "
                      "got "
                          << trials);
  Validation v;
  v.seed = core::DeriveSeed(sweep_seed, "tune", "validate", 0);
  v.trials = trials;
  for (const auto& [name, rate] : arms) {
    ValidationArm arm;
    arm.name = name;
    arm.rate = rate;
    // The same seeds for every arm: the arms are paired.
    arm.runs = target.run(rate, v.seed, trials, Traces::kDrop, tick).runs;
    core::Rng rng(core::DeriveSeed(v.seed, "tune-bootstrap", name, 0));
    arm.summary = replicate::SummarizeEpisodeCounts(SampleOf(arm.runs),
                                                    kBootstrapResamples, rng);
    v.arms.push_back(std::move(arm));
  }
  const auto tuned =
      std::find_if(v.arms.begin(), v.arms.end(),
                   [](const auto& a) { return a.name == "tuned"; });
  VOLOHM_DEMAND(tuned != v.arms.end());
  v.verdict = "equal";
  for (const ValidationArm& arm : v.arms) {
    if (arm.name == "tuned") continue;
    replicate::Comparison c = replicate::CompareEpisodeCounts(
        SampleOf(tuned->runs), SampleOf(arm.runs));
    c.a = "tuned";
    c.b = arm.name;
    if (arm.name == "default" && c.mann_whitney.p < kAlpha) {
      v.verdict = c.mann_whitney.prob_a_less > 0.5 ? "better" : "worse";
    }
    v.comparisons.push_back(c);
  }
  return v;
}

}  // namespace volohm::tune
