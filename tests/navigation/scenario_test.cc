#include "navigation/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mapping/movingai.h"
#include "navigation/builtin_scenarios.h"
#include "planning/grid_astar.h"

namespace volohm::navigation {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kData = VOLOHM_SHARED_DATA;

core::Grid<uint8_t> BlockedOf(const NavScenario& s) {
  core::Grid<uint8_t> blocked(s.rows, s.cols, 0);
  for (int r = 0; r < s.rows; ++r) {
    for (int c = 0; c < s.cols; ++c) blocked.at({r, c}) = s.Blocked({r, c});
  }
  return blocked;
}

void Apply(const NavEvent& event, core::Grid<uint8_t>& blocked) {
  for (const core::Cell& cell : event.cells) {
    blocked.at(cell) = event.kind == NavEvent::Kind::kBlock ? 1 : 0;
  }
}

TEST(BuiltinScenarios, AllLoadAndValidate) {
  for (const std::string& name : BuiltinScenarioNames()) {
    const NavScenario s = BuiltinScenario(name, kData);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.description.empty()) << name;
    EXPECT_FALSE(s.events.empty()) << name;
  }
  EXPECT_THAT([] { BuiltinScenario("mall", kData); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "unknown built-in scenario 'mall'; expected one of: "
                  "frozenlake4x4")));
}

// Every grid built-in's event keeps the goal reachable and matters: a
// blocked cell lies on a shortest route before it; the optimum grows where
// every shortest route is cut, and shrinks where the shortcut opens.
TEST(BuiltinScenarios, GridEventsMatterAndKeepTheGoalReachable) {
  const auto length = [](const core::Grid<uint8_t>& g, core::Cell a,
                         core::Cell b) {
    const auto r = planning::GridAStar(g, a, b, planning::Connectivity::kFour);
    return r.found ? r.length : -1.0;
  };
  for (const char* name : {"frozenlake4x4", "frozenlake8x8", "blocking-maze",
                           "shortcut-maze", "warehouse"}) {
    const NavScenario s = BuiltinScenario(name, kData);
    core::Grid<uint8_t> blocked = BlockedOf(s);
    const double before = length(blocked, s.start, s.goal);
    bool on_a_shortest_route = false;
    for (const NavEvent& event : s.events) {
      if (event.kind != NavEvent::Kind::kBlock) continue;
      for (const core::Cell& cell : event.cells) {
        on_a_shortest_route |=
            length(blocked, s.start, cell) + length(blocked, cell, s.goal) ==
            before;
      }
    }
    for (const NavEvent& event : s.events) Apply(event, blocked);
    const double after = length(blocked, s.start, s.goal);
    ASSERT_GT(before, 0) << name;
    ASSERT_GT(after, 0) << name;
    if (name == std::string("shortcut-maze")) {
      EXPECT_LT(after, before);
    } else {
      EXPECT_TRUE(on_a_shortest_route) << name;
      if (name != std::string("frozenlake4x4")) {
        EXPECT_GT(after, before) << name;
      }
    }
  }
}

TEST(BuiltinScenarios, MatchTheirSources) {
  const NavScenario lake = BuiltinScenario("frozenlake4x4", kData);
  EXPECT_EQ(lake.events[0].cells, (std::vector<core::Cell>{{2, 1}}));  // 9
  EXPECT_TRUE(lake.Blocked({1, 1}));                                   // hole 5
  const NavScenario maze = BuiltinScenario("blocking-maze", kData);
  EXPECT_EQ(maze.rows, 6);
  EXPECT_EQ(maze.cols, 9);
  const NavScenario warehouse = BuiltinScenario("warehouse", kData);
  EXPECT_GE(warehouse.cols, 20);
  EXPECT_GE(warehouse.rows, 12);
  const NavScenario geb = BuiltinScenario("geb079", kData);
  EXPECT_THAT(geb.octree, HasSubstr("octomap/geb079.bt"));
}

const char* kScenario = R"(name: corridor
description: a corridor with a door
world:
  grid: |
    ......
    .####.
    ......
  cell_size: 1.0
robot:
  radius: 0.3
sensor:
  beams: 90
start: [0, 0]
goal: [2, 5]
events:
  - block: [0, 3]
  - unblock: [[1, 2], [1, 3]]
episodes: 50
)";

TEST(ParseScenario, ReadsEveryPart) {
  const NavScenario s = ParseScenario(kScenario, "corridor.yaml");
  EXPECT_EQ(s.name, "corridor");
  EXPECT_EQ(s.rows, 3);
  EXPECT_EQ(s.cols, 6);
  EXPECT_TRUE(s.Blocked({1, 1}));
  EXPECT_DOUBLE_EQ(s.robot_radius, 0.3);
  EXPECT_EQ(s.lidar.beams, 90);
  EXPECT_EQ(s.goal, (core::Cell{2, 5}));
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.events[0].kind, NavEvent::Kind::kBlock);
  EXPECT_EQ(s.events[1].cells.size(), 2u);
  EXPECT_EQ(s.events[1].line, 17);
  EXPECT_EQ(s.episodes, 50);
}

std::string Replace(std::string text, const std::string& from,
                    const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

struct BadScenario {
  const char* from;
  const char* to;
  const char* message;
};

class ParseScenarioRejects : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ParseScenarioRejects, NamingTheFileTheLineAndTheExpectation) {
  const std::string text = Replace(kScenario, GetParam().from, GetParam().to);
  EXPECT_THAT([&] { ParseScenario(text, "bad.yaml"); },
              ThrowsMessage<core::InputError>(HasSubstr(GetParam().message)));
}

INSTANTIATE_TEST_SUITE_P(
    BadFiles, ParseScenarioRejects,
    ::testing::Values(
        BadScenario{"goal: [2, 5]\n", "", "bad.yaml:1: missing key 'goal'"},
        BadScenario{"  radius: 0.3", "  radius: wide",
                    "bad.yaml:10: key 'robot.radius' has the value 'wide'; "
                    "expected a number"},
        BadScenario{"start: [0, 0]", "start: [1, 1]",
                    "start [1, 1] (line 13) is inside an obstacle"},
        BadScenario{"  - block: [0, 3]", "  - block: [0, 9]",
                    "the block event (line 16) at [0, 9] is outside the 3 x 6 "
                    "grid"},
        BadScenario{"  beams: 90", "  beems: 90",
                    "bad.yaml:12: unknown key 'sensor.beems'"},
        BadScenario{"goal: [2, 5]", "goal: 7",
                    "bad.yaml:14: key 'goal' has the value '7'; expected "
                    "[row, col]"},
        BadScenario{"    .####.", "    .#x##.",
                    "world.grid row 1 has 'x'; expected '.' (free) or '#'"},
        // Issue 21's reproducers: each crashed, hung or ran blind.
        BadScenario{"  radius: 0.3", "  radius: 0.3\n  z_max: 100000",
                    "robot.z_max reaches 100000 m; an octree of 0.1 m voxels "
                    "holds (-3276.8, 3276.8) m"},
        BadScenario{"  radius: 0.3", "  radius: 1e-9",
                    "robot.radius = 1e-09 m; expected at least 0.001 m"},
        BadScenario{"  beams: 90", "  beams: 90\n  mount_height: .nan",
                    "bad.yaml:13: key 'sensor.mount_height' has the value "
                    "'.nan'; expected a number: finite, in decimal"},
        BadScenario{"  beams: 90", "  beams: 2000000000",
                    "lidar.beams = 2000000000 is invalid; expected [1, "
                    "100000]"},
        BadScenario{"  beams: 90", "  beams: 010",
                    "bad.yaml:12: key 'sensor.beams' has the value '010'"},
        BadScenario{"episodes: 50", "episodes: 50\nepisodes: 60",
                    "bad.yaml:19: key 'episodes' appears again (first at "
                    "line 18)"}));

// A Moving AI map is a grid world: its blocked cells, one abstract cell of
// world.cell_size each, row 0 its first line.
TEST(ParseScenario, TakesAMovingAiMapAsTheGrid) {
  const std::string map = kData + "/movingai/mapf/random-32-32-20.map";
  const std::string world = "world:\n  map: " + map + "\n  cell_size: 2\n";
  const std::string task = "start: [0, 0]\ngoal: [2, 3]\n";
  const NavScenario s = ParseScenario(world + task, "/any/m.yaml");
  EXPECT_EQ(s.rows, 32);
  EXPECT_EQ(s.cols, 32);
  EXPECT_EQ(s.cell_size, 2);
  EXPECT_EQ(BlockedOf(s), mapping::LoadMovingAiMap(map).Blocked());
  EXPECT_TRUE(s.Blocked({0, 10}));  // the first line's first '@'
  EXPECT_FALSE(s.MapServerWorld());
  EXPECT_THAT([&] { ParseScenario(world + "  rows: 3\n" + task, "m.yaml"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("is a Moving AI map, whose cells are the grid; "
                            "expected no world.rows or world.cols")));
}

// A map_server map is scanned geometry under a grid frame that defaults to
// the map's extent: examples/maps/geb079_map.yaml holds 487 x 187 pixels of
// 0.08 m from (-8, -7.52).
TEST(ParseScenario, TakesAMapServerMapAsScannedGeometry) {
  const std::string file = std::string(VOLOHM_EXAMPLES) + "/s.yaml";
  const std::string world =
      "world:\n  map: maps/geb079_map.yaml\n  cell_size: 0.5\n";
  const std::string task =
      "robot:\n  radius: 0.2\nstart: [5, 25]\ngoal: [5, 57]\n";
  const NavScenario s = ParseScenario(world + task, file);
  EXPECT_TRUE(s.MapServerWorld());
  EXPECT_TRUE(s.grid.empty());
  EXPECT_EQ(s.map, std::string(VOLOHM_EXAMPLES) + "/maps/geb079_map.yaml");
  EXPECT_EQ(s.origin, Eigen::Vector2d(-8, -7.52));
  EXPECT_EQ(s.cols, 77);  // 487 x 0.08 = 38.96 m
  EXPECT_EQ(s.rows, 29);  // 187 x 0.08 = 14.96 m
  // A frame set by hand is kept.
  const NavScenario framed = ParseScenario(
      world + "  origin: [-8, -2.5]\n  rows: 10\n  cols: 76\n" + task, file);
  EXPECT_EQ(framed.origin, Eigen::Vector2d(-8, -2.5));
  EXPECT_EQ(framed.rows, 10);
  EXPECT_EQ(framed.cols, 76);
  // Beyond the image there is no geometry: a frame past it is refused.
  EXPECT_THAT(
      [&] {
        ParseScenario(world + "  origin: [-9, -2.5]\n  rows: 10\n" + task,
                      file);
      },
      ThrowsMessage<core::InputError>(HasSubstr(
          "reaches beyond the map " + std::string(VOLOHM_EXAMPLES) +
          "/maps/geb079_map.yaml, which covers [-8, 30.96] x [-7.52, 7.44] "
          "m")));
  // Its walls cannot go.
  EXPECT_THAT(
      [&] {
        ParseScenario(world + task + "events:\n  - unblock: [3, 3]\n", file);
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("an unblock event (line 9) in a world of scanned geometry "
                    "(world.octree or a map_server world.map), which cannot "
                    "be removed")));
}

TEST(ParseScenario, TakesExactlyOneWorld) {
  const std::string task = "start: [0, 0]\ngoal: [0, 2]\n";
  EXPECT_THAT(
      [&] {
        ParseScenario("world:\n  grid: '...'\n  octree: a.bt\n" + task,
                      "two.yaml");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("two.yaml: the world gives world.grid and world.octree; "
                    "expected exactly one of world.grid, world.octree and "
                    "world.map")));
  EXPECT_THAT(
      [&] { ParseScenario("world:\n  map: a.png\n" + task, "png.yaml"); },
      ThrowsMessage<core::InputError>(
          HasSubstr("world.map a.png is neither a Moving AI '.map' nor a ROS "
                    "map_server '.yaml'")));
}

TEST(ResolveScenario, TakesBuiltinsByNameAndFilesByPath) {
  EXPECT_EQ(ResolveScenario("builtin:warehouse", kData).name, "warehouse");
  EXPECT_THAT(
      [] { ResolveScenario("/nonexistent/s.yaml", kData); },
      ThrowsMessage<core::InputError>(HasSubstr("/nonexistent/s.yaml")));
}

}  // namespace
}  // namespace volohm::navigation
