#include "experiments/tune/tune_pipeline.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/check.h"
#include "core/split.h"
#include "experiments/compare/compare_runs.h"
#include "experiments/replicate/replicate_config.h"
#include "navigation/navigation_config.h"

namespace volohm::tune {
namespace {

constexpr int kFrozenLakeTrials = 30;
constexpr int kNavigationTrials = 4;
constexpr int kGridSearchFactor = 4;  // fine grid: this many times the rates

TuneTarget SweepTarget(const TuneOptions& o) {
  const std::string config = o.config.value_or("");
  if (!o.scenario.empty()) {
    navigation::NavOptions options;
    if (!config.empty()) navigation::LoadNavConfig(config, options);
    return NavigationTarget(
        options,
        compare::ScenarioList(core::SplitCommaList(o.scenario), o.data_dir),
        o.agent, o.threads);
  }
  replicate::ReplicateOptions options;
  if (!config.empty()) replicate::LoadReplicateConfig(config, options);
  if (o.map) options.map = *o.map;
  options.threads = o.threads;
  return FrozenLakeTarget(options, o.agent);
}

// What a sweep runs: its rates, trials per rate and grid-search size.
struct SweepPlan {
  std::vector<double> rates;
  int trials = 0;
  int grid_search = 0;
};

SweepPlan PlanSweep(const TuneOptions& o) {
  SweepPlan plan;
  if (!o.sweep) return plan;
  plan.rates = ParseRateGrid(o.grid.value_or(kDefaultTuneGrid), "--grid");
  const bool navigation = !o.scenario.empty();
  plan.trials =
      o.trials.value_or(navigation ? kNavigationTrials : kFrozenLakeTrials);
  plan.grid_search =
      o.grid_search.value_or(-1) >= 0
          ? *o.grid_search
          : (navigation
                 ? 0
                 : kGridSearchFactor * static_cast<int>(plan.rates.size()));
  VOLOHM_THROW_UNLESS(
      plan.grid_search == 0 || plan.grid_search >= 2,
      "--grid-search " << plan.grid_search << ": expected 0 (none) or >= 2");
  return plan;
}

nlohmann::json Invocation(const TuneOptions& o, const SweepPlan& plan) {
  return {{"from", o.from},
          {"sweep", o.sweep},
          {"scenario", o.scenario},
          {"map", o.map.value_or("4x4")},
          {"agent", o.agent},
          {"grid", o.grid.value_or(kDefaultTuneGrid)},
          {"trials", plan.trials},
          {"seed", o.seed},
          {"grid_search", plan.grid_search},
          {"validate", o.validate},
          {"default_rate",
           o.default_rate ? nlohmann::json(*o.default_rate) : nlohmann::json()},
          {"model", o.model},
          {"config", o.config.value_or("")},
          {"threads", o.threads}};
}

// The sweep's runs, and the reference learner's traces when the target has
// one.
// Starts a phase of `hooks` and returns its tick.
Tick StartPhase(const TuneHooks& hooks, const std::string& phase, long runs) {
  if (hooks.phase) hooks.phase(phase, runs);
  return [&hooks] {
    if (hooks.run_finished) hooks.run_finished();
  };
}

TuneData RunSweep(const TuneTarget& target, const SweepPlan& plan,
                  const TuneOptions& o, const TuneHooks& hooks) {
  const Tick tick = StartPhase(
      hooks, "sweep",
      static_cast<long>(plan.rates.size() + (target.reference ? 1 : 0)) *
          plan.trials);
  TuneData data = RunRateSweep(target, plan.rates, o.seed, plan.trials,
                               Traces::kKeep, tick);
  if (target.reference) {
    for (auto& trace : target.reference(o.seed, plan.trials, tick)) {
      data.traces.push_back(std::move(trace));
    }
  }
  return data;
}

GridSearch RunGridSearch(const TuneTarget& target, const SweepPlan& plan,
                         const TuneOptions& o, const SurfaceFit& surface,
                         const TuneHooks& hooks) {
  const std::vector<double> fine =
      LogSpacedRates(plan.rates.front(), plan.rates.back(), plan.grid_search);
  const Tick tick = StartPhase(hooks, "grid search",
                               static_cast<long>(fine.size()) * plan.trials);
  return SummarizeGridSearch(
      RunRateSweep(target, fine, o.seed, plan.trials, Traces::kDrop, tick),
      surface);
}

Validation RunArms(const TuneTarget& target, const TuneOutcome& outcome,
                   const TuneOptions& o, const TuneHooks& hooks) {
  std::vector<std::pair<std::string, double>> arms = {
      {"default", outcome.default_rate},
      {"tuned", outcome.tuned_rate},
      {"grid-best", outcome.grid_search.best.rate}};
  // The fixed learner's own settling rate, when it is in the same units (per
  // episode) as the decay.
  const double matched = EntropyMatchedRate(outcome.analysis);
  if (std::isfinite(matched) &&
      outcome.data.decay == learning::VolitionalDecay::kMultiplicative) {
    arms.push_back({"entropy-matched", matched});
  }
  const Tick tick = StartPhase(hooks, "validation",
                               static_cast<long>(arms.size()) * o.validate);
  return RunValidation(target, arms, o.seed, o.validate, tick);
}

}  // namespace

void TuneOptions::Validate() const {
  VOLOHM_THROW_UNLESS(sweep != !from.empty(),
                      "tune needs exactly one of --from DIR... (earlier "
                      "runs' outputs) and --sweep");
  VOLOHM_THROW_UNLESS(sweep || scenario.empty(),
                      "--scenario belongs to --sweep; --from reads the "
                      "scenarios from the logs");
  VOLOHM_THROW_UNLESS(
      sweep || (!grid && !map && !trials && !grid_search && !config),
      "--grid, --map, --trials, --grid-search and --config belong to "
      "--sweep; --from reads them from the logs");
  VOLOHM_THROW_UNLESS(
      !trials || (*trials >= 1 && *trials <= kMaxTuneTrials),
      "--trials " << *trials << ": expected 1 to " << kMaxTuneTrials);
  VOLOHM_THROW_UNLESS(!grid_search || *grid_search <= kMaxGridSearchRates,
                      "--grid-search " << *grid_search << ": expected at most "
                                       << kMaxGridSearchRates << " rates");
  VOLOHM_THROW_UNLESS(
      validate >= 0 && validate <= kMaxTuneTrials,
      "--validate " << validate << ": expected 0 to " << kMaxTuneTrials);
  VOLOHM_THROW_UNLESS(
      !default_rate || (std::isfinite(*default_rate) && *default_rate > 0),
      "--default-rate " << *default_rate << ": expected a rate > 0");
  for (size_t i = 0; i < from.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      std::error_code ec_i, ec_j;
      const auto a = std::filesystem::weakly_canonical(from[i], ec_i);
      const auto b = std::filesystem::weakly_canonical(from[j], ec_j);
      VOLOHM_THROW_UNLESS(
          ec_i || ec_j || a != b,
          "--from names one directory twice ('"
              << from[j] << "' and '" << from[i]
              << "'); its runs would count twice. Expected each once");
    }
  }
  VOLOHM_THROW_UNLESS(threads >= 1,
                      "--threads " << threads << ": expected >= 1");
  VOLOHM_THROW_UNLESS(agent == "volitional" || agent == "volitional-local",
                      "--agent " << agent
                                 << ": tune fits the volitional decay; "
                                    "expected volitional or volitional-local");
}

TuneOutcome RunTune(const TuneOptions& o, const TuneHooks& hooks) {
  const auto start = std::chrono::steady_clock::now();
  o.Validate();
  TuneAnalysisOptions analysis;
  analysis.surface.model = ParseSurfaceModel(o.model);
  analysis.threads = o.threads;
  const SweepPlan plan = PlanSweep(o);

  // The target runs the sweep, the grid search and the validation; --from
  // without --validate needs none.
  TuneOutcome outcome;
  std::unique_ptr<TuneTarget> target;
  if (o.sweep) {
    target = std::make_unique<TuneTarget>(SweepTarget(o));
    outcome.data = RunSweep(*target, plan, o, hooks);
  } else {
    outcome.data = ReadTuneData(o.from, o.agent);
    if (o.validate > 0) {
      target = std::make_unique<TuneTarget>(
          TargetOfLogs(outcome.data, o.data_dir, o.threads));
    }
  }
  outcome.target = target ? target->label : outcome.data.kind + " logs";
  outcome.analysis = AnalyzeTune(outcome.data, analysis);
  outcome.tuned_rate = outcome.analysis.surface.optimum;
  learning::VolitionalOptions paper;  // the paper's factor 0.95
  paper.decay = outcome.data.decay;
  outcome.default_rate = o.default_rate.value_or(DecayRateOf(paper));
  if (plan.grid_search > 0) {
    outcome.grid_search =
        RunGridSearch(*target, plan, o, outcome.analysis.surface, hooks);
  } else {
    outcome.grid_search.best = outcome.analysis.grid;
    outcome.grid_search.fit_evaluations = outcome.analysis.surface.runs;
  }
  if (o.validate > 0) outcome.validation = RunArms(*target, outcome, o, hooks);
  JudgeRecommendation(outcome);
  outcome.invocation = Invocation(o, plan);
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return outcome;
}

}  // namespace volohm::tune
