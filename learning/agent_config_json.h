// The agent's settings as the JSON blocks that `--config` reads back
// (learning/agent_config_yaml.h): learner, fixed, random,
// volitional, vdbe, ph_reset, dyna.
#pragma once

#include <nlohmann/json.hpp>

#include "learning/agent_factory.h"

namespace volohm::learning {

// `learner` is the Q-learner's options as resolved for the run.
nlohmann::json AgentConfigToJson(const AgentConfig& a,
                                 const QLearnerOptions& learner);

const char* VolitionalTriggerName(VolitionalTrigger trigger);

}  // namespace volohm::learning
