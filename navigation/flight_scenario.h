// A flight scenario (issue 20): a drone in a cluttered volume, its 3D lidar,
// the cubes its learner picks subgoals over, the task, and the Om events that
// change the volume in mid-air. The 3D counterpart of NavScenario
// (navigation/scenario.h); the built-ins are drone-forest, drone-warehouse
// and geb079-3d, and files with a `volume` describe others.
//
// Frames: metres, z up, the floor at z = 0. The cubes are `frame`'s (layer:
// z, row: y, col: x); the drone hovers at their centres.
#pragma once

#include <string>
#include <vector>

#include "core/grid3.h"
#include "mapping/cell_frame_3d.h"
#include "mapping/forest.h"
#include "mapping/ground_truth_world.h"
#include "mapping/range_sensor.h"
#include "navigation/scenario.h"

namespace volohm::navigation {

struct FlightEvent {
  enum class Kind { kBlock, kUnblock, kMoveGoal };
  Kind kind = Kind::kBlock;
  mapping::Box box;   // kBlock: the obstacle that appears
  int obstacle = -1;  // kUnblock: the index in `boxes` of the one removed
  core::Cell3 goal;   // kMoveGoal: the new goal cube
};
// The scenario file's words: "block", "unblock", "move_goal".
const char* FlightEventKindName(FlightEvent::Kind kind);

// The most cubes a flight scenario may hold: a learner's values for 26
// moves are 208 bytes a cube, two tables per rule.
inline constexpr long long kMaxFlightCubes = 1 << 20;

// The depth camera's defaults on a drone: at its centre, as the lidar.
inline mapping::DepthCameraOptions DroneCamera() {
  mapping::DepthCameraOptions camera;
  camera.mount_height = 0.0;
  return camera;
}

struct FlightScenario {
  std::string name;
  std::string spec;         // builtin:NAME, or the file's path
  std::string description;  // one line, for `volohm navigate --list`

  // The cubes; their frame's box is also the volume the planner samples.
  mapping::CellFrame3d frame;
  double voxel_size = 0.2;  // the belief's resolution, metres

  // The world: vertical trunks (a forest, when `forest_trunks` is set),
  // vertical cylinders at any height (poles, pipes, lamps), boxes, and
  // static geometry from an octree file, over the floor. Trunks and
  // cylinders are drawn into the truth's octree (0.1 m, or the file's).
  bool forest_trunks = false;
  mapping::ForestOptions forest;
  uint64_t forest_seed = 1;
  std::vector<mapping::Cylinder> cylinders;
  std::vector<mapping::Box> boxes;
  std::string octree;  // a .bt/.ot file; empty for none

  // The drone: a sphere flying straight between waypoints, and its sensor,
  // mounted at its centre plus the sensor's mount height: a 3D lidar, or a
  // depth camera looking along the drone's heading (the direction of its
  // last flight that moved across the floor; at first, towards the goal).
  double drone_radius = 0.25;
  double speed = 1.0;  // metres per simulated second
  enum class Sensor { kLidar, kDepthCamera };
  Sensor sensor = Sensor::kLidar;
  mapping::Lidar3dOptions lidar;
  mapping::DepthCameraOptions camera = DroneCamera();
  double scan_spacing = 1.0;  // metres flown between scans (one on arrival)

  core::Cell3 start;
  core::Cell3 goal;
  std::vector<FlightEvent> events;
  NavEventTiming timing;

  int episodes = 300;    // post-event budget (learner episodes)
  int max_steps = 100;   // subgoals per episode
  bool diagonal = true;  // subgoal actions: 26 neighbours, or the 6 faces
  // Whether a route of cubes to the goal remains after the events
  // (RequireFlyable refuses a scenario whose events cut the goal off unless
  // this is false).
  bool expect_recovery = true;

  // Throws InputError naming the scenario when a cube lies outside the frame
  // or a number is out of range (FlightWorld checks that the start and goal
  // are free).
  void Validate() const;
};

// One event as a person reads it: "block (x, y, z) to (x, y, z)", "unblock
// box 0, (x, y, z) to (x, y, z)" or "move_goal [layer, row, col]".
std::string FlightEventText(const FlightScenario& scenario,
                            const FlightEvent& event);

// The most voxels trunks and cylinders may fill in the truth's octree, and
// how many they fill at most at `resolution` (each as the square columns of
// voxels around it: a thin cylinder still fills a column).
inline constexpr double kMaxDrawnVoxels = 2e7;
double DrawnVoxels(const FlightScenario& scenario, double resolution);

// How far the volume may reach from the origin along an axis, metres: an
// octree holding it needs fewer than 32000 voxels of that (its 16-bit keys).
double VolumeReach(const mapping::CellFrame3d& frame);

// Whether `spec` names a flight scenario: a built-in (builtin:drone-forest,
// ...) or a scenario file with a `volume` (docs/scenarios.md).
bool IsFlightScenario(const std::string& spec);
bool IsFlightScenarioFile(const std::string& path);
std::vector<std::string> FlightScenarioNames();  // "drone-forest", ...
// builtin:NAME, or a file; `data_dir` is where ../shared/data lies
// (geb079-3d reads octomap/geb079.bt from it).
FlightScenario ResolveFlightScenario(const std::string& spec,
                                     const std::string& data_dir);

// Parses a flight scenario file (navigation/flight_scenario_file.cc); errors
// name the file, the line and the key, and what was expected. A relative
// `volume.octree` is taken from the file's directory.
FlightScenario ParseFlightScenario(const std::string& text,
                                   const std::string& source);

// YAML that ParseFlightScenario reads back to `scenario`, every key written
// (navigation/flight_scenario_writer.cc; the octree's path absolute).
std::string FormatFlightScenario(const FlightScenario& scenario);

}  // namespace volohm::navigation
