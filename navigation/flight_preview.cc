#include "navigation/flight_preview.h"

#include <cmath>
#include <functional>
#include <memory>
#include <sstream>

#include "core/text_table.h"
#include "navigation/flight_controllers.h"
#include "navigation/internal/preview_text.h"
#include "navigation/run_flight.h"

namespace volohm::navigation {
namespace {

int CountBlocked(const core::Grid3<uint8_t>& cubes) {
  int n = 0;
  for (int i = 0; i < cubes.size(); ++i) n += cubes[i] ? 1 : 0;
  return n;
}

std::string RouteLine(const char* when, int blocked, int subgoals,
                      double metres) {
  std::string line =
      std::string(when) + ": " + std::to_string(blocked) + " cubes blocked; ";
  line += subgoals < 0 ? "NO ROUTE of cubes from start to goal (no learner "
                         "can reach the goal)"
                       : "fewest subgoals " + std::to_string(subgoals);
  line += std::isfinite(metres)
              ? ", shortest flight " + core::Fixed(metres, 2) + " m\n"
              : ", no flight to the goal at all\n";
  return line;
}

std::string WorldText(const FlightScenario& s) {
  std::string text;
  const auto add = [&](const std::string& part) {
    text += (text.empty() ? "" : ", ") + part;
  };
  if (s.forest_trunks) {
    add("trunks " + core::Fixed(s.forest.height, 1) + " m high at " +
        core::Fixed(s.forest.density, 2) + " per square metre (seed " +
        std::to_string(s.forest_seed) + ")");
  }
  if (!s.cylinders.empty()) {
    add(std::to_string(s.cylinders.size()) + " cylinders");
  }
  if (!s.boxes.empty()) add(std::to_string(s.boxes.size()) + " boxes");
  if (!s.octree.empty()) add("the octree " + s.octree);
  return text.empty() ? "an empty volume" : text;
}

std::string Degrees(double radians) {
  return core::Fixed(radians * 180 / M_PI, 0);
}

std::string SensorText(const FlightScenario& s) {
  if (s.sensor == FlightScenario::Sensor::kLidar) {
    return "lidar " + std::to_string(s.lidar.rings) + " rings x " +
           std::to_string(s.lidar.beams) + " beams over " +
           Degrees(s.lidar.vertical_fov) + " degrees to " +
           core::Fixed(s.lidar.max_range, 1) + " m";
  }
  return "depth camera " + std::to_string(s.camera.cols) + " x " +
         std::to_string(s.camera.rows) + " over " +
         Degrees(s.camera.horizontal_fov) + " x " +
         Degrees(s.camera.vertical_fov) + " degrees to " +
         core::Fixed(s.camera.max_range, 1) + " m along the heading";
}

}  // namespace

FlightPreview PreviewFlight(const FlightScenario& scenario, int episodes,
                            uint64_t seed, int samples) {
  FlightPreview p;
  p.scenario = scenario;
  p.episodes = episodes > 0 ? episodes : scenario.episodes;
  FlightWorld world(scenario, seed);
  const core::Grid3<uint8_t> blocked = world.TrueBlockedCells();
  {
    std::unique_ptr<FlightWorld> after = world.Fork();
    after->ApplyEvents();
    const FlightTruths truths(world, *after);
    const Eigen::Vector3d start = world.Centre(scenario.start);
    p.blocked_before = CountBlocked(blocked);
    p.blocked_after = CountBlocked(after->TrueBlockedCells());
    p.subgoals_before = truths.fewest_before;
    p.subgoals_after = truths.fewest_after;
    p.length_before = FineOptimum(world).LengthFrom(start);
    p.length_after = truths.optimum_after.LengthFrom(start);
    p.refusal = FlightRefusal(world, *after).value_or("");
  }
  // Back and forth to the first free face neighbour of the start (or just
  // scans where there is none), then scans into a belief that holds what
  // the drone sees from there.
  const Eigen::Vector3d a = world.Centre(scenario.start);
  for (const core::Move3& m : core::Moves3(false)) {
    const core::Cell3 n = m.From(scenario.start);
    if (!blocked.Contains(n) || blocked.at(n)) continue;
    const Eigen::Vector3d b = world.Centre(n);
    int k = 0;
    p.motion_ms = internal::MillisecondsOf(
        [&] { world.MoveTo(k++ % 2 == 0 ? b : a); }, samples);
    break;
  }
  p.scan_ms = internal::MillisecondsOf([&] { world.Scan(); }, samples);
  if (p.motion_ms == 0) p.motion_ms = p.scan_ms;
  p.max_learner_decisions = internal::MaxLearnerDecisions(
      scenario.timing, p.episodes, scenario.max_steps);
  return p;
}

std::string FormatFlightPreview(const FlightPreview& p) {
  const FlightScenario& s = p.scenario;
  const mapping::CellFrame3d& f = s.frame;
  std::ostringstream out;
  out << "scenario " << s.name;
  if (!s.spec.empty()) out << " (" << s.spec << ")";
  out << ": valid (flight)\n";
  if (!s.description.empty()) out << "  " << s.description << "\n";
  out << "volume: " << f.layers << " x " << f.rows << " x " << f.cols
      << " cubes (layers, rows, cols) of " << core::Fixed(f.cell_size, 2)
      << " m from (" << core::Fixed(f.origin.x(), 2) << ", "
      << core::Fixed(f.origin.y(), 2) << ", " << core::Fixed(f.origin.z(), 2)
      << "); " << WorldText(s) << "\n"
      << "  belief of " << core::Fixed(s.voxel_size, 3) << " m voxels; "
      << SensorText(s) << ", a scan every " << core::Fixed(s.scan_spacing, 2)
      << " m; drone radius " << core::Fixed(s.drone_radius, 2) << " m\n"
      << "task: start " << core::CellText(s.start) << ", goal "
      << core::CellText(s.goal) << ", " << (s.diagonal ? 26 : 6)
      << " neighbours per subgoal\n"
      << internal::EventTimingText(s.timing);
  if (s.events.empty()) out << " none";
  out << "\n";
  for (const FlightEvent& e : s.events) {
    out << "  " << FlightEventText(s, e) << "\n";
  }
  out << RouteLine("before the events", p.blocked_before, p.subgoals_before,
                   p.length_before)
      << RouteLine("after the events", p.blocked_after, p.subgoals_after,
                   p.length_after);
  if (!p.refusal.empty()) {
    out << "navigate, compare and tune refuse to fly it: " << p.refusal << "\n";
  }
  out << internal::CostText(p.scan_ms, p.motion_ms, "flight",
                            p.max_learner_decisions, s.timing.max_episodes,
                            p.episodes, s.max_steps);
  return out.str();
}

}  // namespace volohm::navigation
