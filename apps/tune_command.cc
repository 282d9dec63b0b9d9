#include "apps/tune_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "apps/shared_flags.h"
#include "apps/tune_report.h"
#include "core/output_dir.h"
#include "core/progress.h"
#include "experiments/tune/tune_pipeline.h"

namespace volohm::apps {
namespace {

// The flags as CLI11 fills them; the sweep's settings become options only
// when given, so that --from can refuse them.
struct TuneFlags {
  tune::TuneOptions options;
  std::string map = "4x4";
  std::string grid = tune::kDefaultTuneGrid;
  int trials = 0;
  int grid_search = -1;
  std::string config;
  std::string out;
  double default_rate = 0;
  bool write_anyway = false;
  bool quiet = false;
  bool force = false;
};

int Run(const CLI::App& command, TuneFlags flags) {
  tune::TuneOptions& o = flags.options;
  if (command.count("--map")) o.map = flags.map;
  if (command.count("--grid")) o.grid = flags.grid;
  if (command.count("--trials")) o.trials = flags.trials;
  if (command.count("--grid-search")) o.grid_search = flags.grid_search;
  if (command.count("--config")) o.config = flags.config;
  if (command.count("--default-rate")) o.default_rate = flags.default_rate;
  o.Validate();
  // --from's logs are read, and --out's summary.json would replace one.
  std::optional<core::OutputDir> out;
  if (!flags.out.empty()) {
    out.emplace(flags.out, o.from, EarlierResultsOf(flags.force));
  }
  std::unique_ptr<core::Progress> progress;
  tune::TuneHooks hooks;
  hooks.phase = [&](const std::string& phase, long runs) {
    progress.reset();  // the last phase's final line
    progress =
        std::make_unique<core::Progress>("tune " + phase, runs, !flags.quiet);
  };
  hooks.run_finished = [&] { progress->Tick(); };
  const tune::TuneOutcome outcome = tune::RunTune(o, hooks);
  progress.reset();
  std::cout << tune::FormatTuneReport(outcome);
  if (!flags.out.empty()) {
    const auto written = WriteTuneOutputs(
        flags.out, outcome,
        outcome.recommended || flags.write_anyway ? TunedConfig::kWrite
                                                  : TunedConfig::kLeaveOut);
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
  cmd->add_option("--from", flags->options.from,
                  "output directories of earlier replicate, navigate or "
                  "compare runs (several: one surface over their rates)")
      ->expected(1, -1);
  cmd->add_flag("--sweep", flags->options.sweep,
                "run the sweep: --grid rates x --trials seeds, on FrozenLake "
                "(--map) or on navigation scenarios (--scenario)");
  AddScenarioListOption(cmd, &flags->options.scenario,
                        "navigation scenarios for --sweep: builtin:NAME or "
                        "files (default: FrozenLake)",
                        "--scenarios");
  cmd->add_option("--map", flags->map,
                  "FrozenLake map for --sweep: 4x4, 8x8 or a file")
      ->capture_default_str();
  cmd->add_option("--rule,--agent", flags->options.agent,
                  "the exploration rule to tune: volitional or "
                  "volitional-local")
      ->capture_default_str();
  cmd->add_option("--grid", flags->grid,
                  "decay rates lambda: LOW:HIGH:N (log-spaced) or a comma "
                  "list; per episode for the multiplicative decay (factor = "
                  "exp(-lambda)), per step for the exponential one")
      ->capture_default_str();
  cmd->add_option("--trials", flags->trials,
                  "trials per rate (default 30 on FrozenLake, 4 on "
                  "navigation scenarios)");
  cmd->add_option("--seed", flags->options.seed,
                  "base seed of the sweep; the validation derives its own "
                  "held-out seed from it")
      ->capture_default_str();
  cmd->add_option("--grid-search", flags->grid_search,
                  "rates of the exhaustive grid search over the same range "
                  "(default 4 x the grid's on FrozenLake, 0 = none on "
                  "navigation)");
  cmd->add_option("--validate", flags->options.validate,
                  "held-out trials per arm (default, tuned, grid-best and, "
                  "on FrozenLake, entropy-matched); 0: no validation")
      ->capture_default_str();
  cmd->add_option("--default-rate", flags->default_rate,
                  "the default arm's decay rate, in --grid's units (default: "
                  "the paper's factor 0.95, rate -ln 0.95 = 0.0513 per "
                  "episode; for the exponential decay, 0.005 per step)");
  cmd->add_flag("--write-anyway", flags->write_anyway,
                "write tuned.json even when the tuned rate is not "
                "recommended (the optimum not placed, or the held-out check "
                "finds no improvement)");
  cmd->add_option("--model", flags->options.model,
                  "surface model: inverse-linear (a/x + b x + c) or "
                  "log-quadratic")
      ->capture_default_str();
  cmd->add_option("--config", flags->config,
                  "base settings for --sweep: replicate's keys (FrozenLake) "
                  "or navigate's (--scenario)");
  cmd->add_option("--threads", flags->options.threads,
                  "worker threads; results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--data-dir", flags->options.data_dir,
                  "the shared data (geb079, Moving AI files); default: "
                  "$VOLOHM_DATA_DIR, else the data beside the installed or "
                  "built binary")
      ->capture_default_str();
  cmd->add_option("--out", flags->out,
                  "write tuned.json, summary.json, report.md, fits.csv and "
                  "PNG plots here");
  AddForceFlag(cmd, &flags->force);
  cmd->add_flag("--quiet", flags->quiet, "no progress line on stderr");
  return [cmd, flags] { return Run(*cmd, *flags); };
}

}  // namespace volohm::apps
