#include "experiments/replicate/replicate_options.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include "core/check.h"

namespace volohm::replicate {

const core::EnumNames<Protocol>& ProtocolNames() {
  static const auto* names = new core::EnumNames<Protocol>{
      {"corrected", Protocol::kCorrected}, {"released", Protocol::kReleased}};
  return *names;
}

const core::EnumNames<Criterion>& CriterionNames() {
  static const auto* names = new core::EnumNames<Criterion>{
      {"behaviour", Criterion::kBehaviour}, {"greedy", Criterion::kGreedy}};
  return *names;
}

const char* ProtocolName(Protocol protocol) {
  return core::NameOf(protocol, ProtocolNames());
}

const char* CriterionName(Criterion criterion) {
  return core::NameOf(criterion, CriterionNames());
}

std::vector<std::string> AgentsFromJson(const nlohmann::json& j) {
  if (j == "all") return learning::KnownAgentNames();
  const bool names =
      j.is_array() && std::all_of(j.begin(), j.end(),
                                  [](const auto& e) { return e.is_string(); });
  VOLOHM_THROW_UNLESS(names, "expected all or a list of agent names, got "
                                 << core::JsonText(j));
  return j.get<std::vector<std::string>>();
}

nlohmann::json EventSpec::ToJson() const {
  return automatic ? nlohmann::json("auto") : nlohmann::json(cells);
}

EventSpec EventSpec::FromJson(const nlohmann::json& j) {
  EventSpec spec;
  if (j == "auto") {
    spec.automatic = true;
    spec.cells.clear();
    return spec;
  }
  const bool cells =
      j.is_array() && std::all_of(j.begin(), j.end(), [](const auto& e) {
        constexpr int64_t kMax = std::numeric_limits<int>::max();
        if (e.is_number_unsigned()) return e.template get<uint64_t>() <= kMax;
        return e.is_number_integer() && e.template get<int64_t>() <= kMax &&
               e.template get<int64_t>() >= std::numeric_limits<int>::min();
      });
  VOLOHM_THROW_UNLESS(
      cells, "expected a list of cells or auto, got " << core::JsonText(j));
  spec.cells = j.get<std::vector<int>>();
  return spec;
}

ReplicateOptions ReplicateOptions::ResolvedConfig() const {
  ReplicateOptions r = *this;
  const learning::QLearnerOptions learner = ResolvedLearner();
  r.max_episode_steps = ResolvedEnvironment().max_episode_steps;
  r.budget = ResolvedBudget();
  r.tie_break = learner.tie_break;
  r.mask_terminals = learner.mask_terminals;
  r.agent.learner = learner;
  return r;
}

Protocol ParseProtocol(const std::string& text) {
  if (const auto protocol = core::ValueNamed(text, ProtocolNames())) {
    return *protocol;
  }
  VOLOHM_THROW_UNLESS(
      false,
      "protocol '" << text << "' is unknown; expected corrected or released");
}

Criterion ParseCriterion(const std::string& text) {
  if (const auto criterion = core::ValueNamed(text, CriterionNames())) {
    return *criterion;
  }
  if (text == "behavior") return Criterion::kBehaviour;  // the flag's alias
  VOLOHM_THROW_UNLESS(
      false,
      "criterion '" << text << "' is unknown; expected greedy or behaviour");
}

void ReplicateOptions::Validate() const {
  VOLOHM_THROW_UNLESS(trials > 0 && trials <= kMaxReplicateTrials,
                      "trials = " << trials << " is invalid; expected 1 to "
                                  << kMaxReplicateTrials);
  VOLOHM_THROW_UNLESS(
      threads > 0 && threads <= 256,
      "threads = " << threads << " is invalid; expected 1 to 256");
  VOLOHM_THROW_UNLESS(!agents.empty(),
                      "agents is empty; expected at least one agent");
  std::set<std::string> seen;
  for (const auto& name : agents) {
    const auto& known = learning::KnownAgentNames();
    VOLOHM_THROW_UNLESS(
        std::find(known.begin(), known.end(), name) != known.end(),
        "unknown agent '" << name << "'; expected one of fixed, random, "
                          << "volitional, vdbe, ph-reset, dyna-q, dyna-q-plus");
    VOLOHM_THROW_UNLESS(seen.insert(name).second,
                        "agent '" << name << "' is listed twice");
  }
  VOLOHM_THROW_UNLESS(!budget || *budget > 0,
                      "budget = " << budget.value_or(0)
                                  << " is invalid; expected > 0 episodes");
  VOLOHM_THROW_UNLESS(max_episode_steps >= 0,
                      "max_episode_steps = " << max_episode_steps
                                             << " is invalid; expected > 0 "
                                             << "(0: Gymnasium's cap)");
  VOLOHM_THROW_UNLESS(
      mastery.k > 0,
      "mastery.k = " << mastery.k << " is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(
      mastery.min_episodes >= 0,
      "mastery.min_episodes = " << mastery.min_episodes
                                << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(
      mastery.max_episodes >= mastery.min_episodes && mastery.max_episodes > 0,
      "mastery.max_episodes = " << mastery.max_episodes
                                << " is invalid; expected > 0 and >= "
                                << "mastery.min_episodes");
  VOLOHM_THROW_UNLESS(greedy_k > 0,
                      "greedy.k = " << greedy_k << " is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(greedy_tolerance) && greedy_tolerance >= 0 &&
          greedy_tolerance < 1,
      "greedy.tolerance = " << greedy_tolerance
                            << " is invalid; expected a value in [0, 1)");
  VOLOHM_THROW_UNLESS(
      behaviour_window > 0,
      "behaviour.window = " << behaviour_window << " is invalid; expected > 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(behaviour_threshold),
      "behaviour.threshold = " << behaviour_threshold
                               << " is invalid; expected finite");
  VOLOHM_THROW_UNLESS(
      mi_window > 0,
      "metrics.mi_window = " << mi_window << " is invalid; expected > 0");
  sampen.Validate();  // bounds m before m + 1 is formed
  VOLOHM_THROW_UNLESS(sampen_window > sampen.m + 1 &&
                          sampen_window <= core::kMaxSampleEntropyWindow,
                      "metrics.sampen_window = "
                          << sampen_window
                          << " is invalid; expected > m + 1 = " << sampen.m + 1
                          << " and at most " << core::kMaxSampleEntropyWindow);
  VOLOHM_THROW_UNLESS(entropy_window > 0, "metrics.entropy_window = "
                                              << entropy_window
                                              << " is invalid; expected > 0");
  sampen.Validate();
  VOLOHM_THROW_UNLESS(min_post_episodes >= 0,
                      "min_post_episodes = " << min_post_episodes
                                             << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(pre_trace_episodes >= 0,
                      "pre_trace_episodes = " << pre_trace_episodes
                                              << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(bootstrap_resamples >= 10 &&
                          bootstrap_resamples <= kMaxBootstrapResamples,
                      "bootstrap_resamples = " << bootstrap_resamples
                                               << " is invalid; expected 10 to "
                                               << kMaxBootstrapResamples);
  VOLOHM_THROW_UNLESS(event.automatic || !event.cells.empty(),
                      "event has no cells; expected a list of cells or auto");
  agent.Validate();
  ResolvedLearner().Validate();
  ResolvedEnvironment().Validate();
}

int ReplicateOptions::ResolvedBudget() const {
  if (budget) return *budget;
  return protocol == Protocol::kReleased ? 50 : 1000;
}

learning::QLearnerOptions ReplicateOptions::ResolvedLearner() const {
  learning::QLearnerOptions learner = agent.learner;
  const bool released = protocol == Protocol::kReleased;
  learner.tie_break = tie_break.value_or(
      released ? learning::TieBreak::kFirst : learning::TieBreak::kRandom);
  learner.mask_terminals = mask_terminals.value_or(!released);
  return learner;
}

learning::FrozenLakeOptions ReplicateOptions::ResolvedEnvironment() const {
  learning::FrozenLakeOptions env;
  env.slippery = slippery;
  env.success_rate = success_rate;
  env.max_episode_steps = max_episode_steps > 0
                              ? max_episode_steps
                              : learning::RegisteredStepCap(map);
  return env;
}

core::TileMap LoadReplicateMap(const std::string& map) {
  if (map == "4x4" || map == "8x8") return core::NamedFrozenLakeMap(map);
  return core::LoadFrozenLakeMap(map);
}

void ValidateEventCells(const core::TileMap& map, const std::vector<int>& cells,
                        const std::string& source) {
  core::TileMap changed = map;
  for (const int cell : cells) {
    VOLOHM_THROW_UNLESS(cell >= 0 && cell < map.size(),
                        source << ": event cell " << cell
                               << " lies outside the " << map.rows() << "x"
                               << map.cols() << " map; expected a state in [0, "
                               << map.size() - 1 << "]");
    const core::Tile tile = map[cell];
    VOLOHM_THROW_UNLESS(
        tile != core::Tile::kStart && tile != core::Tile::kGoal,
        source << ": event cell " << cell << " " << map.CellOf(cell)
               << " is the " << (tile == core::Tile::kStart ? "start" : "goal")
               << "; expected a frozen tile");
    changed[cell] = core::Tile::kHole;
  }
  VOLOHM_THROW_UNLESS(
      core::ShortestRouteLength(changed) >= 0,
      source << ": the event disconnects the goal from the start; expected the "
                "goal to stay reachable by another route");
}

namespace {
// The whole of `text` as an int, or nothing.
std::optional<int> ParseWholeInt(const std::string& text) {
  try {
    size_t used = 0;
    const int value = std::stoi(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}
}  // namespace

EventSpec ParseEventSpec(const std::string& text, const core::TileMap& map) {
  EventSpec spec;
  spec.cells.clear();
  if (text == "auto") {
    spec.automatic = true;
    return spec;
  }
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ',')) {
    const size_t colon = item.find(':');
    std::optional<int> cell;
    if (colon == std::string::npos) {
      cell = ParseWholeInt(item);
    } else {
      const auto row = ParseWholeInt(item.substr(0, colon));
      const auto col = ParseWholeInt(item.substr(colon + 1));
      if (row && col) {
        VOLOHM_THROW_UNLESS(map.Contains({*row, *col}),
                            "--event: cell " << item << " lies outside the "
                                             << map.rows() << "x" << map.cols()
                                             << " map");
        cell = map.Index({*row, *col});
      }
    }
    VOLOHM_THROW_UNLESS(cell.has_value(),
                        "--event: '"
                            << item << "' is not a cell; expected a "
                            << "state index (9), row:col (2:1) or auto");
    spec.cells.push_back(*cell);
  }
  VOLOHM_THROW_UNLESS(
      !spec.cells.empty(),
      "--event: '" << text << "' names no cell; expected a list or auto");
  return spec;
}

}  // namespace volohm::replicate
