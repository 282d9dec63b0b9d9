#include "navigation/scenario_preview.h"

#include <functional>
#include <memory>
#include <sstream>

#include "core/check.h"
#include "core/text_table.h"
#include "navigation/internal/preview_text.h"
#include "navigation/nav_world.h"

namespace volohm::navigation {
namespace {

// As the learners' optimum (internal::OptimalLength), with the path.
planning::GridPathResult ShortestRoute(const NavScenario& s,
                                       const core::Grid<uint8_t>& blocked,
                                       core::Cell goal) {
  planning::GridPathResult route =
      planning::GridAStar(blocked, s.start, goal, internal::ConnectivityOf(s));
  route.length *= s.cell_size;
  return route;
}

std::string RouteLine(const char* when, const planning::GridPathResult& r) {
  if (!r.found) {
    return std::string(when) +
           ": NO ROUTE from start to goal on the abstract cells (no learner "
           "can reach the goal; the planner, which plans in metres, may still "
           "find a way through a gap narrower than a cell)\n";
  }
  return std::string(when) + ": shortest route " + core::Fixed(r.length, 2) +
         " m, " + std::to_string(r.path.size() - 1) + " subgoals\n";
}

// Row 0 first, as in world.grid: '#' obstacle, '.' free, '*' the route,
// 'S' the start, 'G' the goal; the events' cells as 'x' (blocked), 'o'
// (cleared) and 'g' (the new goal) on the picture before them.
std::string Picture(const ScenarioPreview& p, bool after) {
  const NavScenario& s = p.scenario;
  const core::Grid<uint8_t>& truth = after ? p.truth_after : p.truth_before;
  std::vector<std::string> rows(s.rows, std::string(s.cols, '.'));
  for (int i = 0; i < truth.size(); ++i) {
    const core::Cell c = truth.CellOf(i);
    if (truth[i]) rows[c.row][c.col] = '#';
  }
  const planning::GridPathResult& route =
      after ? p.route_after : p.route_before;
  for (const core::Cell& c : route.path) rows[c.row][c.col] = '*';
  if (!after) {
    for (const NavEvent& e : s.events) {
      const char mark = e.kind == NavEvent::Kind::kBlock     ? 'x'
                        : e.kind == NavEvent::Kind::kUnblock ? 'o'
                                                             : 'g';
      for (const core::Cell& c : e.cells) rows[c.row][c.col] = mark;
    }
  }
  const core::Cell goal = after ? p.goal_after : s.goal;
  rows[s.start.row][s.start.col] = 'S';
  rows[goal.row][goal.col] = 'G';
  std::string text;
  for (const std::string& row : rows) text += "  " + row + "\n";
  return text;
}

// The true cells and shortest routes before and after the events.
void TrueRoutes(const NavWorld& world, ScenarioPreview& p) {
  const NavScenario& s = world.scenario();
  p.truth_before = world.TrueBlockedCells();
  p.route_before = ShortestRoute(s, p.truth_before, s.goal);
  const std::unique_ptr<NavWorld> changed = world.Fork();
  changed->ApplyEvents();
  p.truth_after = changed->TrueBlockedCells();
  p.goal_after = changed->goal();
  p.route_after = ShortestRoute(s, p.truth_after, p.goal_after);
}

std::string EventsText(const NavScenario& s) {
  std::string text;
  for (const NavEvent& e : s.events) {
    text += (text.empty() ? "" : ", ") + std::string(NavEventKindName(e.kind));
    for (const core::Cell& c : e.cells) text += " " + core::CellText(c);
  }
  return text.empty() ? "none" : text;
}

}  // namespace

void RequireFeasible(const NavScenario& scenario) {
  const NavWorld world(scenario, 0);
  ScenarioPreview p;
  TrueRoutes(world, p);
  const std::string where = "scenario '" + scenario.name + "'";
  VOLOHM_THROW_UNLESS(p.route_before.found,
                      where << ": no route leads from the start "
                            << core::CellText(scenario.start) << " to the goal "
                            << core::CellText(scenario.goal)
                            << " on the true cells (as a robot of radius "
                            << scenario.robot_radius
                            << " m sees them), before any event; expected "
                               "one (navigate --dry-run draws the cells)");
  VOLOHM_THROW_UNLESS(
      p.route_after.found || !scenario.expect_recovery,
      where << ": after its events (" << EventsText(scenario)
            << ") no route leads from the start "
            << core::CellText(scenario.start) << " to the goal "
            << core::CellText(p.goal_after)
            << " on the true cells, so no controller can recover; expected "
               "one, or expect_recovery: false in the scenario to run it "
               "anyway");
}

ScenarioPreview PreviewScenario(const NavScenario& scenario, int episodes,
                                uint64_t seed, int samples) {
  ScenarioPreview p;
  p.scenario = scenario;
  p.episodes = episodes > 0 ? episodes : scenario.episodes;
  NavWorld world(scenario, seed);
  TrueRoutes(world, p);
  // Back and forth along the first step of the route (or just scans where
  // there is none): the motion checks and the scans on the way. The scans
  // after, into a belief that holds what the robot sees from there (the
  // first scans into empty space cost the most).
  if (p.route_before.found && p.route_before.path.size() >= 2) {
    const Eigen::Vector2d a = world.Centre(p.route_before.path[0]);
    const Eigen::Vector2d b = world.Centre(p.route_before.path[1]);
    int k = 0;
    p.motion_ms = internal::MillisecondsOf(
        [&] { world.MoveTo(k++ % 2 == 0 ? b : a); }, samples);
  }
  p.scan_ms = internal::MillisecondsOf([&] { world.Scan(); }, samples);
  if (p.motion_ms == 0) p.motion_ms = p.scan_ms;
  p.max_learner_decisions = internal::MaxLearnerDecisions(
      scenario.timing, p.episodes, scenario.max_steps);
  return p;
}

std::string FormatScenarioPreview(const ScenarioPreview& p) {
  const NavScenario& s = p.scenario;
  std::ostringstream out;
  out << "scenario " << s.name;
  if (!s.spec.empty()) out << " (" << s.spec << ")";
  out << ": valid\n";
  if (!s.description.empty()) out << "  " << s.description << "\n";
  out << "world: " << s.rows << " x " << s.cols << " cells of "
      << core::Fixed(s.cell_size, 2) << " m from ("
      << core::Fixed(s.origin.x(), 2) << ", " << core::Fixed(s.origin.y(), 2)
      << ")";
  if (!s.map.empty()) {
    out << ", from the map " << s.map;
  } else if (!s.octree.empty()) {
    out << ", over the octree " << s.octree;
  }
  out << "\n  belief of " << core::Fixed(s.voxel_size, 3) << " m voxels; lidar "
      << s.lidar.beams << " beams to " << core::Fixed(s.lidar.max_range, 1)
      << " m, a scan every " << core::Fixed(s.scan_spacing, 2)
      << " m; robot radius " << core::Fixed(s.robot_radius, 2) << " m\n";
  out << "task: start " << core::CellText(s.start) << ", goal "
      << core::CellText(s.goal) << ", " << (s.eight_connected ? 8 : 4)
      << " neighbours per subgoal\n";
  out << internal::EventTimingText(s.timing);
  if (s.events.empty()) out << " none";
  out << "\n";
  for (const NavEvent& e : s.events) {
    out << "  " << NavEventKindName(e.kind);
    for (const core::Cell& c : e.cells) out << " " << core::CellText(c);
    out << "\n";
  }
  out << RouteLine("before the events", p.route_before)
      << RouteLine("after the events", p.route_after);
  if (!p.route_before.found || (!p.route_after.found && s.expect_recovery)) {
    out << "navigate, compare and tune refuse to run it"
        << (p.route_before.found ? " (unless expect_recovery: false)" : "")
        << "\n";
  }
  if (s.cols <= 100 && s.rows <= 60) {
    out << "\nbefore (row 0 first; # obstacle, * route, x blocked, o cleared, "
           "g new goal):\n"
        << Picture(p, false) << "\nafter:\n"
        << Picture(p, true) << "\n";
  } else {
    out << "(" << s.rows << " x " << s.cols
        << " cells: too large to draw here; navigate --out draws map.png)\n";
  }
  out << internal::CostText(p.scan_ms, p.motion_ms, "motion",
                            p.max_learner_decisions, s.timing.max_episodes,
                            p.episodes, s.max_steps);
  return out.str();
}

}  // namespace volohm::navigation
