#include "navigation/navigation_config.h"

#include "core/text_file.h"
#include "core/yaml_section.h"
#include "learning/agent_config_json.h"
#include "learning/agent_config_yaml.h"

namespace volohm::navigation {

using core::Section;

void ApplyNavConfig(const std::string& text, const std::string& source,
                    NavOptions& o) {
  const YAML::Node root = core::ParseYaml(text, source);
  if (root.IsNull()) return;
  core::Section top(root, source, "");
  top.Field("seed", o.seed)
      .Field("episodes", o.episodes)
      .Field("local_radius", o.local_radius)
      .Custom(
          "controllers",
          [&](const YAML::Node& v) {
            try {
              o.controllers =
                  ParseNavControllers(top.As<std::string>(v, "controllers"));
            } catch (const core::InputError& e) {
              throw core::InputError(core::Where(source, v) + ": " + e.what());
            }
          })
      .Custom("rewards",
              [&](const YAML::Node& v) {
                core::Section(v, source, "rewards")
                    .Field("goal", o.rewards.goal_reward)
                    .Field("hazard", o.rewards.hazard_reward)
                    .Field("step", o.rewards.step_reward)
                    .Apply();
              })
      .Custom("planner", [&](const YAML::Node& v) {
        core::Section(v, source, "planner")
            .Field("time_limit", o.planner_time_limit)
            .Field("iterations", o.planner_iterations)
            .Apply();
      });
  learning::AddAgentConfigKeys(top, source, o.agent);
  core::WithYamlErrors(source, [&] { top.Apply(); });
  try {
    o.ValidateSettings();
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
}

void LoadNavConfig(const std::string& path, NavOptions& options) {
  ApplyNavConfig(core::ReadTextFile(path, "config file (YAML or JSON)"), path,
                 options);
}

nlohmann::json NavConfigToJson(const NavOptions& o) {
  std::string controllers;
  for (const NavController& c : o.controllers) {
    controllers += (controllers.empty() ? "" : ",") + c.name;
  }
  nlohmann::json config = {
      {"seed", o.seed},
      {"episodes", o.episodes},
      {"controllers", controllers},
      {"local_radius", o.local_radius},
      {"rewards",
       {{"goal", o.rewards.goal_reward},
        {"hazard", o.rewards.hazard_reward},
        {"step", o.rewards.step_reward}}},
      {"planner",
       {{"time_limit", o.planner_time_limit},
        {"iterations", o.planner_iterations}}},
  };
  config.update(learning::AgentConfigToJson(o.agent, o.agent.learner));
  return config;
}

}  // namespace volohm::navigation
