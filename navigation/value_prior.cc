#include "navigation/value_prior.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace volohm::navigation {

SubgoalGraph GraphOf(const SubgoalNavEnv& env) {
  SubgoalGraph graph;
  graph.num_states = env.NumStates();
  graph.num_actions = env.NumActions();
  graph.goal = env.StateOf(env.world().goal());
  graph.target = [&env](int s, int a) {
    const core::Cell target = env.Target(env.CellOf(s), a);
    const mapping::CellFrame& frame = env.world().frame();
    const bool on_grid = target.row >= 0 && target.row < frame.rows &&
                         target.col >= 0 && target.col < frame.cols;
    return on_grid ? env.StateOf(target) : -1;
  };
  graph.known_blocked = [&env](int s) {
    return env.world().abstraction().cells().at(env.CellOf(s)) ==
           mapping::CellState::kBlocked;
  };
  return graph;
}

std::vector<int> SubgoalsToGoal(const SubgoalGraph& graph) {
  std::vector<int> subgoals(graph.num_states, -1);
  std::deque<int> open{graph.goal};
  subgoals[graph.goal] = 0;
  // Every move has its reverse among the actions, so a search from the goal
  // over targets finds the subgoals to it.
  while (!open.empty()) {
    const int s = open.front();
    open.pop_front();
    for (int a = 0; a < graph.num_actions; ++a) {
      const int next = graph.target(s, a);
      if (next < 0 || graph.known_blocked(next) || subgoals[next] >= 0) {
        continue;
      }
      subgoals[next] = subgoals[s] + 1;
      open.push_back(next);
    }
  }
  return subgoals;
}

core::Grid<int> SubgoalsToGoal(const SubgoalNavEnv& env) {
  const std::vector<int> by_state = SubgoalsToGoal(GraphOf(env));
  const mapping::CellFrame& frame = env.world().frame();
  core::Grid<int> subgoals(frame.rows, frame.cols, -1);
  for (int s = 0; s < env.NumStates(); ++s) {
    subgoals.at(env.CellOf(s)) = by_state[s];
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

int CapValuesByBelief(learning::QLearner& q, const SubgoalGraph& graph,
                      const SubgoalNavOptions& r) {
  if (r.step_reward > 0 || r.goal_reward < 0) return 0;
  const double gamma = q.options().gamma;
  const std::vector<int> subgoals = SubgoalsToGoal(graph);
  // Without the goal, steps cost and a hazard ends it: no better than this.
  const double floor = std::max(0.0, r.hazard_reward);
  // The best return from standing on state `s`, not the goal.
  const auto best_from = [&](int s) {
    const int n = subgoals[s];
    return n > 0 ? std::max(RouteReturn(n, gamma, r), floor) : floor;
  };
  int lowered = 0;
  for (int s = 0; s < graph.num_states; ++s) {
    if (s == graph.goal) continue;
    for (int a = 0; a < graph.num_actions; ++a) {
      const int target = graph.target(s, a);
      // A refused subgoal leaves the robot where it is.
      const bool refused = target < 0 || graph.known_blocked(target);
      const int lands = refused ? s : target;
      const double bound =
          lands == graph.goal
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

int CapValuesByBelief(learning::QLearner& q, const SubgoalNavEnv& env) {
  return CapValuesByBelief(q, GraphOf(env), env.options());
}

int SeedRoute(learning::QLearner& q, const SubgoalGraph& graph,
              const SubgoalNavOptions& r, const std::vector<int>& route) {
  const double gamma = q.options().gamma;
  const int n = static_cast<int>(route.size());
  int seeded = 0;
  for (int i = 0; i + 1 < n; ++i) {
    const int s = route[i];
    const int left = n - 1 - i;  // subgoals from route[i] to the goal
    for (int a = 0; a < graph.num_actions; ++a) {
      if (graph.target(s, a) != route[i + 1]) continue;
      const double value = RouteReturn(left, gamma, r);
      const double longer = RouteReturn(left + 1, gamma, r);
      for (int b = 0; b < graph.num_actions; ++b) {
        if (b != a) q.set_q(s, b, std::min(q.q(s, b), longer));
      }
      q.set_q(s, a, value);
      ++seeded;
    }
  }
  return seeded;
}

int SeedRoute(learning::QLearner& q, const SubgoalNavEnv& env,
              const std::vector<core::Cell>& route) {
  std::vector<int> states;
  for (const core::Cell& cell : route) states.push_back(env.StateOf(cell));
  return SeedRoute(q, GraphOf(env), env.options(), states);
}

}  // namespace volohm::navigation
