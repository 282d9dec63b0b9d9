// Agents by name, with every rule's options in one place.
#pragma once

#include <string>
#include <vector>

#include "core/serialize.h"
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

  // The config keys (core/serialize.h): learner, fixed, random, volitional,
  // vdbe, ph_reset, dyna. `volohm replicate --config` and `navigate --config`
  // read them; their summaries write them.
  template <typename Archive>
  void Serialize(Archive* a) {
    a->Group("learner", [&](auto* g) {
      g->Visit("alpha", learner.alpha);
      g->Visit("gamma", learner.gamma);
      g->Visit("initial_q", learner.initial_q);
    });
    a->Group("fixed", [&](auto* g) { g->Visit("epsilon", fixed.epsilon); });
    a->Group("random", [&](auto* g) {
      g->Visit("low", random.low);
      g->Visit("high", random.high);
    });
    a->Group("volitional", [&](auto* g) {
      VolitionalOptions& v = volitional;
      g->Visit("spike", v.spike);
      g->Visit("floor", v.floor);
      g->Visit("decay", v.decay, VolitionalDecayNames());
      g->Visit("factor", v.factor);
      g->Visit("rate", v.rate);
      g->Visit("trigger", v.trigger, VolitionalTriggerNames());
      g->Visit("window", v.window);
      g->Visit("threshold", v.threshold);
      g->Visit("refractory_episodes", v.refractory_episodes);
      g->Visit("arm_after_mastery", v.arm_after_mastery);
    });
    a->Group("vdbe", [&](auto* g) {
      g->Visit("sigma", vdbe.sigma);
      g->Visit("initial_epsilon", vdbe.initial_epsilon);
    });
    a->Group("ph_reset", [&](auto* g) {
      g->Visit("initial_epsilon", ph_reset.initial_epsilon);
      g->Visit("epsilon_floor", ph_reset.epsilon_floor);
      g->Visit("epsilon_factor", ph_reset.epsilon_factor);
      g->Visit("alpha_factor", ph_reset.alpha_factor);
      g->Visit("alpha_floor", ph_reset.alpha_floor);
      g->Visit("delta", ph_reset.test.delta);
      g->Visit("lambda", ph_reset.test.lambda);
    });
    a->Group("dyna", [&](auto* g) {
      g->Visit("planning_steps", dyna.planning_steps);
      g->Visit("kappa", dyna.kappa);
      g->Visit("epsilon", dyna_epsilon);
    });
  }
};

// The bytes MakeAgent's agent `name` allocates for `states` x `actions`: the
// Q table, and the Dyna model or per-state rates where the rule keeps them.
double AgentTableBytes(const std::string& name, double states, int actions);

// The names MakeAgent accepts, in a stable order.
const std::vector<std::string>& KnownAgentNames();

// The paper's three agents: fixed, random, volitional.
const std::vector<std::string>& PaperAgentNames();

// The exploration rule of agent `name` (the Dyna agents: their fixed
// epsilon), for learners other than ours (the Python module's rules).
// Throws InputError naming the agent and the known names when `name` is
// unknown.
std::unique_ptr<ExplorationRule> MakeExplorationRule(const std::string& name,
                                                     int num_states,
                                                     int num_actions,
                                                     const AgentConfig& config);

// Throws InputError naming the agent and the known names when `name` is
// unknown.
Agent MakeAgent(const std::string& name, int num_states, int num_actions,
                const AgentConfig& config);

}  // namespace volohm::learning
