// The options of the paper's FrozenLake experiment (`volohm replicate`). Every
// default is documented here; `Validate()` names the field, the value and the
// rule it breaks.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/frozen_lake_map.h"
#include "core/info_metrics.h"
#include "core/serialize.h"
#include "learning/agent_factory.h"
#include "learning/frozen_lake.h"

namespace volohm::replicate {

enum class Protocol {
  // The author's released settings with their behaviour: first-index ties, no
  // terminal
  // masking, a post-event cap of 50 episodes.
  kReleased,
  // The same settings with the defects fixed: terminal masking, random ties, a
  // budget of 1000.
  kCorrected,
};

enum class Criterion {
  kGreedy,  // the greedy policy is optimal on the changed map, K evaluations in
            // a row
  kBehaviour,  // mean return of the last W behaviour episodes >= theta (the
               // released rule)
};

// Their names in a config, in the order messages list them.
const core::EnumNames<Protocol>& ProtocolNames();
const core::EnumNames<Criterion>& CriterionNames();
// `agents` of a config: "all" or a list of agent names; throws InputError
// on anything else.
std::vector<std::string> AgentsFromJson(const nlohmann::json& j);

struct EventSpec {
  // true: a cell on the agent's learned greedy route, drawn per trial (`auto`).
  bool automatic = false;
  // Cells (state indices) that become holes; the released event is state 9,
  // cell (2,1).
  std::vector<int> cells = {9};

  // "auto" or the list of cells. FromJson throws InputError on anything
  // else.
  nlohmann::json ToJson() const;
  static EventSpec FromJson(const nlohmann::json& j);
};

struct MasteryOptions {
  int k = 5;  // consecutive greedy-optimal evaluations (one after each episode)
  int min_episodes = 0;  // pre-event episodes before mastery may be declared
  int max_episodes =
      500;  // the event comes after this many even without mastery (released)
};

// Stated bounds on the work a number asks for.
inline constexpr int kMaxReplicateTrials = 100000;      // per agent
inline constexpr int kMaxBootstrapResamples = 1000000;  // per interval

struct ReplicateOptions {
  std::string map = "4x4";  // "4x4", "8x8" or a learning::FrozenLake map file
  bool slippery =
      false;  // the paper does not say; the released script is deterministic
  double success_rate = 1.0 / 3.0;
  int max_episode_steps =
      0;  // 0: Gymnasium's registered cap (100 for 4x4, 200 for 8x8)
  std::vector<std::string> agents = learning::PaperAgentNames();
  int trials = 50;
  uint64_t seed = 1;  // as every command's
  int threads = 1;
  Protocol protocol = Protocol::kCorrected;
  Criterion criterion =
      Criterion::kBehaviour;  // the headline; both are always computed

  // Protocol-dependent settings; unset means the protocol's value.
  std::optional<int>
      budget;  // post-event episodes: released 50, corrected 1000
  std::optional<learning::TieBreak> tie_break;
  std::optional<bool> mask_terminals;

  learning::AgentConfig agent;  // the learner and every rule (alpha 0.5, gamma
                                // 0.99, epsilon 0.1, ...)
  EventSpec event;
  MasteryOptions mastery;
  int greedy_k = 5;  // K for the greedy convergence criterion
  double greedy_tolerance =
      0.01;  // slippery maps: greedy success >= (1 - tol) * optimal
  int behaviour_window = 5;          // W
  double behaviour_threshold = 0.8;  // theta

  // Metrics. MI and the per-trial SampEn use the `mi_window` post-event
  // episodes that end at the headline criterion's convergence (or at the budget
  // when censored).
  int mi_window = 20;
  core::SampleEntropyOptions sampen;  // m 2, r 0.2 x population SD, strict `<`
  int sampen_window = 100;            // actions in each SampEn trace point
  int entropy_window = 10;  // episodes in each policy-entropy trace point

  // With traces kept, every trial runs at least this many post-event episodes
  // (or the budget), so that traces have a common length; convergence counts
  // are unaffected.
  int min_post_episodes = 100;
  int pre_trace_episodes = 20;  // pre-event episodes kept in the traces
  bool keep_traces = true;      // per-episode traces (episodes.csv, plots)
  int bootstrap_resamples = 2000;

  void Validate() const;

  // The keys of `replicate --config` and of the `config` block of its
  // summary.json (core/serialize.h). The summary writes the settings as
  // resolved (ResolvedConfig) and leaves out `threads`, on which no result
  // depends.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("map", map);
    a->Visit("slippery", slippery);
    a->Visit("success_rate", success_rate);
    a->Visit("max_episode_steps", max_episode_steps);
    a->Custom(
        "agents", [&] { return nlohmann::json(agents); },
        [&](const nlohmann::json& j) { agents = AgentsFromJson(j); });
    a->Visit("trials", trials);
    a->Visit("seed", seed);
    a->InputOnly("threads", threads);
    a->Visit("protocol", protocol, ProtocolNames());
    a->Visit("criterion", criterion, CriterionNames());
    a->Visit("budget", budget);
    a->Visit("tie_break", tie_break, learning::TieBreakNames());
    a->Visit("mask_terminals", mask_terminals);
    a->Custom(
        "event", [&] { return event.ToJson(); },
        [&](const nlohmann::json& j) { event = EventSpec::FromJson(j); });
    a->Group("mastery", [&](auto* g) {
      g->Visit("k", mastery.k);
      g->Visit("min_episodes", mastery.min_episodes);
      g->Visit("max_episodes", mastery.max_episodes);
    });
    a->Group("greedy", [&](auto* g) {
      g->Visit("k", greedy_k);
      g->Visit("tolerance", greedy_tolerance);
    });
    a->Group("behaviour", [&](auto* g) {
      g->Visit("window", behaviour_window);
      g->Visit("threshold", behaviour_threshold);
    });
    a->Group("metrics", [&](auto* g) {
      g->Visit("mi_window", mi_window);
      g->Visit("sampen_window", sampen_window);
      g->Visit("entropy_window", entropy_window);
      g->Group("sampen", [&](auto* e) {
        e->Visit("m", sampen.m);
        e->Visit("r", sampen.r);
        e->Visit("tolerance", sampen.tolerance, core::ToleranceRuleNames());
        e->Visit("comparison", sampen.comparison, core::MatchComparisonNames());
      });
    });
    a->Visit("min_post_episodes", min_post_episodes);
    a->Visit("pre_trace_episodes", pre_trace_episodes);
    a->Visit("bootstrap_resamples", bootstrap_resamples);
    agent.Serialize(a);
  }

  // The options with the protocol's defaults filled in: what ran.
  ReplicateOptions ResolvedConfig() const;

  // The settings after the protocol's defaults are applied.
  int ResolvedBudget() const;
  learning::QLearnerOptions ResolvedLearner() const;
  learning::FrozenLakeOptions ResolvedEnvironment() const;
};

const char* ProtocolName(Protocol protocol);
const char* CriterionName(Criterion criterion);

Protocol ParseProtocol(const std::string& text);    // throws InputError
Criterion ParseCriterion(const std::string& text);  // throws InputError

// The experiment's map: a named one or a file.
core::TileMap LoadReplicateMap(const std::string& map);

// Throws InputError when an event cell lies outside `map`, is a start or goal,
// or when the goal is unreachable once the cells are holes. `source` names the
// input in the message.
void ValidateEventCells(const core::TileMap& map, const std::vector<int>& cells,
                        const std::string& source);

// Parses "9", "9,10", "2:1" (row:col) or "auto".
EventSpec ParseEventSpec(const std::string& text, const core::TileMap& map);

}  // namespace volohm::replicate
