#include "learning/agent_config_json.h"

namespace volohm::learning {

const char* VolitionalTriggerName(VolitionalTrigger trigger) {
  switch (trigger) {
    case VolitionalTrigger::kDrop:
      return "drop";
    case VolitionalTrigger::kOmEvent:
      return "om-event";
    case VolitionalTrigger::kBoth:
      return "both";
  }
  return "?";
}

nlohmann::json AgentConfigToJson(const AgentConfig& a,
                                 const QLearnerOptions& learner) {
  return {
      {"learner",
       {{"alpha", learner.alpha},
        {"gamma", learner.gamma},
        {"initial_q", learner.initial_q}}},
      {"fixed", {{"epsilon", a.fixed.epsilon}}},
      {"random", {{"low", a.random.low}, {"high", a.random.high}}},
      {"volitional",
       {{"spike", a.volitional.spike},
        {"floor", a.volitional.floor},
        {"decay", a.volitional.decay == VolitionalDecay::kExponential
                      ? "exponential"
                      : "multiplicative"},
        {"factor", a.volitional.factor},
        {"rate", a.volitional.rate},
        {"trigger", VolitionalTriggerName(a.volitional.trigger)},
        {"window", a.volitional.window},
        {"threshold", a.volitional.threshold},
        {"refractory_episodes", a.volitional.refractory_episodes},
        {"arm_after_mastery", a.volitional.arm_after_mastery}}},
      {"vdbe",
       {{"sigma", a.vdbe.sigma}, {"initial_epsilon", a.vdbe.initial_epsilon}}},
      {"ph_reset",
       {{"initial_epsilon", a.ph_reset.initial_epsilon},
        {"epsilon_floor", a.ph_reset.epsilon_floor},
        {"epsilon_factor", a.ph_reset.epsilon_factor},
        {"alpha_factor", a.ph_reset.alpha_factor},
        {"alpha_floor", a.ph_reset.alpha_floor},
        {"delta", a.ph_reset.test.delta},
        {"lambda", a.ph_reset.test.lambda}}},
      {"dyna",
       {{"planning_steps", a.dyna.planning_steps},
        {"kappa", a.dyna.kappa},
        {"epsilon", a.dyna_epsilon}}}};
}

}  // namespace volohm::learning
