#include "navigation/planner_controller.h"

#include <cmath>
#include <memory>
#include <optional>
#include <set>

#include "core/rng.h"
#include "navigation/change_attribution.h"
#include "navigation/internal/controller_support.h"
#include "navigation/nav_world.h"
#include "navigation/planner_recovery.h"
#include "planning/grid_planner.h"
#include "planning/ompl_planner.h"
#include "planning/path_check.h"
#include "planning/replanner.h"

namespace volohm::navigation {
namespace {

// Whether the rest of `path`, from `position` through waypoint `from` on, is
// clear on the ground truth at the motion resolution.
bool ValidOnTruth(const std::vector<Eigen::Vector2d>& path, size_t from,
                  const Eigen::Vector2d& position, const NavWorld& world) {
  return !planning::FirstInvalidWaypoint(world.truth_checker(), path, from,
                                         position, world.motion_resolution());
}

// The length of `path` from `position` through waypoint `from` on.
double RemainingLength(const std::vector<Eigen::Vector2d>& path, size_t from,
                       const Eigen::Vector2d& position) {
  double length = (path[from] - position).norm();
  for (size_t i = from; i + 1 < path.size(); ++i) {
    length += (path[i + 1] - path[i]).norm();
  }
  return length;
}

// What the grid planners search: the belief's abstract cells, blocked where
// the abstraction says so or where a motion into the cell was refused on
// the belief (until a recovery forgets it), but for the robot's own.
class BeliefCells {
 public:
  explicit BeliefCells(const NavWorld& world) : world_(world) { Refresh(); }
  void Refresh() {
    cells_ = planning::BlockedCells(world_.abstraction().cells());
    for (const core::Cell& c : refused_) cells_.at(c) = 1;
    // The robot stands in its cell whatever the belief holds (an obstacle
    // found against its side inflates it): a plan starts there.
    if (const auto here = world_.CellAt(world_.position()))
      cells_.at(*here) = 0;
  }
  void Refuse(const Eigen::Vector2d& target) {
    if (const auto cell = world_.CellAt(target)) refused_.insert(*cell);
    Refresh();
  }
  void ForgetRefusals() {
    refused_.clear();
    Refresh();
  }
  const core::Grid<uint8_t>& cells() const { return cells_; }

 private:
  struct Less {
    bool operator()(const core::Cell& a, const core::Cell& b) const {
      return a.row != b.row ? a.row < b.row : a.col < b.col;
    }
  };
  const NavWorld& world_;
  core::Grid<uint8_t> cells_;
  std::set<core::Cell, Less> refused_;
};

}  // namespace

NavControllerResult PlannerController::Run(
    const NavController& controller,
    const std::function<void(long)>& progress) {
  const NavOptions& options = options_;
  const double t0 = internal::Now();
  NavControllerResult result;
  result.controller = controller;
  result.mastered = true;
  const NavScenario& s = options.scenario;
  NavWorld world(s, core::DeriveSeed(options.seed, "navigate", "sensor", 0));
  const bool on_grid = planning::IsGridPlanner(controller.planner);
  BeliefCells belief_cells(world);
  const planning::GridCellChecker grid_checker(belief_cells.cells(),
                                               world.frame());
  std::unique_ptr<planning::Planner> planner;
  const planning::Connectivity connectivity = internal::ConnectivityOf(s);
  if (controller.planner == planning::PlannerKind::kAStar) {
    planner = std::make_unique<planning::GridPlanner>(
        belief_cells.cells(), world.frame(), connectivity);
  } else if (controller.planner == planning::PlannerKind::kDStarLite) {
    planner = std::make_unique<planning::DStarLitePlanner>(
        belief_cells.cells(), world.frame(), connectivity);
  } else {
    planning::OmplPlannerOptions ompl = internal::PlannerOptions(
        options, world,
        core::DeriveSeed(options.seed, "navigate", controller.name, 0));
    ompl.planner = controller.planner;
    planner = std::make_unique<planning::OmplPlanner>(world.checker(), ompl);
  }
  planning::ReplannerOptions replanning;
  if (options.planner_replan_period > 0) {
    replanning.trigger = planning::ReplanTrigger::kBoth;
    replanning.period = options.planner_replan_period;
  }
  replanning.keep_margin = options.planner_keep_margin;
  planning::Replanner replanner(
      *planner,
      on_grid ? static_cast<const planning::StateValidityChecker&>(grid_checker)
              : world.checker(),
      replanning);
  Eigen::Vector2d goal = world.Centre(world.goal());
  if (auto event = world.Scan())
    result.events.push_back(internal::Record(*event));
  belief_cells.Refresh();
  const int budget = options.EpisodeBudget();
  const double time_budget =
      budget * s.max_steps * s.cell_size / s.speed;  // as many subgoal moves
  double driven = 0, change_time = NAN, odometer_at_change = 0;
  long collisions_before = 0, scans_before = world.scans();
  // The truth's optimum from a point, in the planner's own motions, once the
  // truth has changed.
  std::function<double(const Eigen::Vector2d&)> optimum;
  // Recovered: a path valid on the truth from `from`, waypoint `next` on,
  // within the tolerance of the optimum from there.
  const auto recovered_here = [&](const Eigen::Vector2d& from, size_t next) {
    const std::vector<Eigen::Vector2d>& path = replanner.path();
    if (next >= path.size() || !ValidOnTruth(path, next, from, world)) {
      return false;
    }
    const double length = RemainingLength(path, next, from);
    const double best = optimum(from);
    if (!(length <= (1 + options.planner_recovery_tolerance) * best + 1e-9)) {
      return false;
    }
    result.recovered = true;
    result.recovery_time = world.time() - change_time;
    result.route_after = path;
    result.path_length = length;
    result.optimal_length = best;
    return true;
  };
  size_t next = 1;
  // The trip under way, as the trajectory numbers it (NavTrajectoryPoint).
  int trip_index = -1;
  int attempts = 0;  // plans and replans, bounded by the budget
  std::vector<Eigen::Vector2d> last_route;       // what a route clearing clears
  Eigen::Vector2d came_from = world.position();  // what backing up backs to
  const auto replan_from_here = [&] {
    ++attempts;
    if (world.events_applied()) ++result.replans;
    next = 1;
    if (!replanner.path().empty()) last_route = replanner.path();
    return internal::Timed(
               result.planning_ms,
               [&] {
                 return replanner.Start({world.position(), goal}, world.time());
               })
        .solved();
  };
  // A plan from here (unless one just failed: `planned`); while it finds no
  // path, the next recovery behaviour and a plan after it, as long as tries
  // remain.
  int tries_left = options.planner_recovery.tries;
  size_t next_behaviour = 0;
  const auto plan_or_recover = [&](bool planned = false) {
    if (planned && !replanner.path().empty()) last_route = replanner.path();
    bool found = !planned && replan_from_here();
    const auto& behaviours = options.planner_recovery.behaviours;
    while (!found && tries_left > 0 && !behaviours.empty() &&
           world.time() < time_budget) {
      --tries_left;
      std::vector<mapping::OmEvent> events;
      const double odometer = world.odometer();
      NavRecoveryRecord record = RunRecoveryBehaviour(
          behaviours[next_behaviour++ % behaviours.size()],
          options.planner_recovery, last_route, came_from, world, &events);
      for (const mapping::OmEvent& e : events) {
        result.events.push_back(internal::Record(e));
      }
      driven += world.odometer() - odometer;  // a backup drives
      result.trajectory.push_back({world.time(), world.position(), trip_index});
      belief_cells.ForgetRefusals();
      found = replan_from_here();
      record.path_found = found;
      result.recoveries.push_back(record);
    }
    return found;
  };
  bool have_route = plan_or_recover();
  const double route_length = planning::PathLength(replanner.path());
  result.route_before = replanner.path();
  double trip_odometer = 0;  // where the trip under way began
  const auto at_goal = [&] { return (world.position() - goal).norm() <= 1e-6; };
  // Ends the trip just driven to the goal; starts the next one from the start
  // unless this one was driven within the tolerance or none is left.
  const auto next_trip = [&] {
    NavTripRecord& trip = result.trips.back();
    trip.length = world.odometer() - trip_odometer;
    trip.optimal =
        trip.length <=
        (1 + options.planner_recovery_tolerance) * trip.optimum + 1e-9;
    if ((trip.optimal && result.trips.size() > 1) ||
        static_cast<int>(result.trips.size()) > options.planner_trips ||
        world.time() >= time_budget || attempts >= budget) {
      return false;
    }
    trip_index = static_cast<int>(result.trips.size());
    world.Teleport(world.Centre(s.start));
    came_from = world.position();
    trip_odometer = world.odometer();
    result.trips.push_back({world.time(), NAN, optimum(world.position())});
    result.trajectory.push_back({world.time(), world.position(), trip_index});
    if (auto event = world.Scan())
      result.events.push_back(internal::Record(*event));
    belief_cells.Refresh();
    have_route = plan_or_recover();
    if (have_route && !result.recovered) recovered_here(world.position(), 1);
    return true;
  };
  do {
    while (have_route && world.time() < time_budget && attempts <= budget &&
           !at_goal()) {
      if (!world.events_applied() &&
          driven >= s.timing.route_fraction * route_length) {
        result.belief_octree_before = internal::KeptBelief(options, world);
        scans_before = world.scans();
        world.ApplyEvents();
        change_time = world.time();
        odometer_at_change = world.odometer();
        collisions_before = world.collisions();
        if (on_grid) {
          optimum = [o = std::make_shared<internal::GridOptimum>(world)](
                        const Eigen::Vector2d& from) {
            return o->LengthFrom(from);
          };
        } else {
          optimum = [o = std::make_shared<internal::AnyAngleOptimum>(world)](
                        const Eigen::Vector2d& from) {
            return o->LengthFrom(from);
          };
        }
        result.goal_optimum = optimum(world.position());
        trip_odometer = world.odometer();
        result.trips.push_back({change_time, NAN, result.goal_optimum});
        if (world.Centre(world.goal()) != goal) {
          // A moved goal is the task's change: the planner is told at once.
          goal = world.Centre(world.goal());
          replanner.MoveGoal(goal);
          have_route = plan_or_recover();
          if (have_route) recovered_here(world.position(), 1);
          continue;
        }
        // The change may have missed the route: nothing to recover from.
        recovered_here(world.position(), next);
      }
      if (next >= replanner.path().size()) {
        have_route = plan_or_recover();
        continue;
      }
      // The next piece: at most a cell towards the next waypoint.
      const Eigen::Vector2d target = replanner.path()[next];
      const Eigen::Vector2d to = target - world.position();
      const Eigen::Vector2d stop =
          to.norm() <= s.cell_size
              ? target
              : Eigen::Vector2d(world.position() +
                                to.normalized() * s.cell_size);
      const Eigen::Vector2d before_move = world.position();
      const MoveResult move = world.MoveTo(stop);
      if (move.distance > 0) came_from = before_move;
      driven += move.distance;
      for (const mapping::OmEvent& e : move.events) {
        result.events.push_back(internal::Record(e));
      }
      if (move.outcome == MoveResult::Outcome::kInfeasible) {
        belief_cells.Refuse(stop);
      } else {
        belief_cells.Refresh();
      }
      if (world.events_applied() && std::isnan(result.goal_distance) &&
          at_goal()) {
        result.goal_distance = world.odometer() - odometer_at_change;
      }
      result.trajectory.push_back({world.time(), world.position(), trip_index});
      if (move.outcome == MoveResult::Outcome::kArrived && stop == target)
        ++next;
      bool replanned = false;
      ++result.decisions;
      if (const auto record = internal::Timed(result.planning_ms, [&] {
            return replanner.Update(world.time(), world.position(), next);
          })) {
        // Periodic replans are the schedule's, not a failure's: uncounted.
        if (record->reason != planning::ReplanReason::kPeriodic) ++attempts;
        if (world.events_applied()) ++result.replans;
        next = 1;
        replanned = true;
        have_route = record->status == planning::PlanStatus::kExact ||
                     plan_or_recover(/*planned=*/true);
      } else if (move.outcome != MoveResult::Outcome::kArrived) {
        // Refused or stopped where the path looked clear: plan afresh.
        have_route = plan_or_recover();
        replanned = true;
      }
      if (replanned && have_route && world.events_applied() &&
          !result.recovered) {
        recovered_here(world.position(), 1);
      }
    }
  } while (world.events_applied() && at_goal() && next_trip());
  if (result.route_after.empty()) result.route_after = replanner.path();
  result.detection = AttributeEvents(s, change_time, scans_before,
                                     result.trajectory, result.events);
  result.collisions = world.collisions() - collisions_before;
  result.change_time = change_time;
  result.post_time = world.time() - change_time;
  result.belief_octree_after = internal::KeptBelief(options, world);
  internal::CopyFinalState(world, result);
  result.compute_ms = internal::Now() - t0;
  if (progress) progress(budget);
  return result;
}

}  // namespace volohm::navigation
