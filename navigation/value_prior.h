// The hybrid's value prior (navigation/learner_controller.h): what the planner
// tells the learner after an Om event. Two parts, applied in this order:
//  1. A bound. On the belief's cells (unknown counts as free, so no true
//     route is shorter), the fewest subgoals from each cell to the goal give
//     the best discounted return any policy can still earn from there; every
//     value above that bound is lowered to it. This is what clears the values
//     the event made impossible: the old route's cells, which otherwise
//     decay one discount factor per visit.
//  2. The route. Along the planner's new route, each step's action gets the
//     return of following the route from there, and the other actions of a
//     route cell are kept a discount factor below it, so the greedy policy
//     starts on the route; learning goes on from there.
// The bound needs step_reward <= 0 <= goal_reward (otherwise a longer route
// could earn more and no bound by distance holds); CapValuesByBelief then
// does nothing.
#pragma once

#include <functional>
#include <vector>

#include "core/grid.h"
#include "learning/q_learner.h"
#include "navigation/subgoal_nav_env.h"

namespace volohm::navigation {

// What the prior reads of a subgoal environment, on the ground or in flight:
// its states and actions, the goal's state, and where each action lands.
// Every action's move must have its reverse among the actions.
struct SubgoalGraph {
  int num_states = 0;
  int num_actions = 0;
  int goal = 0;
  // The state action `a` aims at from state `s`, or -1 off the grid.
  std::function<int(int s, int a)> target;
  // Whether the belief knows state `s` to be blocked: a subgoal there is
  // refused, and the robot stays where it is.
  std::function<bool(int s)> known_blocked;
};
SubgoalGraph GraphOf(const SubgoalNavEnv& env);

// Subgoals from every state to the goal over the states the belief does not
// know to be blocked; -1 where the goal cannot be reached.
std::vector<int> SubgoalsToGoal(const SubgoalGraph& graph);
// The same on the ground, by cell.
core::Grid<int> SubgoalsToGoal(const SubgoalNavEnv& env);

// The discounted return of reaching the goal in `subgoals` subgoals (>= 1).
double RouteReturn(int subgoals, double gamma, const SubgoalNavOptions& r);

// Part 1; returns how many values it lowered.
int CapValuesByBelief(learning::QLearner& q, const SubgoalGraph& graph,
                      const SubgoalNavOptions& r);
int CapValuesByBelief(learning::QLearner& q, const SubgoalNavEnv& env);

// Part 2. `route` is the states from the start to the goal, each an action's
// target from the one before; returns the steps seeded.
int SeedRoute(learning::QLearner& q, const SubgoalGraph& graph,
              const SubgoalNavOptions& r, const std::vector<int>& route);
// The same on the ground, the route as cells.
int SeedRoute(learning::QLearner& q, const SubgoalNavEnv& env,
              const std::vector<core::Cell>& route);

}  // namespace volohm::navigation
