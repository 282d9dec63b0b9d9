#include "experiments/replicate/replicate_config.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "core/check.h"
#include "core/text_file.h"
#include "core/yaml_section.h"
#include "learning/agent_config_yaml.h"

namespace volohm::replicate {

using core::Choose;
using core::Section;

void ApplyReplicateConfig(const std::string& text, const std::string& source,
                          ReplicateOptions& o) {
  const YAML::Node root = core::ParseYaml(text, source);
  if (root.IsNull()) return;
  learning::AgentConfig& a = o.agent;
  core::Section top(root, source, "");
  std::string protocol, criterion, tie_break, event_text;
  top.Field("map", o.map)
      .Field("slippery", o.slippery)
      .Field("success_rate", o.success_rate)
      .Field("max_episode_steps", o.max_episode_steps)
      .Field("trials", o.trials)
      .Field("seed", o.seed)
      .Field("threads", o.threads)
      .Field("min_post_episodes", o.min_post_episodes)
      .Field("pre_trace_episodes", o.pre_trace_episodes)
      .Field("bootstrap_resamples", o.bootstrap_resamples)
      .Custom("agents",
              [&](const YAML::Node& v) {
                if (v.IsScalar() && v.as<std::string>() == "all") {
                  o.agents = learning::KnownAgentNames();
                } else {
                  o.agents = top.As<std::vector<std::string>>(v, "agents");
                }
              })
      .Custom("protocol",
              [&](const YAML::Node& v) {
                o.protocol = core::Choose<Protocol>(
                    top, "protocol", top.As<std::string>(v, "protocol"),
                    {{"corrected", Protocol::kCorrected},
                     {"released", Protocol::kReleased}});
              })
      .Custom("criterion",
              [&](const YAML::Node& v) {
                o.criterion = core::Choose<Criterion>(
                    top, "criterion", top.As<std::string>(v, "criterion"),
                    {{"behaviour", Criterion::kBehaviour},
                     {"greedy", Criterion::kGreedy}});
              })
      .Custom("budget",
              [&](const YAML::Node& v) { o.budget = top.As<int>(v, "budget"); })
      .Custom("tie_break",
              [&](const YAML::Node& v) {
                o.tie_break = core::Choose<learning::TieBreak>(
                    top, "tie_break", top.As<std::string>(v, "tie_break"),
                    {{"random", learning::TieBreak::kRandom},
                     {"first", learning::TieBreak::kFirst}});
              })
      .Custom("mask_terminals",
              [&](const YAML::Node& v) {
                o.mask_terminals = top.As<bool>(v, "mask_terminals");
              })
      .Custom("event",
              [&](const YAML::Node& v) {
                if (v.IsSequence()) {
                  o.event.automatic = false;
                  o.event.cells = top.As<std::vector<int>>(v, "event");
                } else if (top.As<std::string>(v, "event") == "auto") {
                  o.event.automatic = true;
                  o.event.cells.clear();
                } else {
                  VOLOHM_THROW_UNLESS(
                      false, source << ": key 'event' has the value '"
                                    << YAML::Dump(v)
                                    << "'; expected a list of cells or auto");
                }
              })
      .Custom("mastery",
              [&](const YAML::Node& v) {
                core::Section(v, source, "mastery")
                    .Field("k", o.mastery.k)
                    .Field("min_episodes", o.mastery.min_episodes)
                    .Field("max_episodes", o.mastery.max_episodes)
                    .Apply();
              })
      .Custom("greedy",
              [&](const YAML::Node& v) {
                core::Section(v, source, "greedy")
                    .Field("k", o.greedy_k)
                    .Field("tolerance", o.greedy_tolerance)
                    .Apply();
              })
      .Custom("behaviour",
              [&](const YAML::Node& v) {
                core::Section(v, source, "behaviour")
                    .Field("window", o.behaviour_window)
                    .Field("threshold", o.behaviour_threshold)
                    .Apply();
              })
      .Custom("metrics", [&](const YAML::Node& v) {
        core::Section s(v, source, "metrics");
        s.Field("mi_window", o.mi_window)
            .Field("sampen_window", o.sampen_window)
            .Field("entropy_window", o.entropy_window)
            .Custom(
                "sampen",
                [&](const YAML::Node& e) {
                  core::Section t(e, source, "metrics.sampen");
                  t.Field("m", o.sampen.m)
                      .Field("r", o.sampen.r)
                      .Custom("tolerance",
                              [&](const YAML::Node& x) {
                                o.sampen.tolerance =
                                    core::Choose<core::ToleranceRule>(
                                        t, "tolerance",
                                        t.As<std::string>(x, "tolerance"),
                                        {{"sd-population",
                                          core::ToleranceRule::kSdPopulation},
                                         {"sd-sample",
                                          core::ToleranceRule::kSdSample},
                                         {"absolute",
                                          core::ToleranceRule::kAbsolute}});
                              })
                      .Custom(
                          "comparison",
                          [&](const YAML::Node& x) {
                            o.sampen.comparison =
                                core::Choose<core::MatchComparison>(
                                    t, "comparison",
                                    t.As<std::string>(x, "comparison"),
                                    {{"strict", core::MatchComparison::kStrict},
                                     {"inclusive",
                                      core::MatchComparison::kInclusive}});
                          })
                      .Apply();
                })
            .Apply();
      });
  learning::AddAgentConfigKeys(top, source, a);
  core::WithYamlErrors(source, [&] { top.Apply(); });
}

void LoadReplicateConfig(const std::string& path, ReplicateOptions& options) {
  ApplyReplicateConfig(core::ReadTextFile(path, "config file (YAML or JSON)"),
                       path, options);
}

}  // namespace volohm::replicate
