#include "navigation/scenario_writer.h"

#include <sstream>
#include <string>

#include "navigation/internal/scenario_yaml.h"

namespace volohm::navigation {

using internal::YamlPath;
using internal::YamlQuoted;
using internal::YamlReal;

std::string FormatScenario(const NavScenario& s) {
  std::ostringstream out;
  out << "# volohm scenario; every key is written, defaults included.\n"
      << "# Cells are [row, col] of the abstract grid: row 0 is the first row\n"
      << "# of world.grid and lies at the lowest y; metres are world units.\n"
      << "name: " << YamlQuoted(s.name) << "\n";
  if (!s.description.empty()) {
    out << "description: " << YamlQuoted(s.description) << "\n";
  }
  out << "world:\n";
  if (!s.map.empty()) {
    out << "  map: " << YamlPath(s.map) << "\n";
  } else if (!s.grid.empty()) {
    out << "  grid: |\n";
    for (const std::string& row : s.grid) out << "    " << row << "\n";
  }
  if (!s.octree.empty()) out << "  octree: " << YamlPath(s.octree) << "\n";
  if (s.grid.empty()) {
    out << "  rows: " << s.rows << "\n  cols: " << s.cols << "\n";
  }
  out << "  origin: [" << YamlReal(s.origin.x()) << ", "
      << YamlReal(s.origin.y())
      << "]  # world x, y of cell [0, 0]'s corner, metres\n"
      << "  cell_size: " << YamlReal(s.cell_size) << "  # metres\n"
      << "  obstacle_height: " << YamlReal(s.obstacle_height) << "  # metres\n"
      << "  voxel_size: " << YamlReal(s.voxel_size)
      << "  # the belief octree's resolution, metres\n"
      << "robot:\n"
      << "  radius: " << YamlReal(s.robot_radius) << "  # metres\n"
      << "  z_min: " << YamlReal(s.z_min) << "  # its height band, metres\n"
      << "  z_max: " << YamlReal(s.z_max) << "\n"
      << "  speed: " << YamlReal(s.speed) << "  # metres per second\n"
      << "sensor:\n"
      << "  beams: " << s.lidar.beams << "\n"
      << "  field_of_view: " << YamlReal(s.lidar.field_of_view)
      << "  # radians\n"
      << "  max_range: " << YamlReal(s.lidar.max_range) << "  # metres\n"
      << "  mount_height: " << YamlReal(s.lidar.mount_height)
      << "  # metres above the floor\n"
      << "  range_noise_sd: " << YamlReal(s.lidar.range_noise_sd)
      << "  # metres\n"
      << "  dropout: " << YamlReal(s.lidar.dropout)
      << "  # probability a beam returns nothing\n"
      << "  scan_spacing: " << YamlReal(s.scan_spacing)
      << "  # metres driven between scans\n"
      << "start: " << core::CellText(s.start) << "\n"
      << "goal: " << core::CellText(s.goal) << "\n";
  if (s.events.empty()) {
    out << "events: []\n";
  } else {
    out << "events:\n";
    for (const NavEvent& event : s.events) {
      out << "  - " << NavEventKindName(event.kind) << ": [";
      for (size_t i = 0; i < event.cells.size(); ++i) {
        out << (i ? ", " : "") << core::CellText(event.cells[i]);
      }
      out << "]\n";
    }
  }
  internal::WriteEventTiming(s.timing, out);
  out << "episodes: " << s.episodes << "  # post-event budget\n"
      << "max_steps: " << s.max_steps << "  # subgoals per episode\n"
      << "eight_connected: " << (s.eight_connected ? "true" : "false") << "\n"
      << "expect_recovery: " << (s.expect_recovery ? "true" : "false")
      << "  # false: the events may cut the goal off\n";
  return out.str();
}

}  // namespace volohm::navigation
