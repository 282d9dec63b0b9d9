#include "navigation/builtin_scenarios.h"

#include <filesystem>
#include <sstream>

#include "core/check.h"
#include "learning/sutton_barto.h"
#include "navigation/flight_scenario.h"

namespace volohm::navigation {
namespace {

NavEvent Block(std::vector<core::Cell> cells) {
  return {NavEvent::Kind::kBlock, std::move(cells), 0};
}

// Gymnasium's maps with holes as pillars ('#').
std::vector<std::string> Lake(std::vector<std::string> rows) {
  for (std::string& row : rows) {
    for (char& c : row) c = c == 'H' ? '#' : '.';
  }
  return rows;
}

// One of Sutton and Barto's mazes (learning/sutton_barto.h) as a grid
// world: its layout before the change, and the change as events (cells that
// turn walls block, cells that open unblock).
NavScenario MazeScenario(const std::string& name,
                         const std::string& description,
                         const learning::SuttonBartoMaze& maze) {
  std::vector<core::Cell> blocked, opened;
  for (int r = 0; r < static_cast<int>(maze.before.size()); ++r) {
    for (int c = 0; c < static_cast<int>(maze.before[r].size()); ++c) {
      const bool was = maze.before[r][c] == '#', is = maze.after[r][c] == '#';
      if (!was && is) blocked.push_back({r, c});
      if (was && !is) opened.push_back({r, c});
    }
  }
  std::vector<NavEvent> events;
  if (!blocked.empty()) events.push_back({NavEvent::Kind::kBlock, blocked, 0});
  if (!opened.empty()) events.push_back({NavEvent::Kind::kUnblock, opened, 0});
  return GridNavScenario(name, description, maze.before, maze.start, maze.goal,
                         events);
}

NavScenario Geb079(const std::string& data_dir) {
  NavScenario s;
  s.name = "geb079";
  s.description =
      "OctoMap's scanned building floor (0.08 m voxels), its corridor in "
      "0.5 m cells; a 1 m box is dropped into the corridor on the route";
  s.octree = data_dir + "/octomap/geb079.bt";
  // The corridor's band, 5 m wide and centred on its axis (y = 0), in 0.5 m
  // cells: 1 m cells inflated by the robot's radius leave the corridor a
  // single cell wide and broken by door frames, so no box could be passed.
  s.origin = {-8.0, -2.5};
  s.rows = 10;
  s.cols = 78;
  s.cell_size = 0.5;
  s.voxel_size = 0.08;
  s.robot_radius = 0.2;
  s.z_min = 0.2;
  s.z_max = 1.5;
  s.obstacle_height = 1.5;
  s.lidar.beams = 720;  // 0.5 degrees: with 360 the box went unseen
  s.lidar.max_range = 8.0;
  s.lidar.mount_height = 0.5;
  s.lidar.range_noise_sd = 0.02;
  s.start = {5, 25};  // x = 4.75
  s.goal = {5, 57};   // x = 20.75
  // x in [12.5, 13.5], y in [-0.5, 0.5]: the middle of the corridor.
  s.events = {Block({{4, 41}, {4, 42}, {5, 41}, {5, 42}})};
  return s;
}

}  // namespace

std::vector<std::string> BuiltinScenarioNames() {
  return {"frozenlake4x4", "frozenlake8x8", "blocking-maze",
          "shortcut-maze", "warehouse",     "geb079"};
}

NavScenario BuiltinScenario(const std::string& name,
                            const std::string& data_dir) {
  NavScenario s;
  if (name == "frozenlake4x4") {
    s = GridNavScenario(
        name,
        "the paper's 4x4 lake lifted into 3D (1 m cells, pillars for holes); "
        "state 9 becomes a pillar",
        Lake({"SFFF", "FHFH", "FFFH", "HFFG"}), {0, 0}, {3, 3},
        {Block({{2, 1}})});
  } else if (name == "frozenlake8x8") {
    // The two cells whose blocking lengthens every shortest route (14 -> 16
    // moves) while the goal stays reachable.
    s = GridNavScenario(name,
                        "Gymnasium's 8x8 lake lifted into 3D; two pillars cut "
                        "every shortest route",
                        Lake({"SFFFFFFF", "FFFFFFFF", "FFFHFFFF", "FFFFFHFF",
                              "FFFHFFFF", "FHHFFFHF", "FHFFHFHF", "FFFHFFFG"}),
                        {0, 0}, {7, 7}, {Block({{4, 4}, {6, 7}})});
  } else if (name == "blocking-maze") {
    s = MazeScenario(name,
                     "Sutton and Barto's blocking maze (example 8.2): the gap "
                     "in the wall moves from the right end to the left",
                     learning::SuttonBartoMazes()[0]);
  } else if (name == "shortcut-maze") {
    s = MazeScenario(name,
                     "Sutton and Barto's shortcut maze (example 8.3): a "
                     "shorter gap opens at the right end of the wall",
                     learning::SuttonBartoMazes()[1]);
  } else if (name == "warehouse") {
    s = GridNavScenario(
        name,
        "a 22 x 13 m warehouse of shelf rows with three cross aisles; a "
        "pallet blocks the central one on the route",
        {"......................", "......................",
         ".######.##..##.######.", ".######.##..##.######.",
         "......................", ".######.##..##.######.",
         ".######.##..##.######.", "......................",
         ".######.##..##.######.", ".######.##..##.######.",
         "......................", "......................",
         "......................"},
        {12, 10}, {0, 11}, {Block({{5, 10}, {5, 11}})});
  } else if (name == "geb079") {
    s = Geb079(data_dir);
  } else {
    std::string known;
    for (const std::string& n : BuiltinScenarioNames()) known += " " + n;
    VOLOHM_THROW_UNLESS(false, "unknown built-in scenario '"
                                   << name << "'; expected one of:" << known);
  }
  s.Validate();
  return s;
}

std::string DescribeBuiltinScenarios(const std::string& data_dir) {
  std::ostringstream out;
  for (const std::string& name : BuiltinScenarioNames()) {
    try {
      const NavScenario s = BuiltinScenario(name, data_dir);
      out << "builtin:" << name << "  " << s.rows << "x" << s.cols << "  "
          << s.description << "\n";
    } catch (const core::InputError& e) {
      out << "builtin:" << name << "  unavailable: " << e.what() << "\n";
    }
  }
  for (const std::string& name : FlightScenarioNames()) {
    try {
      const FlightScenario s =
          ResolveFlightScenario("builtin:" + name, data_dir);
      out << "builtin:" << name << "  " << s.frame.layers << "x" << s.frame.rows
          << "x" << s.frame.cols << "  (flight) " << s.description << "\n";
    } catch (const core::InputError& e) {
      out << "builtin:" << name << "  unavailable: " << e.what() << "\n";
    }
  }
  return out.str();
}

}  // namespace volohm::navigation
