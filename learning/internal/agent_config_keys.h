// The agent's keys of a YAML/JSON config (learner, fixed, random,
// volitional, vdbe, ph_reset, dyna), shared by `volohm replicate --config`
// and `volohm navigate --config`. Internal to learning/ (yaml-cpp).
#pragma once

#include <string>

#include "learning/agent_factory.h"
#include "learning/internal/yaml_section.h"

namespace volohm::learning::internal {

// Registers the keys on `top`; the caller applies it.
void AddAgentConfigKeys(Section& top, const std::string& source,
                        AgentConfig& a);

}  // namespace volohm::learning::internal
