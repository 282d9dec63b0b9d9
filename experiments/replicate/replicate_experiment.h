// The paper's FrozenLake experiment: pre-train to mastery, apply the Om event,
// and count the post-event episodes to convergence under both criteria, with MI
// and SampEn of the behaviour.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "experiments/replicate/replicate_options.h"

namespace volohm::replicate {

struct EpisodeTrace {
  int episode = 0;  // relative to the event: <= 0 before it, 1 is the first
                    // episode after it
  double episode_return = 0;
  int steps = 0;
  double epsilon = 0;  // as set at the start of the episode
  double sampen =
      0;  // SampEn of the last `sampen_window` actions; NaN when undefined
  // H(A | S) in bits over the last `entropy_window` episodes, this one
  // included (core::PolicyEntropyWindow); after the event, over post-event
  // episodes only.
  double policy_entropy = 0;
};

struct Convergence {
  bool converged = false;
  int episodes = 0;  // post-event episodes up to and including convergence; the
                     // budget if not
};

struct TrialResult {
  std::string agent;
  int trial = 0;
  uint64_t seed = 0;
  bool mastered = false;
  int pretrain_episodes = 0;
  long steps =
      0;  // environment steps of the whole trial, before and after the event
  std::vector<int> event_cells;
  Convergence greedy;
  Convergence behaviour;
  int post_episodes = 0;  // post-event episodes actually run
  double mi_bits = 0;     // I(S;A) over the metric window
  double sampen =
      0;  // SampEn of the metric window's actions; NaN when undefined
  int triggers_before_event = 0;
  int triggers_after_event = 0;
  std::vector<EpisodeTrace> trace;

  const Convergence& by(Criterion c) const {
    return c == Criterion::kGreedy ? greedy : behaviour;
  }
};

// Runs one trial of `agent` with the seed DeriveSeed(options.seed, "replicate",
// agent, trial).
TrialResult RunReplicateTrial(const ReplicateOptions& options,
                              const core::TileMap& map,
                              const std::string& agent, int trial);

struct ReplicateResult {
  ReplicateOptions options;
  core::TileMap map;
  std::vector<TrialResult>
      trials;  // agent-major: all trials of options.agents[0] first
  double wall_seconds = 0;

  long TotalSteps() const;

  std::vector<const TrialResult*> TrialsOf(const std::string& agent) const;
};

// Validates the options and the event, then runs every trial on
// `options.threads` threads. The result does not depend on the thread count.
// `on_trial_done` is called once per trial, possibly from several threads at
// once.
ReplicateResult RunReplicate(const ReplicateOptions& options,
                             const std::function<void()>& on_trial_done = {});

}  // namespace volohm::replicate
