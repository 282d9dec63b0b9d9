#include "apps/tune_command.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "apps/tune_report.h"
#include "core/check.h"
#include "core/progress.h"
#include "core/split.h"
#include "experiments/replicate/replicate_config.h"
#include "experiments/tune/tune_summary.h"
#include "navigation/navigation_config.h"
#include "navigation/scenario.h"

namespace volohm::apps {
namespace {

struct TuneFlags {
  std::vector<std::string> from;
  bool sweep = false;
  std::string scenario;
  std::string map = "4x4";
  std::string agent = "volitional";
  std::string grid = "0.005:0.5:7";
  int trials = 0;
  uint64_t seed = 20250831;
  int grid_search = -1;
  int validate = 0;
  std::string model = "inverse-linear";
  std::string config;
  int threads = 1;
  std::string data_dir = "../shared/data";
  std::string out;
  bool quiet = false;
};

constexpr int kFrozenLakeTrials = 30;
constexpr int kNavigationTrials = 4;
constexpr int kGridSearchFactor = 4;  // fine grid: this many times the rates

void CheckAgent(const std::string& agent) {
  VOLOHM_THROW_UNLESS(agent == "volitional" || agent == "volitional-local",
                      "--agent " << agent
                                 << ": tune fits the volitional decay; "
                                    "expected volitional or volitional-local");
}

tune::TuneTarget SweepTarget(const CLI::App& command, const TuneFlags& flags) {
  if (!flags.scenario.empty()) {
    navigation::NavOptions options;
    if (!flags.config.empty()) navigation::LoadNavConfig(flags.config, options);
    std::vector<navigation::NavScenario> scenarios;
    for (const std::string& spec : core::SplitCommaList(flags.scenario)) {
      scenarios.push_back(navigation::ResolveScenario(spec, flags.data_dir));
    }
    return tune::NavigationTarget(options, scenarios, flags.agent,
                                  flags.threads);
  }
  replicate::ReplicateOptions options;
  if (!flags.config.empty())
    replicate::LoadReplicateConfig(flags.config, options);
  if (command.count("--map")) options.map = flags.map;
  options.threads = flags.threads;
  return tune::FrozenLakeTarget(options, flags.agent);
}

nlohmann::json Invocation(const TuneFlags& f, int trials, int grid_search) {
  return {{"from", f.from},
          {"sweep", f.sweep},
          {"scenario", f.scenario},
          {"map", f.map},
          {"agent", f.agent},
          {"grid", f.grid},
          {"trials", trials},
          {"seed", f.seed},
          {"grid_search", grid_search},
          {"validate", f.validate},
          {"model", f.model},
          {"config", f.config},
          {"threads", f.threads}};
}

void CheckFlags(const CLI::App& command, const TuneFlags& flags) {
  VOLOHM_THROW_UNLESS(flags.sweep != !flags.from.empty(),
                      "tune needs exactly one of --from DIR... (earlier "
                      "runs' outputs) and --sweep");
  VOLOHM_THROW_UNLESS(flags.sweep || flags.scenario.empty(),
                      "--scenario belongs to --sweep; --from reads the "
                      "scenarios from the logs");
  VOLOHM_THROW_UNLESS(
      flags.sweep ||
          (!command.count("--grid") && !command.count("--map") &&
           !command.count("--trials") && !command.count("--grid-search") &&
           !command.count("--config")),
      "--grid, --map, --trials, --grid-search and --config belong to "
      "--sweep; --from reads them from the logs");
  VOLOHM_THROW_UNLESS(flags.validate >= 0,
                      "--validate " << flags.validate << ": expected >= 0");
  VOLOHM_THROW_UNLESS(flags.threads >= 1,
                      "--threads " << flags.threads << ": expected >= 1");
  CheckAgent(flags.agent);
}

// What a sweep runs: its rates, trials per rate and grid-search size.
struct SweepPlan {
  std::vector<double> rates;
  int trials = 0;
  int grid_search = 0;
};

SweepPlan PlanSweep(const TuneFlags& flags) {
  SweepPlan plan;
  if (!flags.sweep) return plan;
  plan.rates = tune::ParseRateGrid(flags.grid, "--grid");
  const bool navigation = !flags.scenario.empty();
  plan.trials = flags.trials > 0
                    ? flags.trials
                    : (navigation ? kNavigationTrials : kFrozenLakeTrials);
  plan.grid_search =
      flags.grid_search >= 0
          ? flags.grid_search
          : (navigation
                 ? 0
                 : kGridSearchFactor * static_cast<int>(plan.rates.size()));
  VOLOHM_THROW_UNLESS(
      plan.grid_search == 0 || plan.grid_search >= 2,
      "--grid-search " << plan.grid_search << ": expected 0 (none) or >= 2");
  return plan;
}

// The sweep's runs, and the reference learner's traces when the target has
// one.
tune::TuneData RunSweep(const tune::TuneTarget& target, const SweepPlan& plan,
                        const TuneFlags& flags) {
  core::Progress progress(
      "tune sweep",
      static_cast<long>(plan.rates.size() + (target.reference ? 1 : 0)) *
          plan.trials,
      !flags.quiet);
  const auto tick = [&] { progress.Tick(); };
  tune::TuneData data = tune::RunRateSweep(target, plan.rates, flags.seed,
                                           plan.trials, true, tick);
  if (target.reference) {
    for (auto& trace : target.reference(flags.seed, plan.trials, tick)) {
      data.traces.push_back(std::move(trace));
    }
  }
  return data;
}

tune::GridSearch RunGridSearch(const tune::TuneTarget& target,
                               const SweepPlan& plan, const TuneFlags& flags,
                               const tune::SurfaceFit& surface) {
  const std::vector<double> fine = tune::LogSpacedRates(
      plan.rates.front(), plan.rates.back(), plan.grid_search);
  core::Progress progress("tune grid search",
                          static_cast<long>(fine.size()) * plan.trials,
                          !flags.quiet);
  return tune::SummarizeGridSearch(
      tune::RunRateSweep(target, fine, flags.seed, plan.trials, false,
                         [&] { progress.Tick(); }),
      surface);
}

tune::Validation RunArms(const tune::TuneTarget& target,
                         const tune::TuneOutcome& outcome,
                         const TuneFlags& flags) {
  std::vector<std::pair<std::string, double>> arms = {
      {"default", outcome.default_rate},
      {"tuned", outcome.tuned_rate},
      {"grid-best", outcome.grid_search.best.rate}};
  // The fixed learner's own settling rate, when it is in the same units (per
  // episode) as the decay.
  const double matched = tune::EntropyMatchedRate(outcome.analysis);
  if (std::isfinite(matched) &&
      outcome.data.decay == learning::VolitionalDecay::kMultiplicative) {
    arms.push_back({"entropy-matched", matched});
  }
  core::Progress progress("tune validation",
                          static_cast<long>(arms.size()) * flags.validate,
                          !flags.quiet);
  return tune::RunValidation(target, arms, flags.seed, flags.validate,
                             [&] { progress.Tick(); });
}

int Run(const CLI::App& command, const TuneFlags& flags) {
  const auto start = std::chrono::steady_clock::now();
  CheckFlags(command, flags);
  tune::TuneAnalysisOptions analysis;
  analysis.surface.model = tune::ParseSurfaceModel(flags.model);
  analysis.threads = flags.threads;
  const SweepPlan plan = PlanSweep(flags);

  // The target runs the sweep, the grid search and the validation; --from
  // without --validate needs none.
  tune::TuneOutcome outcome;
  std::unique_ptr<tune::TuneTarget> target;
  if (flags.sweep) {
    target = std::make_unique<tune::TuneTarget>(SweepTarget(command, flags));
    outcome.data = RunSweep(*target, plan, flags);
  } else {
    outcome.data = tune::ReadTuneData(flags.from, flags.agent);
    if (flags.validate > 0) {
      target = std::make_unique<tune::TuneTarget>(
          tune::TargetOfLogs(outcome.data, flags.data_dir, flags.threads));
    }
  }
  outcome.target = target ? target->label : outcome.data.kind + " logs";
  outcome.analysis = tune::AnalyzeTune(outcome.data, analysis);
  outcome.tuned_rate = outcome.analysis.surface.optimum;
  outcome.default_rate = outcome.data.base_rate;
  if (plan.grid_search > 0) {
    outcome.grid_search =
        RunGridSearch(*target, plan, flags, outcome.analysis.surface);
  } else {
    outcome.grid_search.best = outcome.analysis.grid;
    outcome.grid_search.fit_evaluations = outcome.analysis.surface.runs;
  }
  if (flags.validate > 0) outcome.validation = RunArms(*target, outcome, flags);
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();

  std::cout << tune::FormatTuneReport(outcome);
  if (!flags.out.empty()) {
    const auto written = WriteTuneOutputs(
        flags.out, outcome, Invocation(flags, plan.trials, plan.grid_search));
    std::cout << "Wrote " << flags.out << "/";
    for (size_t i = 0; i < written.size(); ++i) {
      std::cout << (i ? ", " : "") << written[i];
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> AddTuneCommand(CLI::App& app) {
  auto flags = std::make_shared<TuneFlags>();
  CLI::App* cmd = app.add_subcommand(
      "tune",
      "Fit the volitional rule's decay offline: policy-entropy and return "
      "decay fits per post-event trace, a response surface of recovery cost "
      "against the decay rate with its optimum and CI (Ceres), an "
      "exhaustive grid search beside it, a tuned config, and a check on "
      "held-out seeds.");
  cmd->add_option("--from", flags->from,
                  "output directories of earlier replicate, navigate or "
                  "compare runs (several: one surface over their rates)")
      ->expected(1, -1);
  cmd->add_flag("--sweep", flags->sweep,
                "run the sweep: --grid rates x --trials seeds, on FrozenLake "
                "(--map) or on navigation scenarios (--scenario)");
  cmd->add_option("--scenario", flags->scenario,
                  "navigation scenarios for --sweep: builtin:NAME or files, "
                  "comma-separated (default: FrozenLake)");
  cmd->add_option("--map", flags->map,
                  "FrozenLake map for --sweep: 4x4, 8x8 or a file")
      ->capture_default_str();
  cmd->add_option("--agent", flags->agent,
                  "the rule to tune: volitional or volitional-local")
      ->capture_default_str();
  cmd->add_option("--grid", flags->grid,
                  "decay rates lambda: LOW:HIGH:N (log-spaced) or a comma "
                  "list; per episode for the multiplicative decay (factor = "
                  "exp(-lambda)), per step for the exponential one")
      ->capture_default_str();
  cmd->add_option("--trials", flags->trials,
                  "trials per rate (default 30 on FrozenLake, 4 on "
                  "navigation scenarios)");
  cmd->add_option("--seed", flags->seed,
                  "base seed of the sweep; the validation derives its own "
                  "held-out seed from it")
      ->capture_default_str();
  cmd->add_option("--grid-search", flags->grid_search,
                  "rates of the exhaustive grid search over the same range "
                  "(default 4 x the grid's on FrozenLake, 0 = none on "
                  "navigation)");
  cmd->add_option("--validate", flags->validate,
                  "held-out trials per arm (default, tuned, grid-best and, "
                  "on FrozenLake, entropy-matched); 0: no validation")
      ->capture_default_str();
  cmd->add_option("--model", flags->model,
                  "surface model: inverse-linear (a/x + b x + c) or "
                  "log-quadratic")
      ->capture_default_str();
  cmd->add_option("--config", flags->config,
                  "base settings for --sweep: replicate's keys (FrozenLake) "
                  "or navigate's (--scenario)");
  cmd->add_option("--threads", flags->threads,
                  "worker threads; results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--data-dir", flags->data_dir,
                  "where ../shared/data lies (geb079, Moving AI files)")
      ->capture_default_str();
  cmd->add_option("--out", flags->out,
                  "write tuned.json, summary.json, report.md, fits.csv and "
                  "PNG plots here");
  cmd->add_flag("--quiet", flags->quiet, "no progress line on stderr");
  return [cmd, flags] { return Run(*cmd, *flags); };
}

}  // namespace volohm::apps
