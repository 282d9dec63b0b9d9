#include "learning/agent.h"

#include "core/check.h"

namespace volohm::learning {

Agent::Agent(std::string name, QLearner learner,
             std::unique_ptr<ExplorationRule> rule,
             std::optional<DynaOptions> dyna)
    : name_(std::move(name)),
      learner_(std::move(learner)),
      rule_(std::move(rule)),
      per_step_(rule_ != nullptr && rule_->per_step()),
      alpha_(learner_.options().alpha) {
  VOLOHM_DEMAND(rule_ != nullptr);
  if (dyna) dyna_.emplace(learner_.num_states(), learner_.num_actions(), *dyna);
  episode_epsilon_ = rule_->epsilon();
}

}  // namespace volohm::learning
