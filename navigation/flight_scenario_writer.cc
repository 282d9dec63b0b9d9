// A flight scenario as a scenario file (navigation/flight_scenario.h), every
// key written, so that ParseFlightScenario reads it back to the same
// scenario. Backs `volohm navigate --print-scenario` in flight.
#include <sstream>
#include <string>

#include "navigation/flight_scenario.h"
#include "navigation/internal/scenario_yaml.h"

namespace volohm::navigation {
namespace {

using internal::YamlReal;

std::string PointText(const Eigen::Vector3d& p) {
  return "[" + YamlReal(p.x()) + ", " + YamlReal(p.y()) + ", " +
         YamlReal(p.z()) + "]";
}

std::string FloorPointText(const Eigen::Vector2d& p) {
  return "[" + YamlReal(p.x()) + ", " + YamlReal(p.y()) + "]";
}

std::string BoxText(const mapping::Box& box) {
  return "[" + PointText(box.min) + ", " + PointText(box.max) + "]";
}

}  // namespace

std::string FormatFlightScenario(const FlightScenario& s) {
  const mapping::CellFrame3d& f = s.frame;
  std::ostringstream out;
  out << "# volohm flight scenario; every key is written, defaults included.\n"
      << "# Cubes are [layer, row, col]: layer along z, row along y, col\n"
      << "# along x, from the volume's origin; metres, z up, floor at z = 0.\n"
      << "name: " << internal::YamlQuoted(s.name) << "\n";
  if (!s.description.empty()) {
    out << "description: " << internal::YamlQuoted(s.description) << "\n";
  }
  out << "volume:\n"
      << "  origin: " << PointText(f.origin)
      << "  # the corner of cube [0, 0, 0], metres\n"
      << "  cubes: [" << f.layers << ", " << f.rows << ", " << f.cols
      << "]  # layers, rows, cols\n"
      << "  cube_size: " << YamlReal(f.cell_size) << "  # metres\n"
      << "  voxel_size: " << YamlReal(s.voxel_size)
      << "  # the belief octree's resolution, metres\n";
  if (!s.octree.empty()) {
    out << "  octree: " << internal::YamlPath(s.octree) << "\n";
  }
  if (s.forest_trunks) {
    const mapping::ForestOptions& forest = s.forest;
    out << "  forest:  # vertical trunks, drawn from the seed\n"
        << "    min: " << FloorPointText(forest.min) << "\n"
        << "    max: " << FloorPointText(forest.max) << "\n"
        << "    height: " << YamlReal(forest.height) << "\n"
        << "    density: " << YamlReal(forest.density)
        << "  # trunks per square metre\n"
        << "    min_radius: " << YamlReal(forest.min_radius) << "\n"
        << "    max_radius: " << YamlReal(forest.max_radius) << "\n"
        << "    seed: " << s.forest_seed << "\n";
    if (forest.clearings.empty()) {
      out << "    clearings: []\n";
    } else {
      out << "    clearings:\n";
      for (const mapping::Clearing& c : forest.clearings) {
        out << "      - centre: " << FloorPointText(c.centre) << "\n"
            << "        radius: " << YamlReal(c.radius) << "\n";
      }
    }
  }
  if (s.cylinders.empty()) {
    out << "  cylinders: []\n";
  } else {
    out << "  cylinders:  # vertical, from z[0] to z[1]\n";
    for (const mapping::Cylinder& c : s.cylinders) {
      out << "    - {centre: " << FloorPointText(c.centre)
          << ", radius: " << YamlReal(c.radius) << ", z: [" << YamlReal(c.z_min)
          << ", " << YamlReal(c.z_max) << "]}\n";
    }
  }
  if (s.boxes.empty()) {
    out << "  boxes: []\n";
  } else {
    out << "  boxes:  # lowest and highest corners\n";
    for (const mapping::Box& box : s.boxes) {
      out << "    - " << BoxText(box) << "\n";
    }
  }
  out << "drone:\n"
      << "  radius: " << YamlReal(s.drone_radius) << "  # metres\n"
      << "  speed: " << YamlReal(s.speed) << "  # metres per second\n"
      << "sensor:\n";
  if (s.sensor == FlightScenario::Sensor::kLidar) {
    const mapping::Lidar3dOptions& l = s.lidar;
    out << "  kind: lidar  # or depth_camera\n"
        << "  rings: " << l.rings << "\n"
        << "  beams: " << l.beams << "  # per ring\n"
        << "  vertical_fov: " << YamlReal(l.vertical_fov) << "  # radians\n"
        << "  max_range: " << YamlReal(l.max_range) << "  # metres\n"
        << "  mount_height: " << YamlReal(l.mount_height)
        << "  # metres above the drone's centre\n"
        << "  range_noise_sd: " << YamlReal(l.range_noise_sd) << "  # metres\n"
        << "  dropout: " << YamlReal(l.dropout)
        << "  # probability a beam returns nothing\n";
  } else {
    const mapping::DepthCameraOptions& c = s.camera;
    out << "  kind: depth_camera  # looks along the drone's heading\n"
        << "  rows: " << c.rows << "\n"
        << "  cols: " << c.cols << "\n"
        << "  vertical_fov: " << YamlReal(c.vertical_fov) << "  # radians\n"
        << "  horizontal_fov: " << YamlReal(c.horizontal_fov) << "  # radians\n"
        << "  pitch: " << YamlReal(c.pitch)
        << "  # radians, positive looks down\n"
        << "  max_range: " << YamlReal(c.max_range) << "  # metres\n"
        << "  mount_height: " << YamlReal(c.mount_height)
        << "  # metres above the drone's centre\n"
        << "  range_noise_sd: " << YamlReal(c.range_noise_sd) << "  # metres\n"
        << "  dropout: " << YamlReal(c.dropout)
        << "  # probability a beam returns nothing\n";
  }
  out << "  scan_spacing: " << YamlReal(s.scan_spacing)
      << "  # metres flown between scans\n"
      << "start: " << core::CellText(s.start) << "\n"
      << "goal: " << core::CellText(s.goal) << "\n";
  if (s.events.empty()) {
    out << "events: []\n";
  } else {
    out << "events:\n";
    for (const FlightEvent& e : s.events) {
      out << "  - " << FlightEventKindName(e.kind) << ": ";
      switch (e.kind) {
        case FlightEvent::Kind::kBlock:
          out << BoxText(e.box);
          break;
        case FlightEvent::Kind::kUnblock:
          out << e.obstacle << "  # an index into volume.boxes";
          break;
        case FlightEvent::Kind::kMoveGoal:
          out << core::CellText(e.goal);
          break;
      }
      out << "\n";
    }
  }
  internal::WriteEventTiming(s.timing, out);
  out << "episodes: " << s.episodes << "  # post-event budget\n"
      << "max_steps: " << s.max_steps << "  # subgoals per episode\n"
      << "diagonal: " << (s.diagonal ? "true" : "false")
      << "  # 26 neighbours; false: the 6 faces\n"
      << "expect_recovery: " << (s.expect_recovery ? "true" : "false")
      << "  # false: the events may cut the goal off\n";
  return out.str();
}

}  // namespace volohm::navigation
