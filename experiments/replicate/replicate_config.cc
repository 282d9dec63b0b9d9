#include "experiments/replicate/replicate_config.h"

#include "core/text_file.h"
#include "core/yaml_section.h"

namespace volohm::replicate {

void ApplyReplicateConfig(const std::string& text, const std::string& source,
                          ReplicateOptions& o) {
  core::ReadYamlInto(text, source, o);
}

void LoadReplicateConfig(const std::string& path, ReplicateOptions& options) {
  ApplyReplicateConfig(core::ReadTextFile(path, "config file (YAML or JSON)"),
                       path, options);
}

}  // namespace volohm::replicate
