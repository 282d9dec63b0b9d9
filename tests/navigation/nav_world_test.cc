#include "navigation/nav_world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "mapping/map_server.h"
#include "navigation/builtin_scenarios.h"
#include "planning/grid_astar.h"

namespace volohm::navigation {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;

bool HasCell(const mapping::OmEvent& event, core::Cell cell) {
  return std::any_of(
      event.cells.begin(), event.cells.end(),
      [&](const mapping::CellChange& c) { return c.cell == cell; });
}

// A map_server world's ground truth: its occupied pixels and the unknown ones
// (space no one has seen) are walls; the free ones are not. Pixels of
// 0.25 m, cells of 1 m: a 2 x 2 patch in the middle of cell (1, 2) is
// occupied, one in cell (2, 4) unknown.
TEST(NavWorld, AMapServerMapsUnknownPixelsAreWalls) {
  const std::filesystem::path dir =
      std::filesystem::path(testing::TempDir()) / "nav_world_map_server";
  std::filesystem::create_directories(dir);
  mapping::MapServerMap map;
  map.resolution = 0.25;
  map.origin = {2, 3};
  map.cells = core::Grid<mapping::CellState>(12, 20, mapping::CellState::kFree);
  for (const int dr : {1, 2}) {
    for (const int dc : {1, 2}) {
      map.cells.at({4 + dr, 8 + dc}) = mapping::CellState::kBlocked;
      map.cells.at({8 + dr, 16 + dc}) = mapping::CellState::kUnknown;
    }
  }
  mapping::WriteMapServerMap(map, (dir / "room.yaml").string());
  const NavScenario s = ParseScenario(
      "world:\n  map: room.yaml\nrobot:\n  radius: 0.1\n"
      "start: [0, 0]\ngoal: [0, 4]\n",
      (dir / "s.yaml").string());
  EXPECT_EQ(s.rows, 3);
  EXPECT_EQ(s.cols, 5);
  NavWorld world(s, 1);
  core::Grid<uint8_t> expected(3, 5, 0);
  expected.at({1, 2}) = expected.at({2, 4}) = 1;
  EXPECT_EQ(world.TrueBlockedCells(), expected);
  EXPECT_TRUE(world.truth().Collides(world.Centre({2, 4}), 0.1, 0.05, 0.9));
  EXPECT_TRUE(world.truth().Collides(world.Centre({1, 2}), 0.1, 0.05, 0.9));
  EXPECT_FALSE(world.truth().Collides(world.Centre({2, 3}), 0.1, 0.05, 0.9));
}

TEST(NavWorld, ScansBuildTheBeliefAndItsAbstraction) {
  NavWorld world(BuiltinScenario("warehouse", kData), 1);
  EXPECT_EQ(world.belief().num_leaf_nodes(), 0u);
  EXPECT_FALSE(world.Scan());  // learning the map is not a change
  EXPECT_GT(world.belief().num_occupied_leaves(), 0u);
  // The shelf by the cross aisle ahead is seen and blocks its cell.
  EXPECT_EQ(world.abstraction().cells().at({9, 9}),
            mapping::CellState::kBlocked);
  EXPECT_EQ(world.abstraction().cells().at({9, 10}), mapping::CellState::kFree);
  EXPECT_EQ(world.abstraction().cells().at({11, 10}),
            mapping::CellState::kFree);
  EXPECT_EQ(world.scans(), 1);
}

// Row 10 is an aisle; cell (9, 5) is a shelf, whose face is at y = 10.
TEST(NavWorld, MotionsTheBeliefRulesOutAreNotAttempted) {
  NavWorld world(BuiltinScenario("warehouse", kData), 1);
  const Eigen::Vector2d aisle = world.Centre({10, 5});
  world.Teleport(aisle);
  world.Scan();
  const MoveResult into_shelf = world.MoveTo(world.Centre({9, 5}));
  EXPECT_EQ(into_shelf.outcome, MoveResult::Outcome::kInfeasible);
  EXPECT_EQ(world.position(), aisle);
  EXPECT_EQ(world.time(), 0);
  const MoveResult along = world.MoveTo(world.Centre({10, 6}));
  EXPECT_EQ(along.outcome, MoveResult::Outcome::kArrived);
  EXPECT_NEAR(along.distance, 1.0, 1e-9);
  EXPECT_NEAR(world.time(), 1.0 / world.scenario().speed, 1e-9);
}

TEST(NavWorld, UnseenObstaclesStopTheRobotAndCount) {
  NavWorld world(BuiltinScenario("warehouse", kData), 1);
  world.Teleport(world.Centre({10, 5}));
  // No scan yet: the belief is empty, so the motion into the shelf is tried.
  const MoveResult r = world.MoveTo(world.Centre({9, 5}));
  EXPECT_EQ(r.outcome, MoveResult::Outcome::kCollision);
  EXPECT_EQ(world.collisions(), 1);
  // It stopped short of the shelf's face (5 cm inside the cell), by about the
  // robot radius.
  const double face = 10.0 - 0.05;
  EXPECT_GE(world.position().y(), face + world.scenario().robot_radius);
  EXPECT_LT(world.position().y(),
            face + world.scenario().robot_radius + world.motion_resolution());
  EXPECT_LT(r.distance, 0.5);
}

TEST(NavWorld, APalletOnTheRouteIsDetectedFromScansWithItsCells) {
  NavWorld world(BuiltinScenario("warehouse", kData), 2);
  world.Teleport(world.Centre({7, 10}));
  for (int i = 0; i < 6; ++i) EXPECT_FALSE(world.Scan());
  world.ApplyEvents();
  std::optional<mapping::OmEvent> event;
  for (int i = 0; i < 4 && !event; ++i) event = world.Scan();
  ASSERT_TRUE(event) << "the pallet was never detected";
  EXPECT_TRUE(HasCell(*event, {5, 10}) || HasCell(*event, {5, 11}));
  EXPECT_GE(event->latency(), 0);
  EXPECT_EQ(world.TrueBlockedCells().at({5, 10}), 1);
}

// A fork has everything: it scans the same noisy ranges into the same
// belief, and the change applied to it leaves the original's world alone.
TEST(NavWorld, AForkGoesOnAsTheOriginalWouldAndIndependently) {
  NavWorld world(BuiltinScenario("warehouse", kData), 4);
  world.Scan();
  world.MoveTo(world.Centre({11, 10}));
  const std::unique_ptr<NavWorld> fork = world.Fork();
  EXPECT_EQ(fork->position(), world.position());
  EXPECT_EQ(fork->time(), world.time());
  EXPECT_EQ(fork->scans(), world.scans());
  for (const core::Cell cell : {core::Cell{10, 10}, core::Cell{8, 10}}) {
    const MoveResult a = world.MoveTo(world.Centre(cell));
    const MoveResult b = fork->MoveTo(fork->Centre(cell));
    EXPECT_EQ(a.outcome, b.outcome);
    EXPECT_EQ(world.position(), fork->position());
  }
  EXPECT_EQ(world.belief().num_leaf_nodes(), fork->belief().num_leaf_nodes());
  EXPECT_EQ(world.abstraction().cells(), fork->abstraction().cells());
  // The fork's checkers read the fork's belief and truth.
  fork->ApplyEvents();
  EXPECT_TRUE(fork->events_applied());
  EXPECT_FALSE(world.events_applied());
  EXPECT_FALSE(fork->truth_checker().IsValid(fork->Centre({5, 10})));
  EXPECT_TRUE(world.truth_checker().IsValid(world.Centre({5, 10})));
  fork->Teleport(fork->Centre({7, 10}));
  for (int i = 0; i < 4; ++i) fork->Scan();
  EXPECT_EQ(fork->abstraction().cells().at({5, 10}),
            mapping::CellState::kBlocked);
  EXPECT_NE(world.abstraction().cells().at({5, 10}),
            mapping::CellState::kBlocked);
}

// The scanned floor's corridor, as a robot with a perfect map would see it
// in 0.5 m cells: the start reaches the goal before the box and after it,
// around it.
TEST(NavWorld, Geb079sCorridorConnectsStartAndGoalAroundTheBox) {
  NavWorld world(BuiltinScenario("geb079", kData), 1);
  const NavScenario& s = world.scenario();
  const auto length = [&] {
    const auto r = planning::GridAStar(world.TrueBlockedCells(), s.start,
                                       s.goal, planning::Connectivity::kFour);
    return r.found ? r.length : -1.0;
  };
  const double before = length();
  EXPECT_GE(before, s.goal.col - s.start.col);
  world.ApplyEvents();
  const double after = length();
  EXPECT_GT(after, before);  // the box stands on every shortest route
  EXPECT_LE(after, before + 4);
}

TEST(NavWorld, UnblockEventsClearTheirCellsInTheGroundTruth) {
  NavWorld world(BuiltinScenario("blocking-maze", kData), 1);
  const auto collides = [&](core::Cell cell) {
    return world.truth().Collides(world.Centre(cell), 0.25, 0.05, 0.9);
  };
  EXPECT_TRUE(collides({3, 0}));
  EXPECT_TRUE(collides({3, 1}));
  EXPECT_FALSE(collides({3, 8}));
  world.ApplyEvents();
  EXPECT_FALSE(collides({3, 0}));
  EXPECT_TRUE(collides({3, 1}));  // the rest of the wall stays
  EXPECT_TRUE(collides({3, 8}));
  EXPECT_EQ(world.TrueBlockedCells().at({3, 0}), 0);
  EXPECT_EQ(world.TrueBlockedCells().at({3, 8}), 1);
}

}  // namespace
}  // namespace volohm::navigation
