#include "navigation/learner_controller.h"

#include <algorithm>
#include <cmath>

#include "learning/agent_factory.h"
#include "learning/episode.h"
#include "navigation/change_attribution.h"
#include "navigation/internal/controller_support.h"
#include "navigation/value_prior.h"

namespace volohm::navigation {
namespace {

using internal::Centres;
using internal::Now;
using internal::OptimalLength;

constexpr double kSqrt2 = 1.4142135623730951;

}  // namespace

LearnerController::LearnerController(const NavOptions& options,
                                     const std::string& rule)
    : options_(options),
      world_(std::make_unique<NavWorld>(
          options.scenario,
          core::DeriveSeed(options.seed, "navigate", "sensor", 0))),
      env_(std::make_unique<SubgoalNavEnv>(*world_, options.rewards)),
      agent_(learning::MakeAgent(rule, env_->NumStates(), env_->NumActions(),
                                 options.LearnerAgentConfig())),
      rng_(core::DeriveSeed(options.seed, "navigate", "learner:" + rule, 0)) {}

LearnerController::LearnerController(const LearnerController& other)
    : options_(other.options_),
      world_(other.world_->Fork()),
      env_(std::make_unique<SubgoalNavEnv>(*world_, other.options_.rewards)),
      agent_(other.agent_),
      rng_(other.rng_),
      result_(other.result_),
      episode_(other.episode_),
      triggers_seen_(other.triggers_seen_),
      pretrain_ms_(other.pretrain_ms_) {}

LearnerController::~LearnerController() = default;

void LearnerController::Pretrain(const std::function<void(long)>& progress) {
  const double t0 = Now();
  const NavScenario& s = options_.scenario;
  const double optimal_before = OptimalLength(*world_);
  const core::Grid<uint8_t> initial = world_->TrueBlockedCells();
  int streak = 0;
  while (result_.pre_episodes < s.timing.max_episodes) {
    RunEpisode(Phase::kBeforeChange, progress);
    ++result_.pre_episodes;
    const GreedyRoute route = Greedy(initial);
    streak = route.IsShortestFor(optimal_before) ? streak + 1 : 0;
    if (streak >= s.timing.mastery_streak &&
        result_.pre_episodes >= s.timing.min_episodes) {
      result_.mastered = true;
      break;
    }
  }
  if (progress) progress(s.timing.max_episodes - result_.pre_episodes);
  agent_.OnMastery();
  result_.route_before = Centres(*world_, Greedy(initial).cells);
  pretrain_ms_ = Now() - t0;
}

NavControllerResult LearnerController::Run(
    const NavController& spec, const std::function<void(long)>& progress) {
  const double t0 = Now();
  const NavScenario& s = options_.scenario;
  NavControllerResult& result = result_;
  result.controller = spec;
  result.belief_octree_before = internal::KeptBelief(options_, *world_);
  const long scans_before = world_->scans();
  world_->ApplyEvents();
  const double change_time = world_->time();
  result.change_time = change_time;
  odometer_at_change_ = world_->odometer();
  const long collisions_before = world_->collisions();
  const core::Grid<uint8_t> changed = world_->TrueBlockedCells();
  result.optimal_length = OptimalLength(*world_);
  result.goal_optimum = result.optimal_length;  // its next episode's start
  const int budget = options_.EpisodeBudget();
  int streak = 0;
  for (int p = 0; p < budget; ++p) {
    const NavEpisodeRecord record = RunEpisode(Phase::kAfterChange, progress);
    const GreedyRoute route = Greedy(changed);
    streak = route.IsShortestFor(result.optimal_length) ? streak + 1 : 0;
    result.hazards += record.outcome != "goal" && record.outcome != "truncated";
    if (streak >= s.timing.mastery_streak) {
      if (progress) progress(budget - (p + 1));
      result.recovered = true;
      result.recovery_episodes = p + 1;
      result.recovery_time = world_->time() - change_time;
      result.path_length = route.length;
      result.route_after = Centres(*world_, route.cells);
      break;
    }
  }
  if (!result.recovered) {
    result.route_after = Centres(*world_, Greedy(changed).cells);
  }
  result.detection = AttributeEvents(s, change_time, scans_before,
                                     result.trajectory, result.events);
  result.collisions = world_->collisions() - collisions_before;
  result.post_time = world_->time() - change_time;
  result.belief_octree_after = internal::KeptBelief(options_, *world_);
  internal::CopyFinalState(*world_, result);
  result.compute_ms = pretrain_ms_ + (Now() - t0);
  return result;
}

LearnerController::GreedyRoute LearnerController::Greedy(
    const core::Grid<uint8_t>& blocked) const {
  const learning::QLearner& q = agent_.learner();
  GreedyRoute route;
  core::Cell cell = world_->scenario().start;
  route.cells.push_back(cell);
  std::vector<int> best(q.num_actions());
  for (int step = 0; step < blocked.size(); ++step) {
    if (cell == world_->goal()) {
      route.reached = true;
      break;
    }
    q.GreedyActions(env_->StateOf(cell), best.data());
    const core::Cell next = env_->Target(cell, best[0]);
    if (!blocked.Contains(next) || blocked.at(next) ||
        std::find(route.cells.begin(), route.cells.end(), next) !=
            route.cells.end()) {
      break;
    }
    const bool diagonal = next.row != cell.row && next.col != cell.col;
    route.length += (diagonal ? kSqrt2 : 1.0) * world_->frame().cell_size;
    route.cells.push_back(next);
    cell = next;
  }
  return route;
}

NavEpisodeRecord LearnerController::RunEpisode(
    Phase phase, const std::function<void(long)>& progress) {
  const bool after_change = phase == Phase::kAfterChange;
  const NotifyLevel notify = options_.notify;
  const auto on_step = [&](int, int) {
    for (const mapping::OmEvent& event : env_->TakeEvents()) {
      result_.events.push_back(internal::Record(event));
      if (notify == NotifyLevel::kNone) continue;
      if (notify == NotifyLevel::kCells) {
        agent_.OnOmEventAt(StatesNear(event));
      } else {
        agent_.OnOmEvent();
      }
      if (after_change) OnEventAfterChange();
    }
    result_.trajectory.push_back(
        {world_->time(), world_->position(), episode_});
  };
  const learning::EpisodeOutcome outcome =
      learning::RunEpisode(*env_, agent_, rng_, on_step);
  // Told nothing, a learner knows of a change when its own detector fires.
  const int triggers = agent_.rule().triggers();
  if (notify == NotifyLevel::kNone && after_change &&
      triggers > triggers_seen_) {
    OnEventAfterChange();
  }
  triggers_seen_ = triggers;
  NavEpisodeRecord record;
  record.index = episode_++;
  record.post_event = after_change;
  record.episode_return = outcome.episode_return;
  record.steps = outcome.steps;
  result_.decisions += outcome.steps;
  record.epsilon = agent_.episode_epsilon();
  record.outcome = SubgoalOutcomeName(env_->last_outcome());
  if (!IsHazard(env_->last_outcome()) &&
      env_->last_outcome() != SubgoalOutcome::kGoal) {
    record.outcome = "truncated";
  }
  record.sim_time = world_->time();
  if (after_change && record.outcome == "goal" &&
      std::isnan(result_.goal_distance)) {
    result_.goal_distance = world_->odometer() - odometer_at_change_;
  }
  result_.episodes.push_back(record);
  if (progress) progress(1);
  return record;
}

std::vector<int> LearnerController::StatesNear(
    const mapping::OmEvent& event) const {
  const int r = options_.local_radius;
  std::vector<int> states;
  for (int s = 0; s < env_->NumStates(); ++s) {
    const core::Cell cell = env_->CellOf(s);
    for (const mapping::CellChange& change : event.cells) {
      if (std::abs(cell.row - change.cell.row) <= r &&
          std::abs(cell.col - change.cell.col) <= r) {
        states.push_back(s);
        break;
      }
    }
  }
  return states;
}

void HybridController::OnEventAfterChange() {
  if (!reseeded_) reseeded_ = ApplyPlannerPrior();
}

bool HybridController::ApplyPlannerPrior() {
  planning::OmplPlanner planner(
      world().checker(),
      internal::PlannerOptions(
          options(), world(),
          core::DeriveSeed(options().seed, "navigate", "hybrid-planner", 0)));
  const planning::PlanResult plan = internal::Timed(result().planning_ms, [&] {
    return planner.Plan({world().Centre(options().scenario.start),
                         world().Centre(world().goal())});
  });
  if (!plan.solved()) return false;
  learning::QLearner& q = agent().mutable_learner();
  CapValuesByBelief(q, env());
  SeedRoute(q, env(), internal::CellsAlong(plan.path, world()));
  return true;
}

}  // namespace volohm::navigation
