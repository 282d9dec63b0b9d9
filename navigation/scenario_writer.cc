#include "navigation/scenario_writer.h"

#include <filesystem>
#include <sstream>
#include <string>

#include "core/decimal.h"

namespace volohm::navigation {
namespace {

std::string Number(double value) { return core::ShortestDecimal(value); }

// A YAML string in double quotes, with quotes and backslashes escaped.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string FormatScenario(const NavScenario& s) {
  std::ostringstream out;
  out << "# volohm scenario; every key is written, defaults included.\n"
      << "# Cells are [row, col] of the abstract grid: row 0 is the first row\n"
      << "# of world.grid and lies at the lowest y; metres are world units.\n"
      << "name: " << Quoted(s.name) << "\n";
  if (!s.description.empty()) {
    out << "description: " << Quoted(s.description) << "\n";
  }
  // Paths absolute: the file may be read from anywhere, and a relative
  // path is taken from the file's own directory.
  const auto path = [](const std::string& p) {
    return Quoted(std::filesystem::absolute(p).lexically_normal().string());
  };
  out << "world:\n";
  if (!s.map.empty()) {
    out << "  map: " << path(s.map) << "\n";
  } else if (!s.grid.empty()) {
    out << "  grid: |\n";
    for (const std::string& row : s.grid) out << "    " << row << "\n";
  }
  if (!s.octree.empty()) out << "  octree: " << path(s.octree) << "\n";
  if (s.grid.empty()) {
    out << "  rows: " << s.rows << "\n  cols: " << s.cols << "\n";
  }
  out << "  origin: [" << Number(s.origin.x()) << ", " << Number(s.origin.y())
      << "]  # world x, y of cell [0, 0]'s corner, metres\n"
      << "  cell_size: " << Number(s.cell_size) << "  # metres\n"
      << "  obstacle_height: " << Number(s.obstacle_height) << "  # metres\n"
      << "  voxel_size: " << Number(s.voxel_size)
      << "  # the belief octree's resolution, metres\n"
      << "robot:\n"
      << "  radius: " << Number(s.robot_radius) << "  # metres\n"
      << "  z_min: " << Number(s.z_min) << "  # its height band, metres\n"
      << "  z_max: " << Number(s.z_max) << "\n"
      << "  speed: " << Number(s.speed) << "  # metres per second\n"
      << "sensor:\n"
      << "  beams: " << s.lidar.beams << "\n"
      << "  field_of_view: " << Number(s.lidar.field_of_view) << "  # radians\n"
      << "  max_range: " << Number(s.lidar.max_range) << "  # metres\n"
      << "  mount_height: " << Number(s.lidar.mount_height)
      << "  # metres above the floor\n"
      << "  range_noise_sd: " << Number(s.lidar.range_noise_sd)
      << "  # metres\n"
      << "  dropout: " << Number(s.lidar.dropout)
      << "  # probability a beam returns nothing\n"
      << "  scan_spacing: " << Number(s.scan_spacing)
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
  out << "timing:  # when the events happen\n"
      << "  min_episodes: " << s.timing.min_episodes << "\n"
      << "  max_episodes: " << s.timing.max_episodes << "\n"
      << "  mastery_streak: " << s.timing.mastery_streak << "\n"
      << "  route_fraction: " << Number(s.timing.route_fraction) << "\n"
      << "episodes: " << s.episodes << "  # post-event budget\n"
      << "max_steps: " << s.max_steps << "  # subgoals per episode\n"
      << "eight_connected: " << (s.eight_connected ? "true" : "false") << "\n"
      << "expect_recovery: " << (s.expect_recovery ? "true" : "false")
      << "  # false: the events may cut the goal off\n";
  return out.str();
}

}  // namespace volohm::navigation
