// A navigation scenario: the world as it is, the robot and its sensor, the
// task, and the Om events that change the world. The built-ins are compiled
// in; scenario files (YAML) describe the same things.
//
// Frames: the world is in metres, z up. The abstract cells the learner picks
// subgoals over form a grid of `cell_size` metres from `origin`; a grid world
// is written as rows of text, row 0 first (cell (0, c) covers y in [y0, y0 +
// s)), with '#' an obstacle of `obstacle_height` metres and '.' free.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/grid.h"
#include "mapping/height_band.h"
#include "mapping/range_sensor.h"

namespace volohm::navigation {

struct NavEvent {
  enum class Kind { kBlock, kUnblock, kMoveGoal };
  Kind kind = Kind::kBlock;
  // kBlock/kUnblock: the cells that gain or lose an obstacle filling their
  // footprint; kMoveGoal: one cell, the new goal.
  std::vector<core::Cell> cells;
  int line = 0;  // where a scenario file defines it; 0 for built-ins
};

const char* NavEventKindName(NavEvent::Kind kind);  // "block", ...

// When the events happen: once the learners have mastered the task (their
// greedy route is a shortest path `mastery_streak` evaluations in a row), but
// not before `min_episodes` and not after `max_episodes` pre-event episodes.
// The planner meets them on its way, once it has covered `route_fraction` of
// its route.
struct NavEventTiming {
  int min_episodes = 20;
  int max_episodes = 400;
  int mastery_streak = 3;
  double route_fraction = 0.3;
  void Validate() const;
};

struct NavScenario {
  std::string name;
  std::string spec;  // as ResolveScenario was given it: builtin:NAME or a path
  std::string description;  // one line, for `volohm navigate --list`

  // The world: a grid (rows of text), or an octree file or a map_server map
  // plus the grid frame over it (then `grid` is empty).
  std::vector<std::string> grid;
  std::string octree;  // a .bt/.ot file of static geometry; empty for grids
  // A Moving AI `.map` or ROS map_server `.yaml` the world was read from. A
  // Moving AI map's cells are the `grid`, one abstract cell each; a
  // map_server map's pixels are the static geometry (mapping::
  // MapServerWorldOctree), and the grid frame defaults to the map's extent.
  std::string map;
  Eigen::Vector2d origin =
      Eigen::Vector2d::Zero();  // world x, y of cell (0, 0)
  int rows = 0;  // the abstract grid; set from `grid` for grid worlds
  int cols = 0;
  double cell_size = 1.0;        // metres
  double obstacle_height = 1.0;  // metres, grid obstacles and event boxes
  double voxel_size = 0.1;       // the belief's resolution, metres

  // The robot, its sensor and its belief's height band.
  double robot_radius = 0.25;
  double z_min = mapping::kDefaultBandZMin;
  double z_max = mapping::kDefaultBandZMax;
  double speed = 0.5;  // metres per simulated second
  mapping::LidarOptions lidar;
  // Metres driven between scans (and one on arrival). OctoMap's clamping
  // needs about three hits to turn a voxel seen free many times occupied, so
  // the spacing bounds how close an unseen obstacle comes before it shows.
  double scan_spacing = 0.5;

  core::Cell start;
  core::Cell goal;
  std::vector<NavEvent> events;
  // Where a scenario file sets the start and goal; 0 for built-ins.
  int start_line = 0;
  int goal_line = 0;
  NavEventTiming timing;

  // Post-event budget: episodes for the learners (and the same number of
  // route attempts for the planner).
  int episodes = 300;
  int max_steps = 100;           // subgoals per episode
  bool eight_connected = false;  // subgoal actions: 4 or 8 neighbours
  // false: the events may cut the goal off, and a run is still wanted
  // (RequireFeasible otherwise refuses such a scenario).
  bool expect_recovery = true;

  // Whether `map` names a map_server map (the static geometry), not a grid.
  bool MapServerWorld() const;
  // Whether cell `cell` of the grid is an obstacle before any event.
  bool Blocked(core::Cell cell) const;
  // Throws InputError naming the scenario (and the file's line where known)
  // when a cell lies outside the grid, the start or goal is blocked, or a
  // number is out of range.
  void Validate() const;
};

// A grid world of 1 m cells ('#' obstacles) with the built-ins' sensor and
// belief: 0.2 m voxels, 90 beams to 8 m with 2 cm noise, one scan per 1 m
// subgoal.
NavScenario GridNavScenario(std::string name, std::string description,
                            std::vector<std::string> grid, core::Cell start,
                            core::Cell goal, std::vector<NavEvent> events);

// Parses a scenario file; errors name the file, the line and what was
// expected. A relative `octree` or `map` path is taken from the file's
// directory.
NavScenario ParseScenario(const std::string& text, const std::string& source);
NavScenario LoadScenarioFile(const std::string& path);

// "builtin:NAME" or a file path.
NavScenario ResolveScenario(const std::string& spec,
                            const std::string& data_dir);

}  // namespace volohm::navigation
