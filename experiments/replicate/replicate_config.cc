#include "experiments/replicate/replicate_config.h"

#include "core/text_file.h"
#include "core/yaml_section.h"

namespace volohm::replicate {

void ApplyReplicateConfig(const std::string& text, const std::string& source,
                          ReplicateOptions& o) {
  const YAML::Node root = core::ParseYaml(text, source);
  if (root.IsNull()) return;
  core::Section top(root, source, "");
  core::YamlReader reader(top);
  o.Serialize(&reader);
  core::WithYamlErrors(source, [&] { top.Apply(); });
}

void LoadReplicateConfig(const std::string& path, ReplicateOptions& options) {
  ApplyReplicateConfig(core::ReadTextFile(path, "config file (YAML or JSON)"),
                       path, options);
}

}  // namespace volohm::replicate
