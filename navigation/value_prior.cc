#include "navigation/value_prior.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace volohm::navigation {
namespace {

bool KnownBlocked(const SubgoalNavEnv& env, core::Cell cell) {
  const auto& cells = env.world().abstraction().cells();
  return !cells.Contains(cell) ||
         cells.at(cell) == mapping::CellState::kBlocked;
}

}  // namespace

core::Grid<int> SubgoalsToGoal(const SubgoalNavEnv& env) {
  const mapping::CellFrame& frame = env.world().frame();
  core::Grid<int> subgoals(frame.rows, frame.cols, -1);
  const core::Cell goal = env.world().goal();
  std::deque<core::Cell> open{goal};
  subgoals.at(goal) = 0;
  // Every action's move has its reverse among the actions, so a search from
  // the goal over targets finds the subgoals to it.
  while (!open.empty()) {
    const core::Cell cell = open.front();
    open.pop_front();
    for (int a = 0; a < env.NumActions(); ++a) {
      const core::Cell next = env.Target(cell, a);
      if (KnownBlocked(env, next) || subgoals.at(next) >= 0) continue;
      subgoals.at(next) = subgoals.at(cell) + 1;
      open.push_back(next);
    }
  }
  return subgoals;
}

double RouteReturn(int subgoals, double gamma, const SubgoalNavOptions& r) {
  double value = 0, discount = 1;
  for (int k = 0; k + 1 < subgoals; ++k) {
    value += discount * r.step_reward;
    discount *= gamma;
  }
  return value + discount * r.goal_reward;
}

int CapValuesByBelief(learning::QLearner& q, const SubgoalNavEnv& env) {
  const SubgoalNavOptions& r = env.options();
  if (r.step_reward > 0 || r.goal_reward < 0) return 0;
  const double gamma = q.options().gamma;
  const core::Grid<int> subgoals = SubgoalsToGoal(env);
  const core::Cell goal = env.world().goal();
  // Without the goal, steps cost and a hazard ends it: no better than this.
  const double floor = std::max(0.0, r.hazard_reward);
  // The best return from standing on `cell`, not the goal.
  const auto best_from = [&](core::Cell cell) {
    const int n = subgoals.at(cell);
    return n > 0 ? std::max(RouteReturn(n, gamma, r), floor) : floor;
  };
  int lowered = 0;
  for (int s = 0; s < env.NumStates(); ++s) {
    const core::Cell cell = env.CellOf(s);
    if (cell == goal) continue;
    for (int a = 0; a < env.NumActions(); ++a) {
      const core::Cell target = env.Target(cell, a);
      // A refused subgoal leaves the robot where it is.
      const core::Cell lands = KnownBlocked(env, target) ? cell : target;
      const double bound =
          lands == goal
              ? r.goal_reward
              : std::max(r.step_reward + gamma * best_from(lands), floor);
      if (q.q(s, a) > bound) {
        q.set_q(s, a, bound);
        ++lowered;
      }
    }
  }
  return lowered;
}

int SeedRoute(learning::QLearner& q, const SubgoalNavEnv& env,
              const std::vector<core::Cell>& route) {
  const SubgoalNavOptions& r = env.options();
  const double gamma = q.options().gamma;
  const int n = static_cast<int>(route.size());
  int seeded = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const int s = env.StateOf(route[i]);
    const int left = n - 1 - i;  // subgoals from route[i] to the goal
    for (int a = 0; a < env.NumActions(); ++a) {
      if (env.Target(route[i], a) != route[i + 1]) continue;
      const double value = RouteReturn(left, gamma, r);
      const double longer = RouteReturn(left + 1, gamma, r);
      for (int b = 0; b < env.NumActions(); ++b) {
        if (b != a) q.set_q(s, b, std::min(q.q(s, b), longer));
      }
      q.set_q(s, a, value);
      ++seeded;
    }
  }
  return seeded;
}

}  // namespace volohm::navigation
