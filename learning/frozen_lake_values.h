// Exact dynamic programming on a FrozenLake transition table: optimal values,
// the optimal probability of reaching a goal within a step budget, and the same
// probability for the greedy policy of a Q-table (ties shared uniformly under
// the random tie rule).
#pragma once

#include <vector>

#include "learning/frozen_lake.h"
#include "learning/q_learner.h"

namespace volohm::learning {

// V* by value iteration to a sup-norm change below `tolerance` (gamma in [0,
// 1]; with gamma 1 the iteration converges on FrozenLake because every reward
// comes from an absorbing entry).
std::vector<double> OptimalValues(const FrozenLake& env, double gamma,
                                  double tolerance = 1e-12,
                                  int max_iterations = 1000000);

// max over policies of P(a goal is entered within `horizon` steps), averaged
// over the starts.
double OptimalSuccessProbability(const FrozenLake& env, int horizon);

// P(a goal is entered within `horizon` steps) when following the greedy policy
// of `q`.
double GreedySuccessProbability(const FrozenLake& env, const QLearner& q,
                                int horizon);

// On a deterministic map: whether every route the greedy policy of a Q-table
// can take (any tied action under the random tie rule) enters a goal within
// `horizon` steps. Equivalent to GreedySuccessProbability(env, q, horizon) ==
// 1, at a fraction of its cost; the object keeps its buffers so that repeated
// checks do not allocate.
class GreedyRouteCheck {
 public:
  explicit GreedyRouteCheck(int num_states);
  bool AlwaysReachesGoal(const FrozenLake& env, const QLearner& q, int horizon);

 private:
  std::vector<int> frontier_, next_;
  std::vector<char> in_next_;
};

}  // namespace volohm::learning
