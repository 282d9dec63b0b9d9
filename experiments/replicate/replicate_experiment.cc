#include "experiments/replicate/replicate_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>

#include "core/check.h"
#include "core/info_metrics.h"
#include "core/memory_budget.h"
#include "core/parallel.h"
#include "learning/episode.h"
#include "learning/frozen_lake_values.h"

namespace volohm::replicate {
namespace {

// Whether the greedy policy of `agent` is optimal on the current map of `env`:
// on a deterministic map it reaches a goal by a shortest route with probability
// 1; on a slippery map its success probability within the step cap is within
// `tolerance` of the optimum.
class GreedyOptimality {
 public:
  GreedyOptimality(const learning::FrozenLake& env, double tolerance)
      : route_check_(env.NumStates()) {
    if (env.options().slippery) {
      horizon_ = env.options().max_episode_steps;
      target_ =
          (1 - tolerance) * learning::OptimalSuccessProbability(env, horizon_);
    } else {
      horizon_ = core::ShortestRouteLength(env.map());
    }
  }
  bool Holds(const learning::FrozenLake& env, const learning::QLearner& q) {
    if (horizon_ <= 0) return false;
    if (!env.options().slippery)
      return route_check_.AlwaysReachesGoal(env, q, horizon_);
    return learning::GreedySuccessProbability(env, q, horizon_) >= target_;
  }

 private:
  learning::GreedyRouteCheck route_check_;
  int horizon_ = 0;
  double target_ = 1;
};

// A cell on the agent's greedy route (intended moves, the learner's tie rule)
// whose blocking keeps a goal reachable, drawn uniformly with `rng`.
std::vector<int> DrawAutomaticEvent(const learning::FrozenLake& env,
                                    const learning::QLearner& q, core::Rng& rng,
                                    const std::string& agent, int trial) {
  learning::FrozenLakeOptions deterministic = env.options();
  deterministic.slippery = false;
  learning::FrozenLake route_env(env.map(), deterministic);
  int state = route_env.Reset(rng);
  std::vector<int> candidates;
  for (int step = 0; step < deterministic.max_episode_steps; ++step) {
    const learning::StepResult r = route_env.Step(q.Greedy(state, rng), rng);
    state = r.state;
    if (r.terminated) break;
    const core::Tile tile = env.map()[state];
    if (tile != core::Tile::kFrozen) continue;
    core::TileMap changed = env.map();
    changed[state] = core::Tile::kHole;
    if (core::ShortestRouteLength(changed) >= 0 &&
        std::find(candidates.begin(), candidates.end(), state) ==
            candidates.end()) {
      candidates.push_back(state);
    }
  }
  VOLOHM_THROW_UNLESS(!candidates.empty(),
                      "event auto: the greedy route of agent "
                          << agent << " in trial " << trial
                          << " has no frozen cell whose "
                          << "blocking keeps the goal "
                          << "reachable");
  return {candidates[rng.UniformInt(static_cast<uint32_t>(candidates.size()))]};
}

// SampEn's value; NaN when undefined (or the sequence too short).
double DefinedValue(const core::SampleEntropyResult& result) {
  return result.defined() ? result.value
                          : std::numeric_limits<double>::quiet_NaN();
}

// SampEn of the actions in [begin, end).
template <typename Iterator>
double SampEnOf(Iterator begin, Iterator end,
                const core::SampleEntropyOptions& options) {
  const std::vector<double> x(begin, end);
  if (static_cast<int>(x.size()) <= options.m + 1) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return DefinedValue(core::SampleEntropy(x, options));
}

// The pre-event rows of a trial's trace, computed after pre-training from
// what their sliding windows held: the last pre_trace_episodes episodes (and
// the entropy_window - 1 before them, for the first rows' windows), and the
// last sampen_window actions, which the post-event SampEn window starts
// from. The same rows as feeding both windows every step, at the cost of
// the episodes kept: the windows hold nothing older.
class PreEventTrace {
 public:
  explicit PreEventTrace(const ReplicateOptions& options)
      : options_(options),
        keep_(options.keep_traces && options.pre_trace_episodes > 0),
        kept_episodes_(options.pre_trace_episodes + options.entropy_window -
                       1) {}

  void Remember(int state, int action) {
    if (!options_.keep_traces) return;
    if (keep_) episode_.push_back({state, action});
    actions_.push_back(action);
    if (static_cast<int>(actions_.size()) > options_.sampen_window) {
      actions_.pop_front();
    }
  }

  void EndEpisode(const learning::EpisodeOutcome& outcome, double epsilon) {
    if (!keep_) return;
    episodes_.push_back(std::move(episode_));
    episode_ = {};
    if (static_cast<int>(episodes_.size()) > kept_episodes_) {
      // The episode that leaves lends its storage to the next one.
      episode_ = std::move(episodes_.front());
      episode_.clear();
      episodes_.pop_front();
    }
    rows_.push_back({0, outcome.episode_return, outcome.steps, epsilon,
                     std::numeric_limits<double>::quiet_NaN(), 0.0});
    if (static_cast<int>(rows_.size()) > options_.pre_trace_episodes) {
      rows_.pop_front();
    }
  }

  // Appends the rows (episodes -n+1 .. 0) to `trace`, and pushes the last
  // actions into the post-event SampEn window.
  void Finish(int num_states, int num_actions,
              core::SlidingSampleEntropy& sampen,
              std::vector<EpisodeTrace>& trace) {
    if (!options_.keep_traces) return;
    for (const int action : actions_) sampen.Push(action);
    core::PolicyEntropyWindow entropy(num_states, num_actions,
                                      options_.entropy_window);
    const int first_row =
        static_cast<int>(episodes_.size()) - static_cast<int>(rows_.size());
    for (int k = 0; k < static_cast<int>(episodes_.size()); ++k) {
      for (const auto& [state, action] : episodes_[k]) {
        entropy.Add(state, action);
      }
      entropy.EndEpisode();
      if (k >= first_row) rows_[k - first_row].policy_entropy = entropy.Bits();
    }
    const int n = static_cast<int>(rows_.size());
    for (int i = 0; i < n; ++i) {
      rows_[i].episode = i - n + 1;
      trace.push_back(rows_[i]);
    }
  }

 private:
  const ReplicateOptions& options_;
  const bool keep_;
  const int kept_episodes_;
  std::vector<std::pair<int, int>> episode_;  // this episode's (state, action)
  std::deque<std::vector<std::pair<int, int>>> episodes_;
  std::deque<int> actions_;
  std::deque<EpisodeTrace> rows_;
};

}  // namespace

TrialResult RunReplicateTrial(const ReplicateOptions& options,
                              const core::TileMap& map,
                              const std::string& agent_name, int trial) {
  TrialResult result;
  result.agent = agent_name;
  result.trial = trial;
  result.seed = core::DeriveSeed(options.seed, "replicate", agent_name, trial);
  core::Rng rng(result.seed);

  learning::FrozenLake env(map, options.ResolvedEnvironment());
  learning::AgentConfig config = options.agent;
  config.learner = options.ResolvedLearner();
  learning::Agent agent = learning::MakeAgent(agent_name, env.NumStates(),
                                              env.NumActions(), config);

  // SampEn of the recent actions across episodes, for the trace.
  core::SlidingSampleEntropy recent_sampen(options.sampen_window,
                                           options.sampen);
  core::PolicyEntropyWindow entropy(env.NumStates(), env.NumActions(),
                                    options.entropy_window);
  const auto remember = [&](int state, int action) {
    if (!options.keep_traces) return;
    entropy.Add(state, action);
    recent_sampen.Push(action);
  };

  // Pre-training to mastery. Its trace keeps the last pre_trace_episodes
  // episodes, and both of its windows are sliding: the pre-event rows are
  // computed once it ends, from what those windows held (PreEventTrace).
  PreEventTrace pre(options);
  {
    GreedyOptimality optimal(env, options.greedy_tolerance);
    int streak = 0;
    while (result.pretrain_episodes < options.mastery.max_episodes) {
      const learning::EpisodeOutcome outcome = learning::RunEpisode(
          env, agent, rng, [&](int s, int a) { pre.Remember(s, a); });
      ++result.pretrain_episodes;
      result.steps += outcome.steps;
      // episode_epsilon() is still the epsilon this episode used.
      pre.EndEpisode(outcome, agent.episode_epsilon());
      streak = optimal.Holds(env, agent.learner()) ? streak + 1 : 0;
      if (streak >= options.mastery.k &&
          result.pretrain_episodes >= options.mastery.min_episodes) {
        result.mastered = true;
        break;
      }
    }
  }
  pre.Finish(env.NumStates(), env.NumActions(), recent_sampen, result.trace);
  if (result.mastered) agent.OnMastery();
  result.triggers_before_event = agent.rule().triggers();

  // The Om event.
  result.event_cells =
      options.event.automatic
          ? DrawAutomaticEvent(env, agent.learner(), rng, agent_name, trial)
          : options.event.cells;
  env.SetHoles(result.event_cells);
  agent.OnOmEvent();
  entropy.Clear();
  GreedyOptimality optimal(env, options.greedy_tolerance);

  // Post-event episodes. The states and actions of each are kept for the metric
  // window.
  const int budget = options.ResolvedBudget();
  const int min_episodes =
      options.keep_traces ? std::min(budget, options.min_post_episodes) : 0;
  std::vector<int> states, actions, episode_end;
  states.reserve(4096);
  actions.reserve(4096);
  episode_end.reserve(1024);
  std::deque<double> window;
  double window_sum = 0;
  int streak = 0;
  for (int episode = 1; episode <= budget; ++episode) {
    const learning::EpisodeOutcome outcome =
        learning::RunEpisode(env, agent, rng, [&](int state, int action) {
          states.push_back(state);
          actions.push_back(action);
          remember(state, action);
        });
    episode_end.push_back(static_cast<int>(actions.size()));
    result.post_episodes = episode;
    result.steps += outcome.steps;
    entropy.EndEpisode();
    if (options.keep_traces) {
      result.trace.push_back({episode, outcome.episode_return, outcome.steps,
                              agent.episode_epsilon(),
                              DefinedValue(recent_sampen.Result()),
                              entropy.Bits()});
    }
    window.push_back(outcome.episode_return);
    window_sum += outcome.episode_return;
    if (static_cast<int>(window.size()) > options.behaviour_window) {
      window_sum -= window.front();
      window.pop_front();
    }
    if (!result.behaviour.converged &&
        static_cast<int>(window.size()) == options.behaviour_window &&
        window_sum / options.behaviour_window >= options.behaviour_threshold) {
      result.behaviour = {true, episode};
    }
    streak = optimal.Holds(env, agent.learner()) ? streak + 1 : 0;
    if (!result.greedy.converged && streak >= options.greedy_k)
      result.greedy = {true, episode};
    if (result.greedy.converged && result.behaviour.converged &&
        episode >= min_episodes)
      break;
  }
  if (!result.greedy.converged) result.greedy.episodes = budget;
  if (!result.behaviour.converged) result.behaviour.episodes = budget;
  result.triggers_after_event =
      agent.rule().triggers() - result.triggers_before_event;

  // Metrics over the window that ends at the headline convergence (or the
  // budget).
  const Convergence& headline = result.by(options.criterion);
  const int last = std::min(headline.episodes, result.post_episodes);
  const int first = std::max(1, last - options.mi_window + 1);
  const int begin = first == 1 ? 0 : episode_end[first - 2];
  const int end = episode_end[last - 1];
  const std::vector<int> window_states(states.begin() + begin,
                                       states.begin() + end);
  const std::vector<int> window_actions(actions.begin() + begin,
                                        actions.begin() + end);
  result.mi_bits = core::MutualInformationBits(
      window_states, window_actions, env.NumStates(), env.NumActions());
  result.sampen =
      SampEnOf(window_actions.begin(), window_actions.end(), options.sampen);
  return result;
}

long ReplicateResult::TotalSteps() const {
  long total = 0;
  for (const auto& t : trials) total += t.steps;
  return total;
}

std::vector<const TrialResult*> ReplicateResult::TrialsOf(
    const std::string& agent) const {
  std::vector<const TrialResult*> out;
  for (const auto& t : trials) {
    if (t.agent == agent) out.push_back(&t);
  }
  return out;
}

ReplicateResult RunReplicate(const ReplicateOptions& options,
                             const std::function<void()>& on_trial_done) {
  options.Validate();
  ReplicateResult result;
  result.options = options;
  result.map = LoadReplicateMap(options.map);
  {
    // Every thread holds one trial's agent at a time.
    const double states = static_cast<double>(result.map.size());
    double largest = 0;
    for (const auto& name : options.agents) {
      largest = std::max(largest, learning::AgentTableBytes(name, states, 4));
    }
    const int at_once = std::min(options.threads, options.trials);
    core::RequireMemory(largest * at_once,
                        "FrozenLake map " + options.map + " (" +
                            std::to_string(result.map.size()) +
                            " states x 4 actions, " + std::to_string(at_once) +
                            " trials at once)");
    if (options.keep_traces) {
      // Worst case: every trial runs its whole budget. Each episode's trace
      // (48 bytes, twice while its vector grows) and its episodes.csv line.
      constexpr double kTraceBytesPerEpisode = 2 * sizeof(EpisodeTrace) + 64;
      const double episodes =
          static_cast<double>(options.agents.size()) * options.trials *
          (options.pre_trace_episodes + options.ResolvedBudget());
      core::RequireMemory(episodes * kTraceBytesPerEpisode,
                          "keeping the traces of " +
                              std::to_string(options.agents.size()) +
                              " agents x " + std::to_string(options.trials) +
                              " trials (up to " +
                              std::to_string(options.pre_trace_episodes +
                                             options.ResolvedBudget()) +
                              " episodes each; --no-traces keeps none)");
    }
  }
  // The map must be solvable before an event can be judged to disconnect it.
  VOLOHM_THROW_UNLESS(
      core::ShortestRouteLength(result.map) >= 0,
      options.map << ": no goal is reachable from the start; expected a "
                     "solvable map");
  if (!options.event.automatic) {
    ValidateEventCells(result.map, options.event.cells, "event");
  }
  const auto start = std::chrono::steady_clock::now();
  const int total = static_cast<int>(options.agents.size()) * options.trials;
  result.trials.resize(total);
  core::ParallelFor(total, options.threads, [&](int index) {
    result.trials[index] = RunReplicateTrial(
        options, result.map, options.agents[index / options.trials],
        index % options.trials);
    if (on_trial_done) on_trial_done();
  });
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  return result;
}

}  // namespace volohm::replicate
