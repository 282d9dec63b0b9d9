// What the ground's and the flight's scenario files share: the `timing`
// section. Internal to navigation/.
#pragma once

#include <string>

#include "core/yaml_section.h"
#include "navigation/scenario.h"

namespace volohm::navigation::internal {

inline void ReadEventTiming(const YAML::Node& node, const std::string& source,
                            NavEventTiming& timing) {
  core::Section(node, source, "timing")
      .Field("min_episodes", timing.min_episodes)
      .Field("max_episodes", timing.max_episodes)
      .Field("mastery_streak", timing.mastery_streak)
      .Field("route_fraction", timing.route_fraction)
      .Apply();
}

}  // namespace volohm::navigation::internal
