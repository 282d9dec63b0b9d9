#include "learning/q_learner.h"

#include <cmath>

#include "core/check.h"

namespace volohm::learning {

const core::EnumNames<TieBreak>& TieBreakNames() {
  static const auto* names = new core::EnumNames<TieBreak>{
      {"random", TieBreak::kRandom}, {"first", TieBreak::kFirst}};
  return *names;
}

void QLearnerOptions::Validate() const {
  VOLOHM_THROW_UNLESS(
      std::isfinite(alpha) && alpha > 0 && alpha <= 1,
      "learner.alpha = " << alpha << " is invalid; expected a value in (0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(gamma) && gamma >= 0 && gamma <= 1,
      "learner.gamma = " << gamma << " is invalid; expected a value in [0, 1]");
  VOLOHM_THROW_UNLESS(
      std::isfinite(initial_q),
      "learner.initial_q = " << initial_q << " is invalid; expected finite");
}

QLearner::QLearner(int num_states, int num_actions,
                   const QLearnerOptions& options)
    : num_states_(num_states), num_actions_(num_actions), options_(options) {
  options_.Validate();
  VOLOHM_THROW_UNLESS(num_states > 0 && num_actions > 0,
                      "a Q-table of "
                          << num_states << " states and " << num_actions
                          << " actions is invalid; expected both > 0");
  q_.assign(static_cast<size_t>(num_states) * num_actions, options_.initial_q);
}

}  // namespace volohm::learning
