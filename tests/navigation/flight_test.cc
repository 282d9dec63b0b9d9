// Flight (issue 20) through the navigation layer: the scenario's checks, the
// world's flights and scans, the learner's view of it, the truth's optima,
// and a whole run of the planner, the learner and the hybrid in a small hall
// whose wall grows in mid-air.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "learning/agent_factory.h"
#include "navigation/flight_cube_route.h"
#include "navigation/flight_optima.h"
#include "navigation/flight_preview.h"
#include "navigation/flight_world.h"
#include "navigation/run_flight.h"
#include "navigation/subgoal_flight_env.h"

namespace volohm::navigation {
namespace {

using ::testing::HasSubstr;

// A 6 x 3 x 3 m hall of 1 m cubes; the drone flies along x at 1.5 m. The
// change raises a wall across it at x in [2.05, 2.95], 2 m high: the route
// climbs over it, in as many subgoals (diagonals) but more metres.
FlightScenario Hall() {
  FlightScenario s;
  s.name = "hall";
  s.spec = "test:hall";
  s.frame.layers = 3;
  s.frame.rows = 3;
  s.frame.cols = 6;
  s.lidar.rings = 6;
  s.lidar.beams = 36;
  s.lidar.vertical_fov = 1.6;
  s.lidar.max_range = 6.0;
  s.lidar.mount_height = 0.0;
  s.lidar.range_noise_sd = 0.01;
  s.start = {1, 1, 0};
  s.goal = {1, 1, 5};
  s.timing.min_episodes = 5;
  s.timing.max_episodes = 200;
  s.episodes = 150;
  FlightEvent wall;
  wall.box = {{2.05, 0.0, 0.0}, {2.95, 3.0, 2.0}};
  s.events = {wall};
  return s;
}

TEST(FlightScenario, RefusesCubesOutsideTheFrameByName) {
  FlightScenario s = Hall();
  s.goal = {3, 1, 5};
  try {
    s.Validate();
    FAIL() << "accepted a goal above the frame";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scenario 'hall'"));
    EXPECT_THAT(e.what(), HasSubstr("goal [3, 1, 5] is outside the cubes"));
  }
}

TEST(FlightScenario, RefusesAStartInsideAnObstacle) {
  FlightScenario s = Hall();
  s.boxes = {{{0.0, 1.0, 1.0}, {1.0, 2.0, 2.0}}};
  try {
    FlightWorld world(s, 1);
    FAIL() << "accepted a start inside a box";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the start cube [1, 1, 0] is not free"));
  }
}

TEST(FlightScenario, BuiltinsResolveAndOthersAreNamed) {
  for (const std::string& name : FlightScenarioNames()) {
    EXPECT_TRUE(IsFlightScenario("builtin:" + name));
    const FlightScenario s =
        ResolveFlightScenario("builtin:" + name, VOLOHM_SHARED_DATA);
    FlightWorld world(s, 1);  // start and goal free
    EXPECT_EQ(s.name, name);
  }
  EXPECT_FALSE(IsFlightScenario("builtin:warehouse"));
  EXPECT_THROW(ResolveFlightScenario("builtin:drone-nowhere", ""),
               core::InputError);
}

// Every field but the spec, one by one.
void ExpectSameFlightScenario(const FlightScenario& a,
                              const FlightScenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.frame.origin, b.frame.origin);
  EXPECT_EQ(a.frame.layers, b.frame.layers);
  EXPECT_EQ(a.frame.rows, b.frame.rows);
  EXPECT_EQ(a.frame.cols, b.frame.cols);
  EXPECT_EQ(a.frame.cell_size, b.frame.cell_size);
  EXPECT_EQ(a.voxel_size, b.voxel_size);
  EXPECT_EQ(a.forest_trunks, b.forest_trunks);
  if (a.forest_trunks) {
    EXPECT_EQ(a.forest_seed, b.forest_seed);
    EXPECT_EQ(a.forest.min, b.forest.min);
    EXPECT_EQ(a.forest.max, b.forest.max);
    EXPECT_EQ(a.forest.height, b.forest.height);
    EXPECT_EQ(a.forest.density, b.forest.density);
    EXPECT_EQ(a.forest.min_radius, b.forest.min_radius);
    EXPECT_EQ(a.forest.max_radius, b.forest.max_radius);
    ASSERT_EQ(a.forest.clearings.size(), b.forest.clearings.size());
    for (size_t i = 0; i < a.forest.clearings.size(); ++i) {
      EXPECT_EQ(a.forest.clearings[i].centre, b.forest.clearings[i].centre);
      EXPECT_EQ(a.forest.clearings[i].radius, b.forest.clearings[i].radius);
    }
  }
  ASSERT_EQ(a.cylinders.size(), b.cylinders.size());
  for (size_t i = 0; i < a.cylinders.size(); ++i) {
    EXPECT_EQ(a.cylinders[i].centre, b.cylinders[i].centre);
    EXPECT_EQ(a.cylinders[i].radius, b.cylinders[i].radius);
    EXPECT_EQ(a.cylinders[i].z_min, b.cylinders[i].z_min);
    EXPECT_EQ(a.cylinders[i].z_max, b.cylinders[i].z_max);
  }
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(a.boxes[i].min, b.boxes[i].min);
    EXPECT_EQ(a.boxes[i].max, b.boxes[i].max);
  }
  EXPECT_EQ(a.octree, b.octree);
  EXPECT_EQ(a.drone_radius, b.drone_radius);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.sensor, b.sensor);
  if (a.sensor == FlightScenario::Sensor::kLidar) {
    EXPECT_EQ(a.lidar.rings, b.lidar.rings);
    EXPECT_EQ(a.lidar.beams, b.lidar.beams);
    EXPECT_EQ(a.lidar.vertical_fov, b.lidar.vertical_fov);
    EXPECT_EQ(a.lidar.max_range, b.lidar.max_range);
    EXPECT_EQ(a.lidar.mount_height, b.lidar.mount_height);
    EXPECT_EQ(a.lidar.range_noise_sd, b.lidar.range_noise_sd);
    EXPECT_EQ(a.lidar.dropout, b.lidar.dropout);
  } else {
    EXPECT_EQ(a.camera.rows, b.camera.rows);
    EXPECT_EQ(a.camera.cols, b.camera.cols);
    EXPECT_EQ(a.camera.vertical_fov, b.camera.vertical_fov);
    EXPECT_EQ(a.camera.horizontal_fov, b.camera.horizontal_fov);
    EXPECT_EQ(a.camera.pitch, b.camera.pitch);
    EXPECT_EQ(a.camera.max_range, b.camera.max_range);
    EXPECT_EQ(a.camera.mount_height, b.camera.mount_height);
    EXPECT_EQ(a.camera.range_noise_sd, b.camera.range_noise_sd);
    EXPECT_EQ(a.camera.dropout, b.camera.dropout);
  }
  EXPECT_EQ(a.scan_spacing, b.scan_spacing);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].box.min, b.events[i].box.min);
    EXPECT_EQ(a.events[i].box.max, b.events[i].box.max);
    EXPECT_EQ(a.events[i].obstacle, b.events[i].obstacle);
    EXPECT_EQ(a.events[i].goal, b.events[i].goal);
  }
  EXPECT_EQ(a.timing.min_episodes, b.timing.min_episodes);
  EXPECT_EQ(a.timing.max_episodes, b.timing.max_episodes);
  EXPECT_EQ(a.timing.mastery_streak, b.timing.mastery_streak);
  EXPECT_EQ(a.timing.route_fraction, b.timing.route_fraction);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.diagonal, b.diagonal);
  EXPECT_EQ(a.expect_recovery, b.expect_recovery);
}

// Every key is written, so a printed scenario that reads back prints the
// same; the built-ins and the hall (boxes, a forest, an octree, events of
// every kind between them) read back from anywhere.
TEST(FormatFlightScenario, ReadsBackToTheSameScenario) {
  std::vector<FlightScenario> scenarios;
  for (const std::string& name : FlightScenarioNames()) {
    scenarios.push_back(
        ResolveFlightScenario("builtin:" + name, VOLOHM_SHARED_DATA));
  }
  FlightScenario hall = ResolveFlightScenario(
      std::string(VOLOHM_TEST_DATA) + "/flight_hall.yaml", "");
  hall.name = "a \"quoted\" hall";
  hall.boxes = {{{0.1, 0.1, 0.0}, {0.3, 0.3, 0.5}}};
  FlightEvent gone, goal;
  gone.kind = FlightEvent::Kind::kUnblock;
  gone.obstacle = 0;
  goal.kind = FlightEvent::Kind::kMoveGoal;
  goal.goal = {2, 1, 5};
  hall.events.push_back(gone);
  hall.events.push_back(goal);
  scenarios.push_back(hall);
  hall.sensor = FlightScenario::Sensor::kDepthCamera;
  hall.camera.pitch = 0.25;
  hall.camera.rows = 7;
  hall.cylinders = {{{2.0, 1.5}, 0.1, 1.6, 2.9}};
  hall.scan_spacing = 0.7;
  hall.expect_recovery = false;
  scenarios.push_back(hall);
  for (const FlightScenario& s : scenarios) {
    SCOPED_TRACE(s.name);
    const std::string text = FormatFlightScenario(s);
    const FlightScenario read =
        ParseFlightScenario(text, "/elsewhere/printed.yaml");
    EXPECT_EQ(FormatFlightScenario(read), text);
    ExpectSameFlightScenario(read, s);
  }
}

TEST(FlightScenario, Geb0793dNamesTheOctreeItCannotRead) {
  try {
    ResolveFlightScenario("builtin:geb079-3d", "/nowhere");
    FAIL() << "accepted a missing octree";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the octree /nowhere/octomap/geb079.bt "
                                    "is not a readable file"));
  }
}

// The scanned corridor is open along the drone's line at head height, and
// the box closes it there: two more face moves (under, over or around).
TEST(FlightEdges, Geb0793dBoxClosesTheCorridorAtHeadHeightOnly) {
  const FlightScenario s =
      ResolveFlightScenario("builtin:geb079-3d", VOLOHM_SHARED_DATA);
  FlightWorld world(s, 1);
  const FlightEdges before(world, s.voxel_size);
  world.ApplyEvents();
  const FlightEdges after(world, s.voxel_size);
  EXPECT_EQ(before.FewestSubgoals(s.start, s.goal), 20);
  EXPECT_EQ(after.FewestSubgoals(s.start, s.goal), 22);
  EXPECT_EQ(before.blocked().at({1, 1, 13}), 0);
  EXPECT_EQ(after.blocked().at({1, 1, 13}), 1);
  for (const core::Cell3 beside :
       {core::Cell3{0, 1, 13}, core::Cell3{2, 1, 13}, core::Cell3{1, 0, 13},
        core::Cell3{1, 2, 13}}) {
    EXPECT_EQ(after.blocked().at(beside), before.blocked().at(beside));
  }
}

TEST(FlightWorld, FliesScansAndCountsACollisionWithAnUnseenWall) {
  FlightScenario s = Hall();
  FlightWorld world(s, 3);
  EXPECT_FALSE(world.Scan().has_value());  // a static hall: no event
  EXPECT_GT(world.belief().CountVoxels({0, 0, 0}, {6, 3, 3}).free, 0);
  world.ApplyEvents();
  // The belief has not seen the wall yet: the flight is allowed, and the
  // truth stops it short of the wall's face.
  const FlightMoveResult move = world.MoveTo(world.Centre({1, 1, 5}));
  EXPECT_EQ(move.outcome, FlightMoveResult::Outcome::kCollision);
  EXPECT_EQ(world.collisions(), 1);
  EXPECT_LT(world.position().x(), 2.05 - s.drone_radius + 1e-9);
  EXPECT_GT(world.position().x(), 1.5);
  EXPECT_NEAR(world.odometer(), world.position().x() - 0.5, 1e-9);
}

// A depth camera looks along the drone's heading: towards the goal at
// first and after every Teleport (an episode's start), else the way the
// drone last flew across the floor.
TEST(FlightWorld, ADepthCameraSeesAlongTheHeading) {
  FlightScenario s = Hall();
  s.events.clear();
  s.sensor = FlightScenario::Sensor::kDepthCamera;
  s.start = {1, 1, 2};
  s.goal = {1, 1, 0};  // along -x
  FlightWorld world(s, 1);
  const auto seen = [&](double x0, double x1) {
    return world.belief().CountVoxels({x0, 0.2, 0.2}, {x1, 2.8, 2.8}).free;
  };
  world.Scan();
  EXPECT_GT(seen(0.2, 1.5), 0);           // ahead, towards the goal
  EXPECT_EQ(seen(3.5, 5.5), 0);           // behind
  world.MoveTo(world.Centre({1, 1, 3}));  // along +x
  EXPECT_GT(seen(4.0, 5.5), 0);
  const long before = seen(0.0, 6.0);
  world.Teleport(world.Centre({1, 1, 4}));  // facing the goal again
  world.Scan();
  EXPECT_GT(seen(0.0, 6.0), before);
  EXPECT_GT(seen(1.5, 2.0), 0);
}

TEST(FlightScenarioFile, ADepthCameraTakesItsOwnKeys) {
  const std::string head =
      "volume:\n  cubes: [3, 3, 3]\nstart: [0, 0, 0]\ngoal: [0, 0, 2]\n";
  const FlightScenario camera = ParseFlightScenario(
      head + "sensor:\n  kind: depth_camera\n  cols: 64\n  rows: 48\n",
      "f.yaml");  // at the drone's centre unless it says otherwise
  EXPECT_EQ(camera.sensor, FlightScenario::Sensor::kDepthCamera);
  EXPECT_EQ(camera.camera.cols, 64);
  EXPECT_EQ(camera.camera.mount_height, 0.0);
  EXPECT_EQ(ParseFlightScenario(head, "f.yaml").sensor,
            FlightScenario::Sensor::kLidar);
  const auto message = [&](const std::string& sensor) {
    try {
      ParseFlightScenario(head + sensor, "f.yaml");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(message("sensor:\n  kind: depth_camera\n  rings: 8\n"),
              HasSubstr("f.yaml:7: unknown key 'sensor.rings'"));
  EXPECT_THAT(message("sensor:\n  kind: sonar\n"),
              HasSubstr("f.yaml:6: key 'sensor.kind' has the value 'sonar'; "
                        "expected lidar or depth_camera"));
}

TEST(FlightEdges, AThinPoleBetweenTwoFreeCubesCutsTheFlightBetweenThem) {
  FlightScenario s = Hall();
  s.events.clear();
  s.boxes = {{{1.9, 1.4, 0.0}, {2.1, 1.6, 3.0}}};  // between cols 1 and 2
  const FlightWorld world(s, 1);
  const FlightEdges edges(world);
  const core::Cell3 a{1, 1, 1}, b{1, 1, 2};
  EXPECT_EQ(edges.blocked().at(a), 0);
  EXPECT_EQ(edges.blocked().at(b), 0);
  const std::vector<core::Move3>& moves = core::Moves3(true);
  for (int m = 0; m < static_cast<int>(moves.size()); ++m) {
    if (moves[m].From(a) == b) {
      EXPECT_FALSE(edges.Clear(edges.blocked().Index(a), m));
    }
    if (moves[m].From(b) == a) {
      EXPECT_FALSE(edges.Clear(edges.blocked().Index(b), m));
    }
  }
  // Around the pole by a diagonal: still 5 subgoals along the hall.
  EXPECT_EQ(edges.FewestSubgoals(s.start, s.goal), 5);
}

// A cylinder of a file, hanging in mid-air between two cubes of the upper
// layer, cuts the flight between them there and not below it.
TEST(FlightEdges, ACylinderAtAHeightCutsOnlyTheFlightsAtThatHeight) {
  const std::string text =
      "volume:\n  cubes: [3, 3, 6]\n  cylinders:\n    - {centre: [2, 1.5], "
      "radius: 0.1, z: [1.6, 2.9]}\nstart: [2, 1, 0]\ngoal: [2, 1, 5]\n"
      "events: []\n";
  const FlightScenario s = ParseFlightScenario(text, "pole.yaml");
  ASSERT_EQ(s.cylinders.size(), 1u);
  EXPECT_EQ(s.cylinders[0].z_min, 1.6);
  const FlightWorld world(s, 1);
  const FlightEdges edges(world);
  const auto clear = [&](core::Cell3 a, core::Cell3 b) {
    const std::vector<core::Move3>& moves = core::Moves3(true);
    for (int m = 0; m < static_cast<int>(moves.size()); ++m) {
      if (moves[m].From(a) == b) {
        return edges.Clear(edges.blocked().Index(a), m);
      }
    }
    return false;
  };
  EXPECT_FALSE(clear({2, 1, 1}, {2, 1, 2}));  // at 2.5 m: through the pole
  EXPECT_TRUE(clear({0, 1, 1}, {0, 1, 2}));   // at 0.5 m: under it
  const std::string printed = FormatFlightScenario(s);
  EXPECT_THAT(printed, HasSubstr("- {centre: [2, 1.5], radius: 0.1, z: [1.6, "
                                 "2.9]}"));
  EXPECT_EQ(FormatFlightScenario(ParseFlightScenario(printed, "p.yaml")),
            printed);
  // Outside the volume, or upside down: refused by index.
  for (const char* bad : {"{centre: [5.95, 1], radius: 0.1, z: [0, 1]}",
                          "{centre: [2, 1], radius: 0.1, z: [1, 0.5]}",
                          "{centre: [2, 1], radius: 0, z: [0, 1]}"}) {
    try {
      ParseFlightScenario("volume:\n  cubes: [3, 3, 6]\n  cylinders: [" +
                              std::string(bad) +
                              "]\nstart: [0, 0, 0]\ngoal: [0, 0, 1]\n",
                          "bad.yaml");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const core::InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("volume.cylinders[0]: expected a radius "
                                      "> 0 and 0 <= z_min < z_max"));
    }
  }
}

// A cylinder fills at least a column of voxels however thin it is: many
// thin ones are refused before any is drawn.
TEST(FlightScenarioFile, ThinCylindersCountAsTheColumnsTheyFill) {
  std::string text =
      "volume:\n  cubes: [100, 100, 100]\n  cube_size: 3\n  voxel_size: "
      "0.5\n  cylinders:\n";
  for (int i = 0; i < 2000; ++i) {
    text += "    - {centre: [" + std::to_string(1 + i % 250) + ", " +
            std::to_string(1 + i / 250) + "], radius: 1e-6, z: [0, 290]}\n";
  }
  text += "start: [0, 0, 0]\ngoal: [0, 0, 1]\n";
  try {
    ParseFlightScenario(text, "thin.yaml");
    FAIL() << "accepted 2000 columns of 2900 voxels";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the trunks and cylinders would fill"));
  }
}

TEST(RequireFlyable, RefusesAGoalNoRouteOfCubesReaches) {
  FlightScenario s = Hall();
  RequireFlyable(s);
  // A wall across the hall, floor to ceiling: no route before any event.
  s.boxes = {{{2.05, 0.0, 0.0}, {2.95, 3.0, 3.5}}};
  try {
    RequireFlyable(s);
    FAIL() << "accepted a goal behind a wall";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scenario 'hall': no route of cubes leads "
                                    "from the start [1, 1, 0] to the goal "
                                    "[1, 1, 5]"));
  }
}

// An event that walls the hall off, floor to ceiling, leaves no controller a
// way to recover: refused, naming the event, unless the scenario expects it.
TEST(RequireFlyable, RefusesEventsThatCutTheGoalOff) {
  FlightScenario s = Hall();
  s.events.resize(1);
  s.events[0].kind = FlightEvent::Kind::kBlock;
  s.events[0].box = {{2.05, 0.0, 0.0}, {2.95, 3.0, 3.5}};
  try {
    RequireFlyable(s);
    FAIL() << "accepted events that wall the goal off";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("scenario 'hall': after its events (block (2.050, "
                          "0.000, 0.000) to (2.950, 3.000, 3.500)) no route of "
                          "cubes leads from the start [1, 1, 0] to the goal "
                          "[1, 1, 5] on the truth, so no controller can "
                          "recover; expected one, or expect_recovery: false"));
  }
  // The dry run gives the same reason.
  EXPECT_THAT(PreviewFlight(s, 0, 1, 1).refusal,
              HasSubstr("after its events (block (2.050, 0.000, 0.000)"));
  s.expect_recovery = false;
  RequireFlyable(s);
  EXPECT_EQ(PreviewFlight(s, 0, 1, 1).refusal, "");
  // A wall 0.15 m under the drone's sphere in the top layer leaves it a way
  // over, if not one with a voxel to spare (the learners' optimum): flown,
  // and the dry run agrees.
  s = Hall();
  s.events[0].box.max.z() = 2.1;
  RequireFlyable(s);
  const FlightPreview gap = PreviewFlight(s, 0, 1, 1);
  EXPECT_EQ(gap.subgoals_after, -1);
  EXPECT_EQ(gap.refusal, "");
}

TEST(FlightEdges, TheWallKeepsTheSubgoalsAndLengthensTheFlight) {
  FlightWorld world(Hall(), 1);
  const FlightEdges before(world);
  const double straight =
      FineOptimum(world).LengthFrom(world.Centre({1, 1, 0}));
  world.ApplyEvents();
  const FlightEdges after(world);
  EXPECT_EQ(before.FewestSubgoals({1, 1, 0}, {1, 1, 5}), 5);
  EXPECT_EQ(after.FewestSubgoals({1, 1, 0}, {1, 1, 5}), 5);
  EXPECT_EQ(after.blocked().at({1, 1, 2}), 1);
  EXPECT_EQ(after.blocked().at({2, 1, 2}), 0);
  // From the fine cube holding the start to the goal's: 5 m by 0.2 m cubes.
  EXPECT_NEAR(straight, 5.0, 1e-9);
  const double over = FineOptimum(world).LengthFrom(world.Centre({1, 1, 0}));
  EXPECT_GT(over, 5.5);
  EXPECT_LT(over, 7.5);
}

TEST(SubgoalFlightEnv, RefusesTheFrameEdgeAndReachesTheGoal) {
  FlightScenario s = Hall();
  FlightWorld world(s, 2);
  SubgoalFlightEnv env(world);
  core::Rng rng(1);
  EXPECT_EQ(env.NumStates(), 54);
  EXPECT_EQ(env.NumActions(), 26);
  env.Reset(rng);
  const std::vector<core::Move3>& moves = core::Moves3(true);
  const auto action = [&](int dl, int dr, int dc) {
    for (int a = 0; a < static_cast<int>(moves.size()); ++a) {
      if (moves[a].dl == dl && moves[a].dr == dr && moves[a].dc == dc) {
        return a;
      }
    }
    return -1;
  };
  learning::StepResult step = env.Step(action(0, 0, -1), rng);  // x < 0
  EXPECT_EQ(env.last_outcome(), SubgoalOutcome::kOffGrid);
  EXPECT_EQ(step.state, env.StateOf(s.start));
  for (int i = 0; i < 5; ++i) step = env.Step(action(0, 0, 1), rng);
  EXPECT_EQ(env.last_outcome(), SubgoalOutcome::kGoal);
  EXPECT_TRUE(step.terminated);
  EXPECT_EQ(step.reward, 1.0);
  EXPECT_NEAR(world.odometer(), 5.0, 1e-9);
}

// A pole between two free cubes: once the drone has seen it, the flight
// between them is refused (the drone stays, the episode goes on), not a
// hazard.
TEST(SubgoalFlightEnv, RefusesAFlightTheBeliefForbids) {
  FlightScenario s = Hall();
  s.events.clear();
  s.boxes = {{{0.85, 1.35, 0.0}, {1.15, 1.65, 3.0}}};  // between cols 0 and 1
  FlightWorld world(s, 2);
  SubgoalFlightEnv env(world);
  core::Rng rng(1);
  env.Reset(rng);  // the scan sees the pole
  EXPECT_NE(world.abstraction().cells().at({1, 1, 1}),
            mapping::CellState::kBlocked);
  const std::vector<core::Move3>& moves = core::Moves3(true);
  int east = -1;
  for (int a = 0; a < static_cast<int>(moves.size()); ++a) {
    if (moves[a].dl == 0 && moves[a].dr == 0 && moves[a].dc == 1) east = a;
  }
  const learning::StepResult step = env.Step(east, rng);
  EXPECT_EQ(env.last_outcome(), SubgoalOutcome::kKnownBlocked);
  EXPECT_FALSE(step.terminated);
  EXPECT_EQ(step.state, env.StateOf(s.start));
  EXPECT_EQ(world.odometer(), 0.0);
  EXPECT_EQ(world.collisions(), 0);
}

// The hall as a scenario file (tests/data/flight_hall.yaml): every key read,
// and a file with a `volume` is a flight scenario.
TEST(FlightScenarioFile, ReadsEveryKeyOfTheHall) {
  const std::string path = std::string(VOLOHM_TEST_DATA) + "/flight_hall.yaml";
  ASSERT_TRUE(IsFlightScenario(path));
  const FlightScenario s = ResolveFlightScenario(path, "");
  EXPECT_EQ(s.name, "hall");
  EXPECT_EQ(s.spec, path);
  EXPECT_EQ(s.frame.origin, Eigen::Vector3d(0, 0, 0.2));
  EXPECT_EQ(s.frame.layers, 3);
  EXPECT_EQ(s.frame.rows, 3);
  EXPECT_EQ(s.frame.cols, 6);
  EXPECT_EQ(s.lidar.rings, 6);
  EXPECT_EQ(s.lidar.beams, 36);
  EXPECT_EQ(s.lidar.vertical_fov, 1.6);
  EXPECT_EQ(s.start, (core::Cell3{1, 1, 0}));
  EXPECT_EQ(s.goal, (core::Cell3{1, 1, 5}));
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, FlightEvent::Kind::kBlock);
  EXPECT_EQ(s.events[0].box.max, Eigen::Vector3d(2.95, 3.0, 2.0));
  EXPECT_EQ(s.timing.max_episodes, 200);
  EXPECT_TRUE(s.diagonal);
  EXPECT_FALSE(
      IsFlightScenario(std::string(VOLOHM_SHARED_DATA) + "/octomap/geb079.bt"));
  EXPECT_FALSE(IsFlightScenario("builtin:warehouse"));
}

TEST(FlightScenarioFile, ErrorsNameTheLineTheKeyAndWhatWasExpected) {
  const auto message = [](const std::string& text) {
    try {
      ParseFlightScenario(text, "f.yaml");
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string head = "volume:\n  cubes: [3, 3, 3]\n";
  EXPECT_THAT(message("volume:\n  cubes: [3, 3]\nstart: [0, 0, 0]\ngoal: "
                      "[0, 0, 1]\n"),
              HasSubstr("f.yaml:2: key 'volume.cubes' has the value '[3, 3]'; "
                        "expected [layers, rows, cols]"));
  EXPECT_THAT(message(head + "start: [0, 0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("f.yaml:3: key 'start' has the value '[0, 0]'; "
                        "expected [layer, row, col]"));
  EXPECT_THAT(
      message(head + "start: [0, 0, 0]\ngoal: [0, 0, 1]\nevents:\n  - "
                     "block: [[1, 1, 1], [0, 2, 2]]\n"),
      HasSubstr("f.yaml:6: key 'events[].block': each of the first corner's"));
  EXPECT_THAT(message(head + "start: [0, 0, 0]\ngoal: [0, 0, 1]\nevents:\n  - "
                             "unblock: 0\n"),
              HasSubstr("an unblock event removes obstacle 0; expected an "
                        "index into the 0 boxes"));
  EXPECT_THAT(message(head + "start: [0, 0, 0]\ngoal: [0, 0, 9]\n"),
              HasSubstr("f.yaml: scenario 'f': goal [0, 0, 9] is outside the "
                        "cubes"));
  EXPECT_THAT(message(head + "  colour: red\nstart: [0, 0, 0]\ngoal: [0, 0, "
                             "1]\n"),
              HasSubstr("unknown key 'volume.colour'"));
  // Hostile sizes are refused before anything is allocated.
  EXPECT_THAT(message("volume:\n  cubes: [1000, 1000, 1000]\nstart: [0, 0, "
                      "0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("the volume holds 1000000000 cubes; expected at most "
                        "1048576"));
  EXPECT_THAT(message(head + "  voxel_size: 0.01\nstart: [0, 0, 0]\ngoal: "
                             "[0, 0, 1]\n"),
              HasSubstr("volume.voxel_size = 0.010000 m; expected at least "
                        "0.010000 m and from 1/20 of volume.cube_size"));
  EXPECT_THAT(message("volume:\n  origin: [10000, 0, 0]\n  cubes: [3, 3, 3]\n"
                      "start: [0, 0, 0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("voxels from the origin; expected fewer than 32000"));
  EXPECT_THAT(message(head + "  forest: {min: [0, 0], max: [1e9, 1e9]}\nstart: "
                             "[0, 0, 0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("the forest's floor must lie within the volume's"));
  const std::string wide =
      "volume:\n  cubes: [3, 100, 100]\n  cube_size: 30\n  voxel_size: 2\n";
  EXPECT_THAT(message(wide + "  forest: {min: [0, 0], max: [3000, 3000]}\n"
                             "start: [0, 0, 0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("the forest would hold 1800000 trunks; expected at "
                        "most 100000"));
  EXPECT_THAT(message(wide + "  forest: {min: [0, 0], max: [100, 100], height: "
                             "3000}\nstart: [0, 0, 0]\ngoal: [0, 0, 1]\n"),
              HasSubstr("the trunks and cylinders would fill"));
  EXPECT_THAT(
      message("volume:\n  origin: [0, 0, 0]\n  cubes: [3, 100, 100]\n"
              "  cube_size: 40\n  voxel_size: 2\n  forest: {}\n"
              "start: [0, 0, 0]\ngoal: [0, 0, 1]\n"),
      HasSubstr("a volume with trunks or cylinders must lie within 3200 m"));
}

FlightOptions HallOptions() {
  FlightOptions options;
  options.scenario = Hall();
  options.settings.seed = 4;
  return options;
}

TEST(RunFlight, ThePlannerTheLearnerAndTheHybridRecoverOverTheWall) {
  const FlightResult r = RunFlight(HallOptions());
  ASSERT_EQ(r.controllers.size(), 3u);
  EXPECT_EQ(r.subgoals_before, 5);
  EXPECT_EQ(r.subgoals_after, 5);
  for (const FlightControllerResult& c : r.controllers) {
    SCOPED_TRACE(c.controller.name);
    EXPECT_TRUE(c.mastered);
    EXPECT_TRUE(c.recovered);
    EXPECT_GE(c.detections, 1);
    EXPECT_GE(c.detection_latency, 0);
    EXPECT_GE(c.path_length, c.optimal_length * 0.9);
    // The route flies over the wall.
    double top = 0;
    for (const Eigen::Vector3d& p : c.route_after) top = std::max(top, p.z());
    EXPECT_GT(top, 2.0 + 0.25 - 1e-9);
  }
}

// With a depth camera instead of the lidar (it sees less at a time: the
// wall only once the drone faces it), every controller still recovers.
TEST(RunFlight, EveryControllerRecoversWithADepthCamera) {
  FlightOptions options = HallOptions();
  options.scenario.sensor = FlightScenario::Sensor::kDepthCamera;
  options.scenario.camera.horizontal_fov = 1.6;
  options.scenario.camera.vertical_fov = 1.6;
  const FlightResult r = RunFlight(options, {}, 2);
  for (const FlightControllerResult& c : r.controllers) {
    SCOPED_TRACE(c.controller.name);
    EXPECT_TRUE(c.recovered);
    EXPECT_GE(c.detections, 1);
  }
}

TEST(RunFlight, ResultsDoNotDependOnTheThreads) {
  const FlightResult a = RunFlight(HallOptions(), {}, 1);
  const FlightResult b = RunFlight(HallOptions(), {}, 2);
  ASSERT_EQ(a.controllers.size(), b.controllers.size());
  for (size_t i = 0; i < a.controllers.size(); ++i) {
    const FlightControllerResult &x = a.controllers[i], &y = b.controllers[i];
    EXPECT_EQ(x.recovery_episodes, y.recovery_episodes);
    EXPECT_EQ(x.recovery_time, y.recovery_time);
    EXPECT_EQ(x.decisions, y.decisions);
    EXPECT_EQ(x.trajectory.size(), y.trajectory.size());
    EXPECT_EQ(x.path_length, y.path_length) << x.controller.name;
  }
}

TEST(RunFlight, RefusesDStarLiteByName) {
  FlightOptions options = HallOptions();
  options.settings.controllers = ParseNavControllers("dstar");
  try {
    RunFlight(options);
    FAIL() << "ran D* Lite in flight";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("controller 'dstar' on flight scenario "
                                    "'hall': D* Lite repairs its plan on the "
                                    "ground's cells"));
  }
}

// planner:astar in flight: A* over the belief's cubes, replanned when the
// wall shows up, climbs over it and recovers, as the OMPL planner does.
TEST(RunFlight, AStarOverTheCubesRecoversOverTheWall) {
  FlightOptions options = HallOptions();
  options.settings.controllers = ParseNavControllers("planner:astar");
  const FlightResult r = RunFlight(options);
  const FlightControllerResult& c = r.controllers.front();
  EXPECT_TRUE(c.recovered);
  EXPECT_GE(c.detections, 1);
  double top = 0;
  for (const Eigen::Vector3d& p : c.route_after) top = std::max(top, p.z());
  EXPECT_GT(top, 2.0 + 0.25 - 1e-9);
}

// The route keeps to cubes the belief does not know blocked and to flights
// it holds clear: a known pole between two cubes sends it around.
TEST(CubeRouteOnBelief, GoesAroundAPoleTheBeliefHasSeen) {
  FlightScenario s = Hall();
  s.events.clear();
  s.boxes = {{{1.9, 1.4, 0.0}, {2.1, 1.6, 3.0}}};  // between cols 1 and 2
  FlightWorld world(s, 1);
  const Eigen::Vector3d from = world.Centre({1, 1, 1});
  const std::vector<Eigen::Vector3d> unseen = CubeRouteOnBelief(world, from);
  ASSERT_EQ(unseen.size(), 5u);  // straight along the hall: nothing seen yet
  world.Teleport(from);
  world.Scan();
  const std::vector<Eigen::Vector3d> seen = CubeRouteOnBelief(world, from);
  ASSERT_GE(seen.size(), 5u);
  EXPECT_EQ(seen.front(), from);
  EXPECT_EQ(seen.back(), world.Centre(s.goal));
  for (size_t i = 1; i < seen.size(); ++i) {
    EXPECT_TRUE(world.FeasibleOnBelief(seen[i - 1], seen[i]));
  }
  EXPECT_NE(seen, unseen);  // not through the pole
}

}  // namespace
}  // namespace volohm::navigation
