// The agent's keys of a YAML/JSON config (learner, fixed, random,
// volitional, vdbe, ph_reset, dyna), shared by `volohm replicate --config`
// and `volohm navigate --config`. Through core/yaml_section.h (yaml-cpp).
#pragma once

#include <string>

#include "core/yaml_section.h"
#include "learning/agent_factory.h"

namespace volohm::learning {

// Registers the keys on `top`; the caller applies it.
void AddAgentConfigKeys(core::Section& top, const std::string& source,
                        AgentConfig& a);

}  // namespace volohm::learning
