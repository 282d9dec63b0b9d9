// The tabular model of Dyna-Q and Dyna-Q+ (Sutton and Barto, 2nd ed.,
// section 8.2-8.3): the last observed (reward, next state, terminated) of each
// tried state-action, replayed in n planning updates after every real step.
// Dyna-Q+ adds kappa * sqrt(tau) to the modelled reward, tau the steps since
// the pair was last tried, and lets planning try actions never taken from a
// visited state (modelled as staying put with reward 0).
#pragma once

#include <vector>

#include "core/rng.h"
#include "learning/q_learner.h"

namespace volohm::learning {

struct DynaOptions {
  int planning_steps = 10;  // n, >= 0
  bool plus = false;        // Dyna-Q+ when true
  double kappa = 1e-3;      // exploration bonus weight (Dyna-Q+ only), >= 0
  void Validate() const;
};

class DynaModel {
 public:
  DynaModel(int num_states, int num_actions, const DynaOptions& options);

  // Records a real transition at environment time `now` (steps since the start
  // of learning).
  void Record(int state, int action, double reward, int next_state,
              bool terminated, long now);

  // Runs n planning updates on `q` with learning rate `alpha`.
  void Plan(QLearner& q, double alpha, long now, core::Rng& rng) const;

 private:
  struct Entry {
    bool known = false;
    double reward = 0;
    int next_state = 0;
    bool terminated = false;
    long last_tried = 0;
  };

  int num_actions_;
  DynaOptions options_;
  std::vector<Entry> entries_;       // S * A
  std::vector<int> visited_states_;  // in first-visit order
  std::vector<bool> visited_;        // S
  std::vector<std::vector<int>>
      tried_;  // actions tried per state, in first-try order
};

}  // namespace volohm::learning
