// Agents by name, with every rule's options in one place.
#pragma once

#include <string>
#include <vector>

#include "learning/agent.h"
#include "learning/dyna_model.h"
#include "learning/local_volitional_rule.h"
#include "learning/ph_reset_rule.h"
#include "learning/simple_rules.h"
#include "learning/vdbe_rule.h"
#include "learning/volitional_rule.h"

namespace volohm::learning {

struct AgentConfig {
  QLearnerOptions learner;
  FixedEpsilonOptions fixed;
  RandomEpsilonOptions random;
  VolitionalOptions volitional;
  VdbeOptions vdbe;
  PhResetOptions ph_reset;
  DynaOptions dyna;  // dyna-q and dyna-q-plus; `plus` is set by the name
  double dyna_epsilon = 0.1;  // their fixed epsilon

  void Validate() const;
};

// The bytes MakeAgent's agent `name` allocates for `states` x `actions`: the
// Q table, and the Dyna model or per-state rates where the rule keeps them.
double AgentTableBytes(const std::string& name, double states, int actions);

// The names MakeAgent accepts, in a stable order.
const std::vector<std::string>& KnownAgentNames();

// The paper's three agents: fixed, random, volitional.
const std::vector<std::string>& PaperAgentNames();

// Throws InputError naming the agent and the known names when `name` is
// unknown.
Agent MakeAgent(const std::string& name, int num_states, int num_actions,
                const AgentConfig& config);

}  // namespace volohm::learning
