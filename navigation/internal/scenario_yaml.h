// What the ground's and the flight's scenario files share: the `timing`
// section, and how a printed scenario writes numbers, strings and paths.
// Internal to navigation/.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

#include "core/decimal.h"
#include "core/yaml_section.h"
#include "navigation/scenario.h"

namespace volohm::navigation::internal {

inline std::string YamlReal(double value) {
  return core::ShortestDecimal(value);
}

// A YAML string in double quotes, with quotes and backslashes escaped.
inline std::string YamlQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Absolute: a printed file may be read from anywhere, and a relative path
// is taken from the file's own directory.
inline std::string YamlPath(const std::string& path) {
  return YamlQuoted(
      std::filesystem::absolute(path).lexically_normal().string());
}

inline void WriteEventTiming(const NavEventTiming& timing, std::ostream& out) {
  out << "timing:  # when the events happen\n"
      << "  min_episodes: " << timing.min_episodes << "\n"
      << "  max_episodes: " << timing.max_episodes << "\n"
      << "  mastery_streak: " << timing.mastery_streak << "\n"
      << "  route_fraction: " << YamlReal(timing.route_fraction) << "\n";
}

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
