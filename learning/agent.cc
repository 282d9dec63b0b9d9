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

Agent::Agent(const Agent& other)
    : name_(other.name_),
      learner_(other.learner_),
      rule_(other.rule_->Clone()),
      dyna_(other.dyna_),
      per_step_(other.per_step_),
      episode_epsilon_(other.episode_epsilon_),
      alpha_(other.alpha_),
      time_(other.time_) {}

}  // namespace volohm::learning
