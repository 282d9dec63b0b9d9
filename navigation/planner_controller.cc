#include "navigation/planner_controller.h"

#include <cmath>
#include <optional>

#include "core/rng.h"
#include "navigation/change_attribution.h"
#include "navigation/internal/controller_support.h"
#include "navigation/nav_world.h"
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
  planning::OmplPlanner planner(
      world.checker(),
      internal::PlannerOptions(
          options, world,
          core::DeriveSeed(options.seed, "navigate", controller.name, 0)));
  planning::Replanner replanner(planner, world.checker(), {});
  Eigen::Vector2d goal = world.Centre(world.goal());
  if (auto event = world.Scan())
    result.events.push_back(internal::Record(*event));
  const planning::PlanResult first = internal::Timed(result.planning_ms, [&] {
    return replanner.Start({world.position(), goal}, 0.0);
  });
  const double route_length = first.length;
  result.route_before = replanner.path();
  const int budget = options.EpisodeBudget();
  const double time_budget =
      budget * s.max_steps * s.cell_size / s.speed;  // as many subgoal moves
  double driven = 0, change_time = NAN, odometer_at_change = 0;
  long collisions_before = 0, scans_before = world.scans();
  // The truth's any-angle optimum, once it has changed.
  std::optional<internal::AnyAngleOptimum> optimum;
  // Recovered: a path valid on the truth from `from`, waypoint `next` on,
  // within the tolerance of the optimum from there.
  const auto recovered_here = [&](const Eigen::Vector2d& from, size_t next) {
    const std::vector<Eigen::Vector2d>& path = replanner.path();
    if (next >= path.size() || !ValidOnTruth(path, next, from, world)) {
      return false;
    }
    double length = (path[next] - from).norm();
    for (size_t i = next; i + 1 < path.size(); ++i) {
      length += (path[i + 1] - path[i]).norm();
    }
    const double best = optimum->LengthFrom(from);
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
  int attempts = 0;  // plans and replans, bounded by the budget
  const auto replan_from_here = [&] {
    ++attempts;
    if (world.events_applied()) ++result.replans;
    next = 1;
    return internal::Timed(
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
      result.belief_octree_before = internal::KeptBelief(options, world);
      scans_before = world.scans();
      world.ApplyEvents();
      change_time = world.time();
      odometer_at_change = world.odometer();
      collisions_before = world.collisions();
      optimum.emplace(world);
      result.goal_optimum = optimum->LengthFrom(world.position());
      if (world.Centre(world.goal()) != goal) {
        // A moved goal is the task's change: the planner is told at once.
        goal = world.Centre(world.goal());
        replanner.MoveGoal(goal);
        have_route = replan_from_here();
        if (have_route) recovered_here(world.position(), 1);
        continue;
      }
      // The change may have missed the route: nothing to recover from.
      recovered_here(world.position(), next);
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
      result.events.push_back(internal::Record(e));
    }
    if (world.events_applied() && std::isnan(result.goal_distance) &&
        (world.position() - goal).norm() <= 1e-6) {
      result.goal_distance = world.odometer() - odometer_at_change;
    }
    result.trajectory.push_back({world.time(), world.position(), -1});
    if (move.outcome == MoveResult::Outcome::kArrived && stop == target) ++next;
    bool replanned = false;
    ++result.decisions;
    if (const auto record = internal::Timed(result.planning_ms, [&] {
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
        !result.recovered) {
      recovered_here(world.position(), 1);
    }
  }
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
