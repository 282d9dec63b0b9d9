#include "navigation/flight_controllers.h"

#include <algorithm>
#include <cmath>

#include "learning/agent_factory.h"
#include "learning/episode.h"
#include "navigation/flight_cube_route.h"
#include "navigation/internal/controller_support.h"
#include "navigation/value_prior.h"
#include "planning/ompl_planner_3d.h"
#include "planning/path_check.h"

namespace volohm::navigation {
namespace {

using internal::Now;
using internal::Timed;

// A trip ends after this many pieces (a guard against a planner that
// circles; a straight piece is at most scan_spacing metres).
constexpr int kMaxPiecesPerTrip = 1000;
// A trip's plan may fail on a belief that has just seen the change: the
// drone scans again and retries this many times before the trip is given up.
constexpr int kPlanTries = 3;

planning::OmplPlanner3dOptions PlannerOptions(const FlightOptions& options,
                                              const FlightWorld& world,
                                              planning::PlannerKind kind,
                                              uint64_t seed) {
  planning::OmplPlanner3dOptions ompl;
  const mapping::CellFrame3d& f = world.frame();
  ompl.planner = kind;
  ompl.bounds_min = f.origin;
  ompl.bounds_max = f.origin + f.Size();
  ompl.motion_resolution = world.motion_resolution();
  ompl.time_limit = options.settings.planner_time_limit;
  ompl.max_iterations = options.settings.planner_iterations;
  ompl.seed = seed;
  return ompl;
}

// The cubes a path crosses, in order, each once in a row. With face moves
// only (no diagonals), a step that changes several axes at once gets the
// cubes between, one axis at a time (a cube the belief does not know to be
// blocked first), so that every step is a move.
std::vector<core::Cell3> CubesAlong(const std::vector<Eigen::Vector3d>& path,
                                    const FlightWorld& world) {
  std::vector<core::Cell3> cubes;
  const double step = world.frame().cell_size / 8;
  const auto& cells = world.abstraction().cells();
  const auto known_blocked = [&](core::Cell3 c) {
    return cells.at(c) == mapping::CellState::kBlocked;
  };
  const auto add = [&](const Eigen::Vector3d& p) {
    const auto cube = world.frame().CellAt(p);
    if (!cube || (!cubes.empty() && cubes.back() == *cube)) return;
    while (!world.scenario().diagonal && !cubes.empty()) {
      const core::Cell3 prev = cubes.back();
      const int axes = (prev.layer != cube->layer) + (prev.row != cube->row) +
                       (prev.col != cube->col);
      if (axes <= 1) break;
      // Each one-axis step towards the cube; the first not known blocked.
      std::vector<core::Cell3> options;
      if (prev.col != cube->col)
        options.push_back({prev.layer, prev.row, cube->col});
      if (prev.row != cube->row)
        options.push_back({prev.layer, cube->row, prev.col});
      if (prev.layer != cube->layer) {
        options.push_back({cube->layer, prev.row, prev.col});
      }
      core::Cell3 next = options.front();
      for (const core::Cell3& o : options) {
        if (!known_blocked(o)) {
          next = o;
          break;
        }
      }
      cubes.push_back(next);
    }
    cubes.push_back(*cube);
  };
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = std::max(
        1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / step)));
    for (int k = 0; k < n; ++k) {
      add(path[i] + (path[i + 1] - path[i]) * (double(k) / n));
    }
  }
  if (!path.empty()) add(path.back());
  return cubes;
}

FlightEventRecord Record(const mapping::OmEvent3d& event, bool after_change,
                         const FlightTruths& truths) {
  FlightEventRecord record;
  record.time = event.detected_time;
  record.after_change = after_change;
  for (const mapping::CellChange3& change : event.cells) {
    record.cells.push_back(change.cell);
    record.turned_blocked.push_back(change.blocked);
    record.detection |= after_change && truths.NearChange(change.cell);
  }
  return record;
}

// The events' verdicts into the result's counts.
void CountEvents(FlightControllerResult& result) {
  for (const FlightEventRecord& e : result.events) {
    if (e.detection) {
      if (result.detections++ == 0) {
        result.detection_latency = e.time - result.change_time;
      }
    } else if (e.after_change) {
      ++result.false_alarms_after;
    } else {
      ++result.false_alarms_before;
    }
  }
}

void CopyFinalState(const FlightOptions& options, const FlightWorld& world,
                    FlightControllerResult& result) {
  if (options.settings.keep_beliefs) {
    result.belief_after =
        std::make_shared<const mapping::WorldModel>(world.belief());
  }
  result.sensing_ms = world.timings().sensing_ms;
  result.mapping_ms = world.timings().mapping_ms;
  result.checking_ms = world.timings().checking_ms;
  result.belief_changes = world.belief_log();
}

}  // namespace

namespace {

int FewestCertain(const FlightWorld& world) {
  const double margin = world.scenario().voxel_size;
  return FlightEdges(world, margin)
      .FewestSubgoals(world.scenario().start, world.goal());
}

}  // namespace

FlightTruths::FlightTruths(const FlightWorld& before_change,
                           const FlightWorld& after_change)
    : before(before_change),
      after(after_change),
      fewest_before(FewestCertain(before_change)),
      fewest_after(FewestCertain(after_change)),
      optimum_after(after_change) {}

bool FlightTruths::NearChange(core::Cell3 cell) const {
  const core::Grid3<uint8_t>& a = before.blocked();
  const core::Grid3<uint8_t>& b = after.blocked();
  for (int dl = -1; dl <= 1; ++dl) {
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const core::Cell3 n{cell.layer + dl, cell.row + dr, cell.col + dc};
        if (a.Contains(n) && a.at(n) != b.at(n)) return true;
      }
    }
  }
  return false;
}

// ---------------------------------------------------------------- planner

FlightPlanner::FlightPlanner(const FlightOptions& options,
                             const FlightTruths& truths)
    : options_(options), truths_(truths) {}

FlightPlanner::~FlightPlanner() = default;

FlightControllerResult FlightPlanner::Run(
    const NavController& spec, const std::function<void(long)>& progress) {
  const double t0 = Now();
  const FlightScenario& s = options_.scenario;
  const NavOptions& settings = options_.settings;
  FlightWorld world(s,
                    core::DeriveSeed(settings.seed, "navigate", "sensor", 0));
  // OMPL in R3, or A* over the belief's cubes (planner:astar).
  const bool over_cubes = spec.planner == planning::PlannerKind::kAStar;
  std::unique_ptr<planning::OmplPlanner3d> ompl;
  if (!over_cubes) {
    ompl = std::make_unique<planning::OmplPlanner3d>(
        world.checker(),
        PlannerOptions(options_, world, spec.planner,
                       core::DeriveSeed(settings.seed, "navigate",
                                        "planner:" + spec.name, 0)));
  }
  FlightControllerResult result;
  result.controller = spec;
  result.mastered = true;
  int trip = -1;  // the trips after the change: 0 is the change's
  int pieces = 0;
  const auto record = [&](const mapping::OmEvent3d& event) {
    result.events.push_back(Record(event, world.events_applied(), truths_));
  };
  const auto plan = [&]() -> std::vector<Eigen::Vector3d> {
    for (int attempt = 0; attempt < kPlanTries; ++attempt) {
      if (attempt > 0) {
        if (auto event = world.Scan()) record(*event);
      }
      if (over_cubes) {
        std::vector<Eigen::Vector3d> route = Timed(result.planning_ms, [&] {
          return CubeRouteOnBelief(world, world.position());
        });
        if (!route.empty()) return route;
        continue;
      }
      const planning::PlanResult3d plan = Timed(result.planning_ms, [&] {
        return ompl->Plan({world.position(), world.Centre(world.goal())});
      });
      if (plan.solved()) return plan.path;
    }
    return {};
  };
  // Flies one trip from where the drone stands to the goal; true when it
  // arrives. Applies the change once the first trip has covered
  // `route_fraction` of its first plan.
  const auto fly = [&]() {
    std::vector<Eigen::Vector3d> path = plan();
    if (path.empty()) return false;
    const double first_length = planning::PathLength(path);
    const double trip_start = world.odometer();
    size_t next = 1;
    for (int piece = 0; piece < kMaxPiecesPerTrip; ++piece) {
      if (next >= path.size()) return true;
      const Eigen::Vector3d to = path[next];
      const Eigen::Vector3d gap = to - world.position();
      const Eigen::Vector3d target =
          gap.norm() <= s.scan_spacing
              ? to
              : Eigen::Vector3d(world.position() +
                                gap.normalized() * s.scan_spacing);
      const FlightMoveResult move = world.MoveTo(target);
      ++pieces;
      for (const mapping::OmEvent3d& event : move.events) record(event);
      result.trajectory.push_back({world.time(), world.position(), trip});
      if ((world.position() - to).norm() < 1e-9) ++next;
      if (!world.events_applied() &&
          world.odometer() - trip_start >=
              s.timing.route_fraction * first_length) {
        result.scans_before = world.scans();
        world.ApplyEvents();
        result.change_time = world.time();
        trip = 0;
        return false;  // the change's trip begins where the drone is
      }
      // The rest of the path, re-checked on the belief after each scan.
      bool valid = move.outcome == FlightMoveResult::Outcome::kArrived;
      Timed(result.planning_ms, [&] {
        for (size_t i = next; valid && i < path.size(); ++i) {
          const Eigen::Vector3d& from =
              i == next ? world.position() : path[i - 1];
          valid = world.FeasibleOnBelief(from, path[i]);
        }
      });
      if (valid) continue;
      if (world.events_applied()) ++result.replans;
      path = plan();
      if (path.empty()) return false;
      next = 1;
    }
    return false;
  };

  if (auto event = world.Scan()) record(*event);
  const bool arrived_before = fly();
  if (arrived_before || !world.events_applied()) {
    // The route was too short for the change to meet it, or no plan was
    // found: the change never came.
    result.post_time = NAN;
  } else {
    const long collisions_before = world.collisions();
    const int budget = 1 + settings.planner_trips;
    for (trip = 0; trip < budget; ++trip) {
      if (trip > 0) {
        world.Teleport(world.Centre(s.start));
        if (auto event = world.Scan()) record(*event);
      }
      const Eigen::Vector3d from = world.position();
      const double optimum = truths_.optimum_after.LengthFrom(from);
      const double start_odometer = world.odometer();
      ++result.trips;
      const bool arrived = fly();
      result.path_length = arrived ? world.odometer() - start_odometer : NAN;
      result.optimal_length = optimum;
      if (arrived && std::isfinite(optimum) &&
          result.path_length <=
              (1 + settings.planner_recovery_tolerance) * optimum) {
        result.recovered = true;
        result.recovery_time = world.time() - result.change_time;
        result.route_after = {from};
        for (const FlightTrajectoryPoint& p : result.trajectory) {
          if (p.episode == trip) result.route_after.push_back(p.position);
        }
        break;
      }
    }
    result.collisions = world.collisions() - collisions_before;
    result.post_time = world.time() - result.change_time;
  }
  if (progress) progress(options_.EpisodeBudget());
  result.decisions = pieces;
  CountEvents(result);
  CopyFinalState(options_, world, result);
  result.compute_ms = Now() - t0;
  return result;
}

// ---------------------------------------------------------------- learner

FlightLearner::FlightLearner(const FlightOptions& options,
                             const std::string& rule,
                             const FlightTruths& truths)
    : options_(options),
      truths_(truths),
      world_(std::make_unique<FlightWorld>(
          options.scenario,
          core::DeriveSeed(options.settings.seed, "navigate", "sensor", 0))),
      env_(std::make_unique<SubgoalFlightEnv>(*world_,
                                              options.settings.rewards)),
      agent_(learning::MakeAgent(rule, env_->NumStates(), env_->NumActions(),
                                 options.settings.LearnerAgentConfig())),
      rng_(core::DeriveSeed(options.settings.seed, "navigate",
                            "learner:" + rule, 0)) {}

FlightLearner::FlightLearner(const FlightLearner& other)
    : options_(other.options_),
      truths_(other.truths_),
      world_(other.world_->Fork()),
      env_(std::make_unique<SubgoalFlightEnv>(*world_,
                                              other.options_.settings.rewards)),
      agent_(other.agent_),
      rng_(other.rng_),
      result_(other.result_),
      episode_(other.episode_),
      triggers_seen_(other.triggers_seen_),
      pretrain_ms_(other.pretrain_ms_) {}

FlightLearner::~FlightLearner() = default;

void FlightLearner::Pretrain(const std::function<void(long)>& progress) {
  const double t0 = Now();
  const NavEventTiming& timing = options_.scenario.timing;
  const int fewest = truths_.fewest_before;
  int streak = 0;
  while (result_.pre_episodes < timing.max_episodes) {
    RunEpisode(false, progress);
    ++result_.pre_episodes;
    streak = Masters(Greedy(truths_.before), fewest) ? streak + 1 : 0;
    if (streak >= timing.mastery_streak &&
        result_.pre_episodes >= timing.min_episodes) {
      result_.mastered = true;
      break;
    }
  }
  if (progress) progress(timing.max_episodes - result_.pre_episodes);
  agent_.OnMastery();
  result_.route_before = Centres(Greedy(truths_.before).cells);
  pretrain_ms_ = Now() - t0;
}

FlightControllerResult FlightLearner::Run(
    const NavController& spec, const std::function<void(long)>& progress) {
  const double t0 = Now();
  FlightControllerResult& result = result_;
  result.controller = spec;
  result.scans_before = world_->scans();
  world_->ApplyEvents();
  result.change_time = world_->time();
  const long collisions_before = world_->collisions();
  const core::Cell3 start = options_.scenario.start;
  const int fewest = truths_.fewest_after;
  result.optimal_length =
      truths_.optimum_after.LengthFrom(world_->Centre(start));
  const int budget = options_.EpisodeBudget();
  int streak = 0;
  GreedyRoute route;
  for (int p = 0; p < budget; ++p) {
    const NavEpisodeRecord record = RunEpisode(true, progress);
    result.hazards += record.outcome != "goal" && record.outcome != "truncated";
    route = Greedy(truths_.after);
    streak = Masters(route, fewest) ? streak + 1 : 0;
    if (streak >= options_.scenario.timing.mastery_streak) {
      if (progress) progress(budget - (p + 1));
      result.recovered = true;
      result.recovery_episodes = p + 1;
      result.recovery_time = world_->time() - result.change_time;
      break;
    }
  }
  result.path_length = route.reached ? route.length : NAN;
  result.route_after = Centres(route.cells);
  result.collisions = world_->collisions() - collisions_before;
  result.post_time = world_->time() - result.change_time;
  CountEvents(result);
  CopyFinalState(options_, *world_, result);
  result.compute_ms = pretrain_ms_ + (Now() - t0);
  return result;
}

FlightLearner::GreedyRoute FlightLearner::Greedy(
    const FlightEdges& edges) const {
  const learning::QLearner& q = agent_.learner();
  GreedyRoute route;
  core::Cell3 cell = options_.scenario.start;
  route.cells.push_back(cell);
  std::vector<int> best(q.num_actions());
  for (int step = 0; step < env_->NumStates(); ++step) {
    if (cell == world_->goal()) {
      route.reached = true;
      break;
    }
    const int s = env_->StateOf(cell);
    q.GreedyActions(s, best.data());
    if (!edges.Clear(s, best[0])) break;
    const core::Cell3 next = env_->Target(cell, best[0]);
    if (std::find(route.cells.begin(), route.cells.end(), next) !=
        route.cells.end()) {
      break;
    }
    route.length += (world_->Centre(next) - world_->Centre(cell)).norm();
    route.cells.push_back(next);
    cell = next;
  }
  return route;
}

NavEpisodeRecord FlightLearner::RunEpisode(
    bool after_change, const std::function<void(long)>& progress) {
  const NotifyLevel notify = options_.settings.notify;
  const auto on_step = [&](int, int) {
    for (const mapping::OmEvent3d& event : env_->TakeEvents()) {
      result_.events.push_back(Record(event, after_change, truths_));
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
  result_.episodes.push_back(record);
  if (progress) progress(1);
  return record;
}

std::vector<int> FlightLearner::StatesNear(
    const mapping::OmEvent3d& event) const {
  const int r = options_.settings.local_radius;
  std::vector<int> states;
  for (int s = 0; s < env_->NumStates(); ++s) {
    const core::Cell3 cell = env_->CellOf(s);
    for (const mapping::CellChange3& change : event.cells) {
      if (std::abs(cell.layer - change.cell.layer) <= r &&
          std::abs(cell.row - change.cell.row) <= r &&
          std::abs(cell.col - change.cell.col) <= r) {
        states.push_back(s);
        break;
      }
    }
  }
  return states;
}

std::vector<Eigen::Vector3d> FlightLearner::Centres(
    const std::vector<core::Cell3>& cells) const {
  std::vector<Eigen::Vector3d> centres;
  for (const core::Cell3& c : cells) centres.push_back(world_->Centre(c));
  return centres;
}

// ---------------------------------------------------------------- hybrid

void FlightHybrid::OnEventAfterChange() {
  if (!reseeded_) reseeded_ = ApplyPlannerPrior();
}

bool FlightHybrid::ApplyPlannerPrior() {
  planning::OmplPlanner3d planner(
      world().checker(),
      PlannerOptions(options(), world(), planning::PlannerKind::kRrtConnect,
                     core::DeriveSeed(options().settings.seed, "navigate",
                                      "hybrid-planner", 0)));
  const FlightScenario& s = options().scenario;
  const planning::PlanResult3d plan = Timed(result().planning_ms, [&] {
    return planner.Plan(
        {world().Centre(s.start), world().Centre(world().goal())});
  });
  if (!plan.solved()) return false;
  learning::QLearner& q = agent().mutable_learner();
  const SubgoalGraph graph = env().Graph();
  CapValuesByBelief(q, graph, options().settings.rewards);
  std::vector<int> route;
  for (const core::Cell3& c : CubesAlong(plan.path, world())) {
    route.push_back(env().StateOf(c));
  }
  SeedRoute(q, graph, options().settings.rewards, route);
  return true;
}

}  // namespace volohm::navigation
