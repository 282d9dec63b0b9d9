#include "learning/agent_config_yaml.h"

namespace volohm::learning {

void AddAgentConfigKeys(core::Section& top, const std::string& source,
                        AgentConfig& a) {
  top.Custom("learner",
             [&](const YAML::Node& v) {
               core::Section(v, source, "learner")
                   .Field("alpha", a.learner.alpha)
                   .Field("gamma", a.learner.gamma)
                   .Field("initial_q", a.learner.initial_q)
                   .Apply();
             })
      .Custom("fixed",
              [&](const YAML::Node& v) {
                core::Section(v, source, "fixed")
                    .Field("epsilon", a.fixed.epsilon)
                    .Apply();
              })
      .Custom("random",
              [&](const YAML::Node& v) {
                core::Section(v, source, "random")
                    .Field("low", a.random.low)
                    .Field("high", a.random.high)
                    .Apply();
              })
      .Custom(
          "volitional",
          [&](const YAML::Node& v) {
            core::Section s(v, source, "volitional");
            s.Field("spike", a.volitional.spike)
                .Field("floor", a.volitional.floor)
                .Field("factor", a.volitional.factor)
                .Field("rate", a.volitional.rate)
                .Field("window", a.volitional.window)
                .Field("threshold", a.volitional.threshold)
                .Field("refractory_episodes", a.volitional.refractory_episodes)
                .Field("arm_after_mastery", a.volitional.arm_after_mastery)
                .Custom(
                    "decay",
                    [&](const YAML::Node& d) {
                      a.volitional.decay = core::Choose<VolitionalDecay>(
                          s, "decay", s.As<std::string>(d, "decay"),
                          {{"multiplicative", VolitionalDecay::kMultiplicative},
                           {"exponential", VolitionalDecay::kExponential}});
                    })
                .Custom("trigger",
                        [&](const YAML::Node& t) {
                          a.volitional.trigger =
                              core::Choose<VolitionalTrigger>(
                                  s, "trigger", s.As<std::string>(t, "trigger"),
                                  {{"drop", VolitionalTrigger::kDrop},
                                   {"om-event", VolitionalTrigger::kOmEvent},
                                   {"both", VolitionalTrigger::kBoth}});
                        })
                .Apply();
          })
      .Custom("vdbe",
              [&](const YAML::Node& v) {
                core::Section(v, source, "vdbe")
                    .Field("sigma", a.vdbe.sigma)
                    .Field("initial_epsilon", a.vdbe.initial_epsilon)
                    .Apply();
              })
      .Custom("ph_reset",
              [&](const YAML::Node& v) {
                core::Section(v, source, "ph_reset")
                    .Field("initial_epsilon", a.ph_reset.initial_epsilon)
                    .Field("epsilon_floor", a.ph_reset.epsilon_floor)
                    .Field("epsilon_factor", a.ph_reset.epsilon_factor)
                    .Field("alpha_factor", a.ph_reset.alpha_factor)
                    .Field("alpha_floor", a.ph_reset.alpha_floor)
                    .Field("delta", a.ph_reset.test.delta)
                    .Field("lambda", a.ph_reset.test.lambda)
                    .Apply();
              })
      .Custom("dyna", [&](const YAML::Node& v) {
        core::Section(v, source, "dyna")
            .Field("planning_steps", a.dyna.planning_steps)
            .Field("kappa", a.dyna.kappa)
            .Field("epsilon", a.dyna_epsilon)
            .Apply();
      });
}

}  // namespace volohm::learning
