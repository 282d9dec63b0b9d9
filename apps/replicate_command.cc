#include "apps/replicate_command.h"

#include <iostream>
#include <memory>
#include <optional>

#include "apps/replicate_report.h"
#include "apps/shared_flags.h"
#include "core/output_dir.h"
#include "core/progress.h"
#include "experiments/replicate/replicate_config.h"
#include "experiments/replicate/replicate_experiment.h"
#include "experiments/replicate/replicate_report.h"
#include "experiments/replicate/replicate_summary.h"

namespace volohm::apps {
namespace {

struct ReplicateFlags {
  std::string map = "4x4";
  bool slippery = false;
  std::string agents;
  int trials = 0;
  uint64_t seed = 0;
  int threads = 1;
  std::string protocol;
  std::string criterion;
  int budget = 0;
  std::string event;
  std::string config;
  std::string out;
  bool quiet = false;
  bool force = false;
  bool no_traces = false;
};

std::vector<std::string> SplitAgents(const std::string& text) {
  if (text == "all") return learning::KnownAgentNames();
  std::vector<std::string> names;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    names.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return names;
}

int Run(const CLI::App& command, const ReplicateFlags& flags) {
  replicate::ReplicateOptions options;
  if (!flags.config.empty())
    replicate::LoadReplicateConfig(flags.config, options);
  const auto given = [&](const char* name) { return command.count(name) > 0; };
  if (given("--map")) options.map = flags.map;
  if (given("--slippery")) options.slippery = flags.slippery;
  if (given("--agents")) options.agents = SplitAgents(flags.agents);
  if (given("--trials")) options.trials = flags.trials;
  if (given("--seed")) options.seed = flags.seed;
  if (given("--threads")) options.threads = flags.threads;
  if (given("--protocol"))
    options.protocol = replicate::ParseProtocol(flags.protocol);
  if (given("--criterion"))
    options.criterion = replicate::ParseCriterion(flags.criterion);
  if (given("--budget")) options.budget = flags.budget;
  if (given("--no-traces")) options.keep_traces = !flags.no_traces;
  if (given("--event")) {
    options.event = replicate::ParseEventSpec(
        flags.event, replicate::LoadReplicateMap(options.map));
  }
  options.Validate();
  std::optional<core::OutputDir> out;
  if (!flags.out.empty()) {
    out.emplace(flags.out, std::vector<std::string>{},
                EarlierResultsOf(flags.force));
  }
  const long total = static_cast<long>(options.agents.size()) * options.trials;
  replicate::ReplicateResult result;
  {
    core::Progress progress("replicate", total, !flags.quiet);
    result = replicate::RunReplicate(options, [&] { progress.Tick(); });
  }
  const replicate::ReplicateSummary summary = replicate::Summarize(result);
  std::cout << replicate::FormatReplicateReport(result, summary);
  if (!flags.out.empty()) {
    const auto plots = WriteReplicateOutputs(flags.out, result, summary);
    std::cout << "Wrote " << flags.out << "/summary.json, trials.csv"
              << (options.keep_traces ? ", episodes.csv" : "") << ", report.md";
    if (plots.empty() && options.keep_traces) {
      std::cout << "; gnuplot not found, so the plots are scripts (*.gp) to "
                   "render later";
    }
    for (const auto& p : plots) std::cout << ", " << p;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

std::function<int()> AddReplicateCommand(CLI::App& app) {
  auto flags = std::make_shared<ReplicateFlags>();
  CLI::App* cmd =
      app.add_subcommand("replicate",
                         "The paper's FrozenLake experiment: pre-train to "
                         "mastery, apply the Om event, count the "
                         "episodes to re-converge; paper figures side by side "
                         "with measured ones.");
  cmd->add_option("--map", flags->map,
                  "4x4, 8x8 (Gymnasium's maps) or a file of S/F/H/G rows")
      ->capture_default_str();
  cmd->add_flag("--slippery", flags->slippery,
                "Gymnasium's slippery dynamics (default: deterministic, as the "
                "released script)");
  cmd->add_option("--rules,--agents", flags->agents,
                  "comma-separated exploration rules, one learner each (as in "
                  "navigate's learner:RULE), or all: fixed, random, "
                  "volitional, vdbe, ph-reset, dyna-q, dyna-q-plus (default: "
                  "fixed,random,volitional)");
  cmd->add_option("--trials", flags->trials, "trials per agent (default 50)");
  cmd->add_option(
      "--seed", flags->seed,
      "base seed, >= 0; trial seeds derive from it (default 1, as in "
      "every command)");
  cmd->add_option("--threads", flags->threads,
                  "worker threads; results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--protocol", flags->protocol,
                  "corrected (default: masked terminals, random ties, budget "
                  "1000) or released "
                  "(first-index ties, no masking, post-event cap 50)");
  cmd->add_option("--criterion", flags->criterion,
                  "headline convergence criterion: behaviour (default, the "
                  "released rule: mean "
                  "return of the last 5 episodes >= 0.8) or greedy (greedy "
                  "policy optimal 5 "
                  "times in a row); both are always computed");
  cmd->add_option(
      "--budget", flags->budget,
      "post-event episode budget; runs that do not converge are censored at it "
      "(default: the protocol's)");
  cmd->add_option(
      "--event", flags->event,
      "cells that become holes: state indices or row:col, comma-separated, or "
      "auto "
      "(a cell on each agent's greedy route) (default: 9, as released)");
  cmd->add_option("--config", flags->config,
                  "YAML or JSON file of options (the `config` block of a "
                  "summary.json works); "
                  "flags override it");
  cmd->add_option("--out", flags->out,
                  "write summary.json, trials.csv, episodes.csv, report.md and "
                  "PNG plots here");
  cmd->add_flag("--no-traces", flags->no_traces,
                "skip per-episode traces (episodes.csv, plots) for speed");
  AddForceFlag(cmd, &flags->force);
  cmd->add_flag("--quiet", flags->quiet, "no progress line on stderr");
  return [cmd, flags] { return Run(*cmd, *flags); };
}

}  // namespace volohm::apps
