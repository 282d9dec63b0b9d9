#include "learning/frozen_lake_values.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace volohm::learning {
namespace {

constexpr int kA = FrozenLake::kNumActions;

// Expected value of `next` (success-so-far) after taking `action` in `state`:
// entering a goal counts 1, anything else the successor's value.
double Backup(const FrozenLake& env, int state, int action,
              const std::vector<double>& next) {
  double value = 0;
  for (auto* t = env.TransitionsBegin(state, action);
       t != env.TransitionsEnd(state, action); ++t) {
    const bool goal = env.map()[t->next_state] == core::Tile::kGoal;
    value += t->probability * (goal ? 1.0 : next[t->next_state]);
  }
  return value;
}

double MeanOverStarts(const FrozenLake& env, const std::vector<double>& v) {
  double total = 0;
  for (const int s : env.start_states()) total += v[s];
  return total / static_cast<double>(env.start_states().size());
}

}  // namespace

std::vector<double> OptimalValues(const FrozenLake& env, double gamma,
                                  double tolerance, int max_iterations) {
  VOLOHM_THROW_UNLESS(gamma >= 0 && gamma <= 1,
                      "gamma = " << gamma << "; expected [0, 1]");
  const int n = env.NumStates();
  std::vector<double> v(n, 0.0), updated(n, 0.0);
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    double change = 0;
    for (int s = 0; s < n; ++s) {
      double best = -INFINITY;
      for (int a = 0; a < kA; ++a) {
        double q = 0;
        for (auto* t = env.TransitionsBegin(s, a);
             t != env.TransitionsEnd(s, a); ++t) {
          q += t->probability *
               (t->reward + (t->terminated ? 0.0 : gamma * v[t->next_state]));
        }
        best = std::max(best, q);
      }
      updated[s] = best;
      change = std::max(change, std::fabs(best - v[s]));
    }
    v.swap(updated);
    if (change < tolerance) break;
  }
  return v;
}

double OptimalSuccessProbability(const FrozenLake& env, int horizon) {
  const int n = env.NumStates();
  std::vector<double> v(n, 0.0), updated(n, 0.0);
  for (int k = 0; k < horizon; ++k) {
    for (int s = 0; s < n; ++s) {
      if (env.IsTerminalState(s)) {
        updated[s] = 0;
        continue;
      }
      double best = 0;
      for (int a = 0; a < kA; ++a) best = std::max(best, Backup(env, s, a, v));
      updated[s] = best;
    }
    v.swap(updated);
  }
  return MeanOverStarts(env, v);
}

double GreedySuccessProbability(const FrozenLake& env, const QLearner& q,
                                int horizon) {
  VOLOHM_DEMAND(q.num_states() == env.NumStates() && q.num_actions() == kA);
  const int n = env.NumStates();
  // The greedy action sets do not change over the horizon: compute them once.
  std::vector<int> actions(static_cast<size_t>(n) * kA);
  std::vector<int> counts(n);
  for (int s = 0; s < n; ++s) counts[s] = q.GreedyActions(s, &actions[s * kA]);
  std::vector<double> v(n, 0.0), updated(n, 0.0);
  for (int k = 0; k < horizon; ++k) {
    for (int s = 0; s < n; ++s) {
      if (env.IsTerminalState(s)) {
        updated[s] = 0;
        continue;
      }
      double total = 0;
      for (int i = 0; i < counts[s]; ++i)
        total += Backup(env, s, actions[s * kA + i], v);
      updated[s] = total / counts[s];
    }
    v.swap(updated);
  }
  return MeanOverStarts(env, v);
}

GreedyRouteCheck::GreedyRouteCheck(int num_states) : in_next_(num_states, 0) {
  frontier_.reserve(num_states);
  next_.reserve(num_states);
}

bool GreedyRouteCheck::AlwaysReachesGoal(const FrozenLake& env,
                                         const QLearner& q, int horizon) {
  VOLOHM_DEMAND(!env.options().slippery &&
                env.NumStates() == static_cast<int>(in_next_.size()));
  // The set of states the greedy policy can be in after k steps, layer by
  // layer.
  std::vector<int>& frontier = frontier_;
  std::vector<int>& next = next_;
  std::vector<char>& in_next = in_next_;
  frontier = env.start_states();
  int actions[kA];
  for (int k = 0; k < horizon && !frontier.empty(); ++k) {
    next.clear();
    for (const int s : frontier) {
      const int count = q.GreedyActions(s, actions);
      for (int i = 0; i < count; ++i) {
        const auto* t = env.TransitionsBegin(s, actions[i]);
        const core::Tile tile = env.map()[t->next_state];
        if (tile == core::Tile::kGoal) continue;
        if (tile == core::Tile::kHole) {
          for (const int m : next) in_next[m] = 0;
          return false;
        }
        if (!in_next[t->next_state]) {
          in_next[t->next_state] = 1;
          next.push_back(t->next_state);
        }
      }
    }
    for (const int s : next) in_next[s] = 0;
    frontier.swap(next);
  }
  return frontier.empty();
}

}  // namespace volohm::learning
