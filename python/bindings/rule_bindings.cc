// The exploration rules for learners written in Python (a tabular or a deep
// one): `ExplorationRuleCore` is one of volohm's rules
// (learning::MakeExplorationRule), told of episodes and Om events, asked
// for epsilon.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/yaml_section.h"
#include "learning/agent_factory.h"
#include "python/bindings/bindings.h"

namespace volohm::python {
namespace {

namespace py = pybind11;

class Rule {
 public:
  // `config`: the agent keys of a config file (learner, fixed, random,
  // volitional, vdbe, ph_reset, dyna) as JSON or YAML text.
  Rule(const std::string& name, int n_states, int n_actions,
       const std::string& config, uint64_t seed)
      : rng_(seed), n_states_(n_states) {
    VOLOHM_THROW_UNLESS(n_states >= 1 && n_actions >= 1,
                        "n_states = " << n_states << ", n_actions = "
                                      << n_actions << ": expected >= 1 each");
    learning::AgentConfig agent;
    if (!config.empty()) core::ReadYamlInto(config, "config", agent);
    agent.Validate();
    rule_ = learning::MakeExplorationRule(name, n_states, n_actions, agent);
  }

  // The episode's (epsilon, alpha): a rule may draw its epsilon (random) or
  // change the learning rate (ph-reset).
  py::tuple BeginEpisode(double alpha) {
    const learning::EpisodeSettings s = rule_->BeginEpisode(rng_, alpha);
    return py::make_tuple(s.epsilon, s.alpha);
  }
  double Epsilon(std::optional<int> state) const {
    if (!rule_->per_step()) return rule_->epsilon();
    VOLOHM_THROW_UNLESS(
        state.has_value(),
        "the " << rule_->name() << " rule sets epsilon per state: pass state");
    CheckState(*state);
    return rule_->StepEpsilon(*state);
  }
  void EndEpisode(double episode_return, int steps) {
    rule_->EndEpisode({episode_return, steps});
  }
  void OmEvent(std::optional<std::vector<int>> states) {
    if (!states) return rule_->OnOmEvent();
    for (const int s : *states) CheckState(s);
    rule_->OnOmEventAt(*states);
  }
  void AfterUpdate(int state, double scaled_td_error) {
    CheckState(state);
    rule_->AfterUpdate(state, scaled_td_error);
  }
  learning::ExplorationRule& rule() { return *rule_; }

 private:
  void CheckState(int state) const {
    VOLOHM_THROW_UNLESS(
        state >= 0 && state < n_states_,
        "state " << state << " is outside [0, " << n_states_ << ")");
  }
  core::Rng rng_;
  int n_states_;
  std::unique_ptr<learning::ExplorationRule> rule_;
};

}  // namespace

void BindRules(py::module_& m) {
  py::class_<Rule>(m, "ExplorationRuleCore")
      .def(py::init<const std::string&, int, int, const std::string&,
                    uint64_t>(),
           py::arg("name"), py::arg("n_states"), py::arg("n_actions"),
           py::arg("config"), py::arg("seed"))
      .def("begin_episode", &Rule::BeginEpisode, py::arg("alpha"))
      .def("epsilon", &Rule::Epsilon, py::arg("state") = py::none())
      .def("end_episode", &Rule::EndEpisode, py::arg("episode_return"),
           py::arg("steps"))
      .def("om_event", &Rule::OmEvent, py::arg("states") = py::none())
      .def("mastery", [](Rule& r) { r.rule().OnMastery(); })
      .def("after_update", &Rule::AfterUpdate, py::arg("state"),
           py::arg("scaled_td_error"))
      .def_property_readonly("name", [](Rule& r) { return r.rule().name(); })
      .def_property_readonly("per_step",
                             [](Rule& r) { return r.rule().per_step(); })
      .def_property_readonly("triggers",
                             [](Rule& r) { return r.rule().triggers(); });
  m.def("agent_names", [] { return learning::KnownAgentNames(); });
}

}  // namespace volohm::python
