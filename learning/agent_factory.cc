#include "learning/agent_factory.h"

#include <algorithm>

#include "core/check.h"

namespace volohm::learning {

void AgentConfig::Validate() const {
  learner.Validate();
  fixed.Validate();
  random.Validate();
  volitional.Validate();
  vdbe.Validate();
  ph_reset.Validate();
  dyna.Validate();
  FixedEpsilonOptions{dyna_epsilon}.Validate();
}

const std::vector<std::string>& KnownAgentNames() {
  static const std::vector<std::string> names = {
      "fixed", "random",   "volitional", "volitional-local",
      "vdbe",  "ph-reset", "dyna-q",     "dyna-q-plus"};
  return names;
}

const std::vector<std::string>& PaperAgentNames() {
  static const std::vector<std::string> names = {"fixed", "random",
                                                 "volitional"};
  return names;
}

namespace {
std::string JoinNames() {
  std::string out;
  for (const auto& n : KnownAgentNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}
}  // namespace

double AgentTableBytes(const std::string& name, double states, int actions) {
  const double pairs = states * actions;
  double bytes = pairs * sizeof(double);  // Q
  if (name == "dyna-q" || name == "dyna-q-plus") {
    bytes += pairs * 32 + states * 8;  // model entries; visited states
  } else if (name == "vdbe") {
    bytes += states * sizeof(double);  // epsilon per state
  }
  return bytes;
}

std::unique_ptr<ExplorationRule> MakeExplorationRule(
    const std::string& name, int num_states, int num_actions,
    const AgentConfig& config) {
  if (name == "fixed") return std::make_unique<FixedEpsilonRule>(config.fixed);
  if (name == "random") {
    return std::make_unique<RandomEpsilonRule>(config.random);
  }
  if (name == "volitional") {
    return std::make_unique<VolitionalRule>(config.volitional);
  }
  if (name == "volitional-local") {
    return std::make_unique<LocalVolitionalRule>(num_states, config.volitional);
  }
  if (name == "vdbe") {
    return std::make_unique<VdbeRule>(num_states, num_actions, config.vdbe);
  }
  if (name == "ph-reset") {
    return std::make_unique<PhResetRule>(config.ph_reset);
  }
  if (name == "dyna-q" || name == "dyna-q-plus") {
    return std::make_unique<FixedEpsilonRule>(
        FixedEpsilonOptions{config.dyna_epsilon});
  }
  VOLOHM_THROW_UNLESS(
      false, "unknown agent '" << name << "'; expected one of " << JoinNames());
}

Agent MakeAgent(const std::string& name, int num_states, int num_actions,
                const AgentConfig& config) {
  std::unique_ptr<ExplorationRule> rule =
      MakeExplorationRule(name, num_states, num_actions, config);
  QLearner learner(num_states, num_actions, config.learner);
  if (name == "dyna-q" || name == "dyna-q-plus") {
    DynaOptions dyna = config.dyna;
    dyna.plus = name == "dyna-q-plus";
    return Agent(name, std::move(learner), std::move(rule), dyna);
  }
  return Agent(name, std::move(learner), std::move(rule));
}

}  // namespace volohm::learning
