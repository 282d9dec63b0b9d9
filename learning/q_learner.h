// Tabular Q-learning: Q(s,a) += alpha * (r + gamma * max_a' Q(s',a') - Q(s,a)).
#pragma once

#include <vector>

#include "core/rng.h"
#include "core/serialize.h"

namespace volohm::learning {

enum class TieBreak {
  kRandom,  // uniform among the maximal actions
  kFirst,   // the lowest maximal index (numpy's argmax)
};
// Their names in a config: random, first.
const core::EnumNames<TieBreak>& TieBreakNames();

struct QLearnerOptions {
  double alpha = 0.5;   // learning rate, in (0, 1]
  double gamma = 0.99;  // discount, in [0, 1]
  TieBreak tie_break = TieBreak::kRandom;
  // When true, the target of a transition into a terminal state is r alone;
  // when false it bootstraps through Q(s', .) (the released script's defect).
  bool mask_terminals = true;
  double initial_q = 0.0;

  void Validate() const;
};

class QLearner {
 public:
  QLearner(int num_states, int num_actions, const QLearnerOptions& options);

  // The greedy action under the tie rule; draws from `rng` only when there is a
  // tie.
  int Greedy(int state, core::Rng& rng) const {
    // Four actions (FrozenLake, 4-connected grids) get a loop the compiler can
    // unroll.
    return num_actions_ == 4 ? GreedyOver<4>(Row(state), 4, rng)
                             : GreedyOver<0>(Row(state), num_actions_, rng);
  }

  double MaxQ(int state) const {
    return num_actions_ == 4 ? MaxOver<4>(Row(state), 4)
                             : MaxOver<0>(Row(state), num_actions_);
  }

  // One Q-learning update with learning rate `alpha`; returns the TD error
  // (before scaling).
  double Update(int state, int action, double reward, int next_state,
                bool terminated, double alpha) {
    const bool bootstrap = !terminated || !options_.mask_terminals;
    const double target =
        reward + (bootstrap ? options_.gamma * MaxQ(next_state) : 0.0);
    double& q = q_[state * num_actions_ + action];
    const double td_error = target - q;
    q += alpha * td_error;
    return td_error;
  }

  // The maximal actions of `state` under the tie rule: all of them for kRandom,
  // the first for kFirst. Writes them to `out` (room for num_actions) and
  // returns how many.
  int GreedyActions(int state, int* out) const {
    const double best = MaxQ(state);
    const double* row = Row(state);
    int count = 0;
    for (int a = 0; a < num_actions_; ++a) {
      if (row[a] == best) {
        out[count++] = a;
        if (options_.tie_break == TieBreak::kFirst) break;
      }
    }
    return count;
  }

  const double* Row(int state) const { return &q_[state * num_actions_]; }
  double q(int state, int action) const {
    return q_[state * num_actions_ + action];
  }
  void set_q(int state, int action, double value) {
    q_[state * num_actions_ + action] = value;
  }
  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  const QLearnerOptions& options() const { return options_; }

 private:
  // kN > 0 fixes the action count at compile time; kN == 0 uses `n`.
  template <int kN>
  int GreedyOver(const double* row, int n, core::Rng& rng) const {
    const int count = kN > 0 ? kN : n;
    int best = 0;
    int ties = 1;
    double best_value = row[0];
    for (int a = 1; a < count; ++a) {
      const double value = row[a];
      if (value > best_value) {
        best_value = value;
        best = a;
        ties = 1;
      } else if (value == best_value) {
        ++ties;
      }
    }
    if (ties == 1 || options_.tie_break == TieBreak::kFirst) return best;
    int pick = static_cast<int>(rng.UniformInt(static_cast<uint32_t>(ties)));
    for (int a = best;; ++a) {
      if (row[a] == best_value && pick-- == 0) return a;
    }
  }

  template <int kN>
  static double MaxOver(const double* row, int n) {
    const int count = kN > 0 ? kN : n;
    double best = row[0];
    for (int a = 1; a < count; ++a) best = row[a] > best ? row[a] : best;
    return best;
  }

  int num_states_;
  int num_actions_;
  QLearnerOptions options_;
  std::vector<double> q_;
};

}  // namespace volohm::learning
