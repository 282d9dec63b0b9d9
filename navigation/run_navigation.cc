#include "navigation/run_navigation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

#include "core/check.h"
#include "core/memory_budget.h"
#include "core/rng.h"
#include "core/split.h"
#include "learning/episode.h"
#include "navigation/value_prior.h"
#include "planning/grid_astar.h"
#include "planning/ompl_planner.h"
#include "planning/path_check.h"
#include "planning/replanner.h"

namespace volohm::navigation {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;

double Now() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Runs `f` and adds its wall time to `total_ms`.
template <typename F>
auto Timed(double& total_ms, F&& f) {
  const double start = Now();
  if constexpr (std::is_void_v<decltype(f())>) {
    f();
    total_ms += Now() - start;
  } else {
    auto value = f();
    total_ms += Now() - start;
    return value;
  }
}

// The world's timings and its belief at the end.
void CopyFinalState(const NavWorld& world, NavControllerResult& result) {
  result.sensing_ms = world.timings().sensing_ms;
  result.mapping_ms = world.timings().mapping_ms;
  result.checking_ms = world.timings().checking_ms;
  result.belief_after = world.abstraction().projection();
  result.belief_column_size = world.abstraction().column_size();
}

planning::Connectivity ConnectivityOf(const NavScenario& s) {
  return s.eight_connected ? planning::Connectivity::kEight
                           : planning::Connectivity::kFour;
}

// A* on the true cells, metres; NaN when the goal is cut off.
double OptimalLength(const NavWorld& world) {
  const auto r =
      planning::GridAStar(world.TrueBlockedCells(), world.scenario().start,
                          world.goal(), ConnectivityOf(world.scenario()));
  return r.found ? r.length * world.frame().cell_size : NAN;
}

// The planner is measured against the octile optimum (8 neighbours, no
// corner cutting) on the true cells, from the cell of `from` to the goal,
// metres.
double OctileLengthFrom(const NavWorld& world, const Eigen::Vector2d& from) {
  const auto cell = world.CellAt(from);
  if (!cell) return NAN;
  const auto r =
      planning::GridAStar(world.TrueBlockedCells(), *cell, world.goal(),
                          planning::Connectivity::kEight);
  return r.found ? r.length * world.frame().cell_size : NAN;
}

struct GreedyRoute {
  std::vector<core::Cell> cells;
  bool reached = false;
  double length = 0;  // metres
};

// The greedy policy's route from the start (first-index ties), on the true
// cells: it ends at the goal, at an obstacle, at a repeated cell, or off the
// grid.
GreedyRoute FollowGreedy(const learning::QLearner& q, const SubgoalNavEnv& env,
                         const NavWorld& world,
                         const core::Grid<uint8_t>& blocked) {
  GreedyRoute route;
  core::Cell cell = world.scenario().start;
  route.cells.push_back(cell);
  std::vector<int> best(q.num_actions());
  for (int step = 0; step < blocked.size(); ++step) {
    if (cell == world.goal()) {
      route.reached = true;
      break;
    }
    q.GreedyActions(env.StateOf(cell), best.data());
    const core::Cell next = env.Target(cell, best[0]);
    if (!blocked.Contains(next) || blocked.at(next) ||
        std::find(route.cells.begin(), route.cells.end(), next) !=
            route.cells.end()) {
      break;
    }
    const bool diagonal = next.row != cell.row && next.col != cell.col;
    route.length += (diagonal ? kSqrt2 : 1.0) * world.frame().cell_size;
    route.cells.push_back(next);
    cell = next;
  }
  return route;
}

bool IsShortest(const GreedyRoute& route, double optimum) {
  return route.reached && std::isfinite(optimum) &&
         std::abs(route.length - optimum) < 1e-6;
}

std::vector<Eigen::Vector2d> Centres(const NavWorld& world,
                                     const std::vector<core::Cell>& cells) {
  std::vector<Eigen::Vector2d> points;
  for (const core::Cell& c : cells) points.push_back(world.Centre(c));
  return points;
}

NavEventRecord Record(const mapping::OmEvent& event, const NavWorld& world) {
  NavEventRecord record;
  record.source = "map";
  record.detected_time = event.detected_time;
  if (world.events_applied()) {
    std::string type;
    for (const NavEvent& e : world.scenario().events) {
      const std::string name = NavEventKindName(e.kind);
      if (type.find(name) == std::string::npos) {
        type += (type.empty() ? "" : "+") + name;
      }
    }
    record.type = type;
    record.true_time = event.true_change_time;
    record.latency = event.latency();
  } else {
    record.type = "false_alarm";  // no change has happened yet
  }
  for (const mapping::CellChange& c : event.cells)
    record.cells.push_back(c.cell);
  return record;
}

// A copy of the world's belief when the options keep them, else null.
std::shared_ptr<const mapping::WorldModel> KeptBelief(const NavOptions& options,
                                                      const NavWorld& world) {
  if (!options.keep_beliefs) return nullptr;
  return std::make_shared<const mapping::WorldModel>(world.belief());
}

planning::OmplPlannerOptions PlannerOptions(const NavOptions& options,
                                            const NavWorld& world,
                                            uint64_t seed) {
  planning::OmplPlannerOptions ompl;
  const mapping::CellFrame& f = world.frame();
  ompl.bounds_min = {f.origin_x, f.origin_y};
  ompl.bounds_max =
      ompl.bounds_min + Eigen::Vector2d(f.cols, f.rows) * f.cell_size;
  ompl.motion_resolution = world.motion_resolution();
  ompl.time_limit = options.planner_time_limit;
  ompl.max_iterations = options.planner_iterations;
  ompl.seed = seed;
  return ompl;
}

// The cells a path crosses, in order, with a diagonal step split through a
// neighbour free on the belief when only 4 neighbours are actions.
std::vector<core::Cell> CellsAlong(const std::vector<Eigen::Vector2d>& path,
                                   const NavWorld& world) {
  std::vector<core::Cell> cells;
  const double step = world.frame().cell_size / 8;
  const auto add = [&](const Eigen::Vector2d& p) {
    const auto cell = world.CellAt(p);
    if (!cell || (!cells.empty() && cells.back() == *cell)) return;
    if (!cells.empty() && !world.scenario().eight_connected) {
      const core::Cell prev = cells.back();
      if (prev.row != cell->row && prev.col != cell->col) {
        const core::Cell a{cell->row, prev.col}, b{prev.row, cell->col};
        const bool a_free =
            world.abstraction().cells().at(a) != mapping::CellState::kBlocked;
        cells.push_back(a_free ? a : b);
      }
    }
    cells.push_back(*cell);
  };
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 0; k < n; ++k)
      add(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
  }
  if (!path.empty()) add(path.back());
  return cells;
}

// A learner on its own copy of the world. Pre-training depends on the rule
// alone, so learners and hybrids with one rule share it: each goes on from
// its own fork of the pre-trained run (the same belief, values and random
// streams), and the difference after the change is the controller's alone.
class LearnerRun {
 public:
  LearnerRun(const NavOptions& options, const std::string& rule)
      : options_(options),
        world_(std::make_unique<NavWorld>(
            options.scenario,
            core::DeriveSeed(options.seed, "navigate", "sensor", 0))),
        env_(std::make_unique<SubgoalNavEnv>(*world_, options.rewards)),
        agent_(learning::MakeAgent(rule, env_->NumStates(), env_->NumActions(),
                                   options.agent)),
        rng_(core::DeriveSeed(options.seed, "navigate", "learner:" + rule, 0)) {
  }

  // A fork: everything copied, the environment rebuilt on the copied world.
  LearnerRun(const LearnerRun& other)
      : options_(other.options_),
        world_(other.world_->Fork()),
        env_(std::make_unique<SubgoalNavEnv>(*world_, other.options_.rewards)),
        agent_(other.agent_),
        rng_(other.rng_),
        result_(other.result_),
        episode_(other.episode_),
        pretrain_ms_(other.pretrain_ms_) {}

  // Before the event: to mastery, within [min, max] episodes.
  void Pretrain(const std::function<void()>& progress) {
    const double t0 = Now();
    const NavScenario& s = options_.scenario;
    const double optimal_before = OptimalLength(*world_);
    const core::Grid<uint8_t> initial = world_->TrueBlockedCells();
    int streak = 0;
    while (result_.pre_episodes < s.timing.max_episodes) {
      RunEpisode(nullptr, progress);
      ++result_.pre_episodes;
      const GreedyRoute route = Greedy(initial);
      streak = IsShortest(route, optimal_before) ? streak + 1 : 0;
      if (streak >= s.timing.mastery_streak &&
          result_.pre_episodes >= s.timing.min_episodes) {
        result_.mastered = true;
        break;
      }
    }
    agent_.OnMastery();
    result_.route_before = Centres(*world_, Greedy(initial).cells);
    pretrain_ms_ = Now() - t0;
  }

  // The event, then episodes until the greedy route is a shortest path of
  // the changed world `mastery_streak` times in a row.
  NavControllerResult Recover(const NavController& controller,
                              const std::function<void()>& progress) {
    const double t0 = Now();
    const NavScenario& s = options_.scenario;
    NavControllerResult& result = result_;
    result.controller = controller;
    result.belief_octree_before = KeptBelief(options_, *world_);
    world_->ApplyEvents();
    const double change_time = world_->time();
    const long collisions_before = world_->collisions();
    const core::Grid<uint8_t> changed = world_->TrueBlockedCells();
    result.optimal_length = OptimalLength(*world_);
    const int budget = options_.episodes > 0 ? options_.episodes : s.episodes;
    int streak = 0;
    for (int p = 0; p < budget; ++p) {
      const NavEpisodeRecord record = RunEpisode(&controller, progress);
      const GreedyRoute route = Greedy(changed);
      streak = IsShortest(route, result.optimal_length) ? streak + 1 : 0;
      result.hazards +=
          record.outcome != "goal" && record.outcome != "truncated";
      if (streak >= s.timing.mastery_streak) {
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
    result.collisions = world_->collisions() - collisions_before;
    result.post_time = world_->time() - change_time;
    result.belief_octree_after = KeptBelief(options_, *world_);
    CopyFinalState(*world_, result);
    result.compute_ms = pretrain_ms_ + (Now() - t0);
    return result;
  }

 private:
  GreedyRoute Greedy(const core::Grid<uint8_t>& blocked) const {
    return FollowGreedy(agent_.learner(), *env_, *world_, blocked);
  }

  // One episode; `controller` is null before the event.
  NavEpisodeRecord RunEpisode(const NavController* controller,
                              const std::function<void()>& progress) {
    const bool post = controller != nullptr;
    const auto on_step = [&](int, int) {
      for (const mapping::OmEvent& event : env_->TakeEvents()) {
        result_.events.push_back(Record(event, *world_));
        agent_.OnOmEventAt(StatesNear(event));
        if (post && controller->kind == NavControllerKind::kHybrid &&
            !reseeded_) {
          reseeded_ = ApplyPlannerPrior();
        }
      }
      result_.trajectory.push_back(
          {world_->time(), world_->position(), episode_});
    };
    const learning::EpisodeOutcome outcome =
        learning::RunEpisode(*env_, agent_, rng_, on_step);
    NavEpisodeRecord record;
    record.index = episode_++;
    record.post_event = post;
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
    result_.episodes.push_back(record);
    if (progress) progress();
    return record;
  }

  // The states within `local_radius` cells (Chebyshev) of the event's.
  std::vector<int> StatesNear(const mapping::OmEvent& event) const {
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

  // The hybrid's value prior from the planner's route over the belief, from
  // the start; false when the planner finds none.
  bool ApplyPlannerPrior() {
    planning::OmplPlanner planner(
        world_->checker(),
        PlannerOptions(
            options_, *world_,
            core::DeriveSeed(options_.seed, "navigate", "hybrid-planner", 0)));
    const planning::PlanResult plan = Timed(result_.planning_ms, [&] {
      return planner.Plan({world_->Centre(options_.scenario.start),
                           world_->Centre(world_->goal())});
    });
    if (!plan.solved()) return false;
    learning::QLearner& q = agent_.mutable_learner();
    CapValuesByBelief(q, *env_);
    SeedRoute(q, *env_, CellsAlong(plan.path, *world_));
    return true;
  }

  NavOptions options_;
  std::unique_ptr<NavWorld> world_;
  std::unique_ptr<SubgoalNavEnv> env_;
  learning::Agent agent_;
  core::Rng rng_;
  NavControllerResult result_;
  int episode_ = 0;
  bool reseeded_ = false;
  double pretrain_ms_ = 0;
};

// Whether the rest of `path`, from `position` through waypoint `from` on, is
// clear on the ground truth at the motion resolution.
bool ValidOnTruth(const std::vector<Eigen::Vector2d>& path, size_t from,
                  const Eigen::Vector2d& position, const NavWorld& world) {
  return !planning::FirstInvalidWaypoint(world.truth_checker(), path, from,
                                         position, world.motion_resolution());
}

NavControllerResult RunPlanner(const NavOptions& options,
                               const NavController& controller,
                               const std::function<void()>& progress) {
  const double t0 = Now();
  NavControllerResult result;
  result.controller = controller;
  result.mastered = true;
  const NavScenario& s = options.scenario;
  NavWorld world(s, core::DeriveSeed(options.seed, "navigate", "sensor", 0));
  planning::OmplPlanner planner(
      world.checker(), PlannerOptions(options, world,
                                      core::DeriveSeed(options.seed, "navigate",
                                                       controller.name, 0)));
  planning::Replanner replanner(planner, world.checker(), {});
  const Eigen::Vector2d goal = world.Centre(world.goal());
  if (auto event = world.Scan()) result.events.push_back(Record(*event, world));
  const planning::PlanResult first = Timed(result.planning_ms, [&] {
    return replanner.Start({world.position(), goal}, 0.0);
  });
  const double route_length = first.length;
  result.route_before = replanner.path();
  const int budget = options.episodes > 0 ? options.episodes : s.episodes;
  const double time_budget =
      budget * s.max_steps * s.cell_size / s.speed;  // as many subgoal moves
  double driven = 0, change_time = NAN;
  long collisions_before = 0;
  size_t next = 1;
  int attempts = 0;  // plans and replans, bounded by the budget
  const auto replan_from_here = [&] {
    ++attempts;
    if (world.events_applied()) ++result.replans;
    next = 1;
    return Timed(
               result.planning_ms,
               [&] {
                 return replanner.Start({world.position(), goal}, world.time());
               })
        .solved();
  };
  bool have_route = first.solved();
  while (have_route && world.time() < time_budget && attempts <= budget &&
         (world.position() - goal).norm() > 1e-6) {
    if (!world.events_applied() &&
        driven >= s.timing.route_fraction * route_length) {
      result.belief_octree_before = KeptBelief(options, world);
      world.ApplyEvents();
      change_time = world.time();
      collisions_before = world.collisions();
      if (ValidOnTruth(replanner.path(), next, world.position(), world)) {
        // The change missed the route: nothing to recover from.
        result.recovered = true;
        result.recovery_time = 0;
        result.route_after = replanner.path();
        result.path_length = route_length;
        result.optimal_length = OctileLengthFrom(world, world.Centre(s.start));
      }
    }
    if (next >= replanner.path().size()) {
      have_route = replan_from_here();
      continue;
    }
    // The next piece: at most a cell towards the next waypoint.
    const Eigen::Vector2d target = replanner.path()[next];
    const Eigen::Vector2d to = target - world.position();
    const Eigen::Vector2d stop =
        to.norm() <= s.cell_size
            ? target
            : Eigen::Vector2d(world.position() + to.normalized() * s.cell_size);
    const MoveResult move = world.MoveTo(stop);
    driven += move.distance;
    for (const mapping::OmEvent& e : move.events) {
      result.events.push_back(Record(e, world));
    }
    result.trajectory.push_back({world.time(), world.position(), -1});
    if (progress) progress();
    if (move.outcome == MoveResult::Outcome::kArrived && stop == target) ++next;
    bool replanned = false;
    ++result.decisions;
    if (const auto record = Timed(result.planning_ms, [&] {
          return replanner.Update(world.time(), world.position(), next);
        })) {
      ++attempts;
      if (world.events_applied()) ++result.replans;
      next = 1;
      replanned = true;
      have_route = record->status == planning::PlanStatus::kExact;
    } else if (move.outcome != MoveResult::Outcome::kArrived) {
      // Refused or stopped where the path looked clear: plan afresh.
      have_route = replan_from_here();
      replanned = true;
    }
    if (replanned && have_route && world.events_applied() &&
        !result.recovered &&
        ValidOnTruth(replanner.path(), 1, world.position(), world)) {
      result.recovered = true;
      result.recovery_time = world.time() - change_time;
      result.route_after = replanner.path();
      result.path_length = planning::PathLength(replanner.path());
      result.optimal_length = OctileLengthFrom(world, world.position());
    }
  }
  if (result.route_after.empty()) result.route_after = replanner.path();
  if (result.recovered && std::isnan(result.path_length)) {
    result.path_length = planning::PathLength(result.route_after);
  }
  result.collisions = world.collisions() - collisions_before;
  result.post_time = world.time() - change_time;
  result.belief_octree_after = KeptBelief(options, world);
  CopyFinalState(world, result);
  result.compute_ms = Now() - t0;
  return result;
}

}  // namespace

std::vector<NavController> ParseNavControllers(const std::string& list) {
  std::vector<NavController> controllers;
  for (const std::string& item : core::SplitCommaList(list)) {
    NavController c;
    const size_t colon = item.find(':');
    const std::string kind = item.substr(0, colon);
    if (colon != std::string::npos) c.rule = item.substr(colon + 1);
    if (kind == "planner") {
      c.kind = NavControllerKind::kPlanner;
      VOLOHM_THROW_UNLESS(
          colon == std::string::npos,
          "controller '" << item << "': the planner takes no rule");
      c.rule.clear();
    } else if (kind == "learner") {
      c.kind = NavControllerKind::kLearner;
    } else if (kind == "hybrid") {
      c.kind = NavControllerKind::kHybrid;
    } else {
      VOLOHM_THROW_UNLESS(false, "unknown controller '"
                                     << item
                                     << "'; expected planner, learner[:RULE] "
                                        "or hybrid[:RULE]");
    }
    if (c.kind != NavControllerKind::kPlanner) {
      const auto& names = learning::KnownAgentNames();
      VOLOHM_THROW_UNLESS(
          std::find(names.begin(), names.end(), c.rule) != names.end(),
          "controller '" << item << "': unknown rule '" << c.rule << "'");
    }
    c.name = item;
    controllers.push_back(c);
  }
  VOLOHM_THROW_UNLESS(!controllers.empty(),
                      "no controller in '" << list << "'");
  return controllers;
}

learning::AgentConfig NavOptions::DefaultNavAgentConfig() {
  learning::AgentConfig config;
  // Triggered by the map's Om events, not by a drop in return.
  config.volitional.trigger = learning::VolitionalTrigger::kOmEvent;
  // Optimistic initial values: unexplored subgoals look worth trying, so a
  // learner explores a map of hundreds of cells in tens of episodes rather
  // than random-walking to its first goal.
  config.learner.initial_q = 1.0;
  config.learner.gamma = 0.95;
  return config;
}

void NavOptions::Validate() const {
  scenario.Validate();
  ValidateSettings();
  // What grows with the scenario: two agents per learner or hybrid (its
  // pre-training and its recovering fork), and one belief per controller,
  // filled over the map's whole height band (about 28 bytes per leaf voxel).
  const double states = static_cast<double>(scenario.rows) * scenario.cols;
  const int actions = scenario.eight_connected ? 8 : 4;
  double bytes = 0;
  for (const NavController& c : controllers) {
    if (c.kind != NavControllerKind::kPlanner) {
      bytes += 2 * learning::AgentTableBytes(c.rule, states, actions);
    }
  }
  const double side = scenario.cell_size / scenario.voxel_size;
  const double layers =
      std::max(1.0, (scenario.z_max - scenario.z_min) / scenario.voxel_size);
  bytes += controllers.size() * states * side * side * layers * 28;
  std::ostringstream what;
  what << "scenario " << scenario.name << " (" << scenario.rows << " x "
       << scenario.cols << " cells, " << actions << " actions, "
       << controllers.size() << " controllers, voxels of "
       << scenario.voxel_size << " m)";
  core::RequireMemory(bytes, what.str());
}

void NavOptions::ValidateSettings() const {
  VOLOHM_THROW_UNLESS(!controllers.empty(), "no controller chosen");
  VOLOHM_THROW_UNLESS(episodes >= 0,
                      "episodes = " << episodes << ", expected >= 0");
  VOLOHM_THROW_UNLESS(
      planner_time_limit > 0 && std::isfinite(planner_time_limit),
      "planner time limit = " << planner_time_limit
                              << " s, expected a finite time > 0");
  VOLOHM_THROW_UNLESS(
      planner_iterations > 0,
      "planner iterations = " << planner_iterations << ", expected > 0");
  rewards.Validate();
  agent.Validate();
  VOLOHM_THROW_UNLESS(local_radius >= 0,
                      "local_radius = " << local_radius << ", expected >= 0");
}

NavResult RunNavigation(const NavOptions& options,
                        const std::function<void()>& progress) {
  options.Validate();
  planning::SeedOmplProcess(options.seed);
  NavResult result;
  result.options = options;
  {
    NavWorld world(options.scenario, 0);
    result.optimal_before = OptimalLength(world);
    result.truth_before = world.TrueBlockedCells();
    result.start_point = world.Centre(options.scenario.start);
    world.ApplyEvents();
    result.optimal_after = OptimalLength(world);
    result.truth_after = world.TrueBlockedCells();
    result.goal_point = world.Centre(world.goal());
  }
  // One pre-trained run per rule; every learner and hybrid recovers on a
  // fork of its rule's.
  std::map<std::string, LearnerRun> pretrained;
  for (const NavController& controller : options.controllers) {
    if (controller.kind == NavControllerKind::kPlanner) {
      result.controllers.push_back(RunPlanner(options, controller, progress));
      continue;
    }
    auto it = pretrained.find(controller.rule);
    if (it == pretrained.end()) {
      it = pretrained.try_emplace(controller.rule, options, controller.rule)
               .first;
      it->second.Pretrain(progress);
    }
    LearnerRun fork = it->second;
    result.controllers.push_back(fork.Recover(controller, progress));
  }
  return result;
}

}  // namespace volohm::navigation
