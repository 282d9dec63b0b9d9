#include "navigation/navigation_config.h"

#include "core/text_file.h"
#include "core/yaml_section.h"

namespace volohm::navigation {

void ApplyNavConfig(const std::string& text, const std::string& source,
                    NavOptions& o) {
  core::ReadYamlInto(text, source, o);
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

nlohmann::json NavConfigToJson(const NavOptions& o) { return core::ToJson(o); }

}  // namespace volohm::navigation
