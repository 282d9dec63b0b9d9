#include "learning/dyna_model.h"

#include <cmath>

#include "core/check.h"

namespace volohm::learning {

void DynaOptions::Validate() const {
  VOLOHM_THROW_UNLESS(planning_steps >= 0,
                      "dyna.planning_steps = " << planning_steps
                                               << " is invalid; expected >= 0");
  VOLOHM_THROW_UNLESS(
      std::isfinite(kappa) && kappa >= 0,
      "dyna.kappa = " << kappa << " is invalid; expected a value >= 0");
}

DynaModel::DynaModel(int num_states, int num_actions,
                     const DynaOptions& options)
    : num_actions_(num_actions),
      options_(options),
      entries_(static_cast<size_t>(num_states) * num_actions),
      visited_(num_states, false),
      tried_(num_states) {
  options_.Validate();
}

void DynaModel::Record(int state, int action, double reward, int next_state,
                       bool terminated, long now) {
  Entry& e = entries_[state * num_actions_ + action];
  if (!e.known) tried_[state].push_back(action);
  e = {true, reward, next_state, terminated, now};
  if (!visited_[state]) {
    visited_[state] = true;
    visited_states_.push_back(state);
  }
}

void DynaModel::Plan(QLearner& q, double alpha, long now,
                     core::Rng& rng) const {
  if (visited_states_.empty()) return;
  const auto num_visited = static_cast<uint32_t>(visited_states_.size());
  for (int i = 0; i < options_.planning_steps; ++i) {
    const int s = visited_states_[rng.UniformInt(num_visited)];
    int a;
    if (options_.plus) {
      a = static_cast<int>(rng.UniformInt(static_cast<uint32_t>(num_actions_)));
    } else {
      const auto& tried = tried_[s];
      a = tried[rng.UniformInt(static_cast<uint32_t>(tried.size()))];
    }
    const Entry& e = entries_[s * num_actions_ + a];
    double reward = e.known ? e.reward : 0.0;
    const int next = e.known ? e.next_state : s;
    const bool terminated = e.known && e.terminated;
    if (options_.plus) {
      const long tau = now - (e.known ? e.last_tried : 0);
      reward += options_.kappa * std::sqrt(static_cast<double>(tau));
    }
    q.Update(s, a, reward, next, terminated, alpha);
  }
}

}  // namespace volohm::learning
