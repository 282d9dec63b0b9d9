#include "navigation/scenario.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/check.h"
#include "core/text_file.h"
#include "core/yaml_section.h"
#include "mapping/map_files.h"
#include "mapping/map_server.h"
#include "mapping/movingai.h"
#include "mapping/world_model.h"
#include "navigation/builtin_scenarios.h"
#include "navigation/internal/scenario_yaml.h"
#include "planning/state_validity.h"

namespace volohm::navigation {
namespace {

core::Cell CellOf(const YAML::Node& node, const std::string& source,
                  const std::string& key) {
  VOLOHM_THROW_UNLESS(node.IsSequence() && node.size() == 2,
                      core::Where(source, node)
                          << ": key '" << key << "' has the value '"
                          << YAML::Dump(node) << "'; expected [row, col]");
  return {core::YamlNumber<int>(node[0], source, key + "[0]"),
          core::YamlNumber<int>(node[1], source, key + "[1]")};
}

std::vector<core::Cell> CellsOf(const YAML::Node& node,
                                const std::string& source,
                                const std::string& key) {
  // One cell, or a list of them.
  if (node.IsSequence() && node.size() > 0 && node[0].IsScalar()) {
    return {CellOf(node, source, key)};
  }
  VOLOHM_THROW_UNLESS(node.IsSequence() && node.size() > 0,
                      core::Where(source, node)
                          << ": key '" << key << "' has the value '"
                          << YAML::Dump(node)
                          << "'; expected [row, col] or a list of them");
  std::vector<core::Cell> cells;
  for (const YAML::Node& cell : node)
    cells.push_back(CellOf(cell, source, key));
  return cells;
}

std::vector<std::string> GridRows(const YAML::Node& node,
                                  const std::string& source) {
  std::vector<std::string> rows;
  if (node.IsScalar()) {
    std::istringstream in(node.as<std::string>());
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) rows.push_back(line);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& row : node) rows.push_back(row.as<std::string>());
  }
  VOLOHM_THROW_UNLESS(!rows.empty(), core::Where(source, node)
                                         << ": key 'world.grid' is empty; "
                                            "expected rows of '.' and '#'");
  for (size_t r = 0; r < rows.size(); ++r) {
    VOLOHM_THROW_UNLESS(rows[r].size() == rows[0].size(),
                        core::Where(source, node)
                            << ": world.grid row " << r << " has "
                            << rows[r].size() << " cells, row 0 has "
                            << rows[0].size() << "; expected equal rows");
    for (char c : rows[r]) {
      VOLOHM_THROW_UNLESS(c == '.' || c == '#',
                          core::Where(source, node)
                              << ": world.grid row " << r << " has '" << c
                              << "'; expected '.' (free) or '#' (obstacle)");
    }
  }
  return rows;
}

// The world of `s.map`: a Moving AI map's cells as the grid, or a map_server
// map's extent as the grid frame where rows, cols and origin are not given.
void ReadMapWorld(NavScenario& s, bool origin_given) {
  const mapping::MapFormat format = mapping::DetectMapFormat(s.map);
  if (format == mapping::MapFormat::kMovingAi) {
    VOLOHM_THROW_UNLESS(s.rows == 0 && s.cols == 0,
                        "world.map " << s.map
                                     << " is a Moving AI map, whose cells are "
                                        "the grid; expected no world.rows or "
                                        "world.cols");
    const core::Grid<uint8_t> blocked =
        mapping::LoadMovingAiMap(s.map).Blocked();
    s.grid.assign(blocked.rows(), std::string(blocked.cols(), '.'));
    for (int i = 0; i < blocked.size(); ++i) {
      const core::Cell cell = blocked.CellOf(i);
      if (blocked[i]) s.grid[cell.row][cell.col] = '#';
    }
    return;
  }
  VOLOHM_THROW_UNLESS(format == mapping::MapFormat::kMapServer,
                      "world.map " << s.map
                                   << " is neither a Moving AI '.map' nor a "
                                      "ROS map_server '.yaml'");
  const mapping::MapServerMap map = mapping::LoadMapServerMap(s.map);
  // Checked now, not when the first robot builds the world.
  mapping::GridWorldOptions pixels;
  pixels.cell_size = map.resolution;
  pixels.obstacle_height = s.obstacle_height;
  mapping::RequireGridFitsOctree(map.cells.rows(), map.cells.cols(), pixels,
                                 map.resolution, map.origin);
  VOLOHM_THROW_UNLESS(s.cell_size > 0 && std::isfinite(s.cell_size),
                      "world.cell_size = " << s.cell_size << "; expected > 0");
  if (!origin_given) s.origin = map.origin;
  const Eigen::Vector2d far =
      map.origin +
      Eigen::Vector2d(map.cells.cols(), map.cells.rows()) * map.resolution;
  const Eigen::Vector2d extent = far - s.origin;
  const auto cells = [&](double metres) {
    const double n = std::floor(metres / s.cell_size + 1e-9);
    return n < 1 ? 0 : n > 1e6 ? 1000000 : static_cast<int>(n);
  };
  if (s.cols == 0) s.cols = cells(extent.x());
  if (s.rows == 0) s.rows = cells(extent.y());
  // Beyond the image there is no geometry at all: the frame stays on it.
  const double tolerance = 1e-6 * std::max(1.0, far.cwiseAbs().maxCoeff());
  const Eigen::Vector2d frame_far =
      s.origin + Eigen::Vector2d(s.cols, s.rows) * s.cell_size;
  VOLOHM_THROW_UNLESS(
      (s.origin.array() >= map.origin.array() - tolerance).all() &&
          (frame_far.array() <= far.array() + tolerance).all(),
      "the grid (world.origin ["
          << s.origin.x() << ", " << s.origin.y() << "], " << s.rows << " x "
          << s.cols << " cells of " << s.cell_size
          << " m) reaches beyond the map " << s.map << ", which covers ["
          << map.origin.x() << ", " << far.x() << "] x [" << map.origin.y()
          << ", " << far.y() << "] m; expected a grid on the map");
}

}  // namespace

NavScenario GridNavScenario(std::string name, std::string description,
                            std::vector<std::string> grid, core::Cell start,
                            core::Cell goal, std::vector<NavEvent> events) {
  NavScenario s;
  s.name = std::move(name);
  s.description = std::move(description);
  s.grid = std::move(grid);
  s.rows = static_cast<int>(s.grid.size());
  s.cols = s.grid.empty() ? 0 : static_cast<int>(s.grid[0].size());
  s.start = start;
  s.goal = goal;
  s.events = std::move(events);
  // 1 m cells: 0.2 m voxels and 90 beams (4 degrees: 0.56 m apart at the 8 m
  // range, so every face of a cell within range takes a hit) keep a scan
  // near a quarter of a millisecond; one scan per 1 m subgoal, on arrival.
  s.voxel_size = 0.2;
  s.lidar.beams = 90;
  s.lidar.max_range = 8.0;
  s.scan_spacing = 1.0;
  s.lidar.mount_height = 0.3;
  // Noise-free hits on a face that lies on a voxel boundary all land on one
  // side of it, where the abstraction cannot tell them from an obstacle in
  // the neighbouring cell; a real lidar's 2 cm spreads them.
  s.lidar.range_noise_sd = 0.02;
  return s;
}

const char* NavEventKindName(NavEvent::Kind kind) {
  switch (kind) {
    case NavEvent::Kind::kBlock:
      return "block";
    case NavEvent::Kind::kUnblock:
      return "unblock";
    case NavEvent::Kind::kMoveGoal:
      return "move_goal";
  }
  return "?";
}

void NavEventTiming::Validate() const {
  VOLOHM_THROW_UNLESS(min_episodes >= 0 && max_episodes >= min_episodes,
                      "timing: min_episodes = "
                          << min_episodes << ", max_episodes = " << max_episodes
                          << "; expected 0 <= min <= max");
  VOLOHM_THROW_UNLESS(
      mastery_streak >= 1,
      "timing: mastery_streak = " << mastery_streak << "; expected >= 1");
  VOLOHM_THROW_UNLESS(
      route_fraction >= 0 && route_fraction < 1,
      "timing: route_fraction = " << route_fraction << "; expected in [0, 1)");
}

bool NavScenario::MapServerWorld() const {
  return !map.empty() &&
         mapping::DetectMapFormat(map) == mapping::MapFormat::kMapServer;
}

bool NavScenario::Blocked(core::Cell cell) const {
  if (grid.empty()) return false;
  return grid[cell.row][cell.col] == '#';
}

void NavScenario::Validate() const {
  const std::string where = "scenario '" + name + "'";
  VOLOHM_THROW_UNLESS(rows > 0 && cols > 0,
                      where << ": the grid is " << rows << " x " << cols
                            << " cells; expected at least 1 x 1");
  VOLOHM_THROW_UNLESS(
      grid.empty() || (static_cast<int>(grid.size()) == rows &&
                       static_cast<int>(grid[0].size()) == cols),
      where << ": the grid's text does not match rows x cols");
  VOLOHM_THROW_UNLESS(!grid.empty() || !octree.empty() || MapServerWorld(),
                      where << ": no world; expected world.grid, world.octree "
                               "or world.map");
  // Checked here, not when a robot first needs it minutes into a sweep.
  VOLOHM_THROW_UNLESS(
      octree.empty() || std::filesystem::is_regular_file(octree),
      where << ": the octree " << octree
            << " is not a readable file (built-ins read "
               "the shared data: see --data-dir and VOLOHM_DATA_DIR)");
  VOLOHM_THROW_UNLESS(
      !MapServerWorld() || std::filesystem::is_regular_file(map),
      where << ": the map " << map << " is not a readable file");
  const auto positive = [&](double value, const char* key) {
    VOLOHM_THROW_UNLESS(
        value > 0 && std::isfinite(value),
        where << ": " << key << " = " << value << "; expected > 0");
  };
  positive(cell_size, "world.cell_size");
  positive(obstacle_height, "world.obstacle_height");
  positive(voxel_size, "world.voxel_size");
  positive(robot_radius, "robot.radius");
  positive(speed, "robot.speed");
  positive(scan_spacing, "sensor.scan_spacing");
  mapping::CheckOctreeResolution(voxel_size, where + ": world.voxel_size");
  VOLOHM_THROW_UNLESS(robot_radius >= planning::kMinRobotRadius,
                      where << ": robot.radius = " << robot_radius
                            << " m; expected at least "
                            << planning::kMinRobotRadius << " m");
  // Every height and length the octree meets lies in its key range.
  const double half = mapping::OctreeHalfExtent(voxel_size);
  // The grid's far corner from the origin, and the origin itself.
  const double extent = std::max(
      origin.cwiseAbs().maxCoeff(),
      (origin + Eigen::Vector2d(cols, rows) * cell_size).cwiseAbs().maxCoeff());
  for (const auto& [value, key] :
       {std::pair{extent, "the grid (world.origin + cells x world.cell_size)"},
        {obstacle_height, "world.obstacle_height"},
        {std::abs(z_min), "robot.z_min"},
        {std::abs(z_max), "robot.z_max"},
        {std::abs(lidar.mount_height), "sensor.mount_height"},
        {lidar.max_range, "sensor.max_range"}}) {
    VOLOHM_THROW_UNLESS(value < half,
                        where << ": " << key << " reaches " << value
                              << " m; an octree of " << voxel_size
                              << " m voxels holds (-" << half << ", " << half
                              << ") m (2^16 voxels a side); expected less, "
                                 "or larger world.voxel_size");
  }
  VOLOHM_THROW_UNLESS(robot_radius < cell_size / 2,
                      where << ": robot.radius = " << robot_radius
                            << " does not fit a cell of " << cell_size
                            << " m; expected < half the cell");
  VOLOHM_THROW_UNLESS(z_max > z_min, where << ": robot band [" << z_min << ", "
                                           << z_max
                                           << "]; expected z_min < z_max");
  lidar.Validate();
  timing.Validate();
  VOLOHM_THROW_UNLESS(
      episodes >= 1, where << ": episodes = " << episodes << "; expected >= 1");
  VOLOHM_THROW_UNLESS(max_steps >= 1, where << ": max_steps = " << max_steps
                                            << "; expected >= 1");
  const auto inside = [&](core::Cell c) {
    return c.row >= 0 && c.row < rows && c.col >= 0 && c.col < cols;
  };
  const auto line = [](int n) {
    return n > 0 ? " (line " + std::to_string(n) + ")" : std::string();
  };
  VOLOHM_THROW_UNLESS(inside(start),
                      where << ": start " << core::CellText(start)
                            << line(start_line) << " is outside the " << rows
                            << " x " << cols << " grid");
  VOLOHM_THROW_UNLESS(inside(goal), where << ": goal " << core::CellText(goal)
                                          << line(goal_line)
                                          << " is outside the " << rows << " x "
                                          << cols << " grid");
  VOLOHM_THROW_UNLESS(!Blocked(start),
                      where << ": start " << core::CellText(start)
                            << line(start_line) << " is inside an obstacle");
  VOLOHM_THROW_UNLESS(!Blocked(goal), where << ": goal " << core::CellText(goal)
                                            << line(goal_line)
                                            << " is inside an obstacle");
  VOLOHM_THROW_UNLESS(!(start == goal),
                      where << ": start and goal are the same cell");
  for (const NavEvent& event : events) {
    const std::string at = line(event.line);
    // A grid's obstacles are boxes that can go; scanned geometry stays.
    VOLOHM_THROW_UNLESS(
        event.kind != NavEvent::Kind::kUnblock || !grid.empty(),
        where << ": an unblock event" << at
              << " in a world of scanned geometry (world.octree or a "
                 "map_server world.map), which cannot be removed; expected "
                 "unblock in grid worlds only");
    VOLOHM_THROW_UNLESS(!event.cells.empty(),
                        where << ": a " << NavEventKindName(event.kind)
                              << " event" << at << " has no cell");
    VOLOHM_THROW_UNLESS(
        event.kind != NavEvent::Kind::kMoveGoal || event.cells.size() == 1,
        where << ": a move_goal event" << at << " takes one cell");
    for (const core::Cell& cell : event.cells) {
      VOLOHM_THROW_UNLESS(inside(cell),
                          where << ": the " << NavEventKindName(event.kind)
                                << " event" << at << " at "
                                << core::CellText(cell) << " is outside the "
                                << rows << " x " << cols << " grid");
      VOLOHM_THROW_UNLESS(
          event.kind != NavEvent::Kind::kBlock || !(cell == start),
          where << ": the block event" << at << " covers the start");
    }
  }
}

NavScenario ParseScenario(const std::string& text, const std::string& source) {
  const YAML::Node root = core::ParseYaml(text, source);
  VOLOHM_THROW_UNLESS(!root.IsNull(), source << ": the scenario is empty");
  NavScenario s;
  s.name = std::filesystem::path(source).stem().string();
  s.lidar.beams = 360;
  bool origin_given = false;
  core::Section top(root, source, "");
  top.Require({"world", "start", "goal"})
      .Field("name", s.name)
      .Field("description", s.description)
      .Custom("world",
              [&](const YAML::Node& node) {
                core::Section world(node, source, "world");
                world
                    .Custom("grid",
                            [&](const YAML::Node& g) {
                              s.grid = GridRows(g, source);
                            })
                    .Field("octree", s.octree)
                    .Field("map", s.map)
                    .Custom("origin",
                            [&](const YAML::Node& o) {
                              origin_given = true;
                              VOLOHM_THROW_UNLESS(
                                  o.IsSequence() && o.size() == 2,
                                  core::Where(source, o)
                                      << ": key 'world.origin' expects [x, y]");
                              s.origin = {core::YamlNumber<double>(
                                              o[0], source, "world.origin[0]"),
                                          core::YamlNumber<double>(
                                              o[1], source, "world.origin[1]")};
                            })
                    .Field("rows", s.rows)
                    .Field("cols", s.cols)
                    .Field("cell_size", s.cell_size)
                    .Field("obstacle_height", s.obstacle_height)
                    .Field("voxel_size", s.voxel_size)
                    .Apply();
              })
      .Custom("robot",
              [&](const YAML::Node& node) {
                core::Section(node, source, "robot")
                    .Field("radius", s.robot_radius)
                    .Field("z_min", s.z_min)
                    .Field("z_max", s.z_max)
                    .Field("speed", s.speed)
                    .Apply();
              })
      .Custom("sensor",
              [&](const YAML::Node& node) {
                core::Section(node, source, "sensor")
                    .Field("beams", s.lidar.beams)
                    .Field("field_of_view", s.lidar.field_of_view)
                    .Field("max_range", s.lidar.max_range)
                    .Field("mount_height", s.lidar.mount_height)
                    .Field("range_noise_sd", s.lidar.range_noise_sd)
                    .Field("dropout", s.lidar.dropout)
                    .Field("scan_spacing", s.scan_spacing)
                    .Apply();
              })
      .Custom("start",
              [&](const YAML::Node& n) {
                s.start = CellOf(n, source, "start");
                s.start_line = n.Mark().line + 1;
              })
      .Custom("goal",
              [&](const YAML::Node& n) {
                s.goal = CellOf(n, source, "goal");
                s.goal_line = n.Mark().line + 1;
              })
      .Custom("events",
              [&](const YAML::Node& node) {
                VOLOHM_THROW_UNLESS(node.IsSequence(),
                                    core::Where(source, node)
                                        << ": key 'events' expects a list");
                for (const YAML::Node& item : node) {
                  NavEvent event;
                  event.line = item.Mark().line + 1;
                  int kinds = 0;
                  core::Section e(item, source, "events[]");
                  const auto kind = [&](NavEvent::Kind k, const char* key) {
                    e.Custom(key, [&, k, key](const YAML::Node& cells) {
                      event.kind = k;
                      event.cells = CellsOf(cells, source, key);
                      ++kinds;
                    });
                  };
                  kind(NavEvent::Kind::kBlock, "block");
                  kind(NavEvent::Kind::kUnblock, "unblock");
                  kind(NavEvent::Kind::kMoveGoal, "move_goal");
                  e.Apply();
                  VOLOHM_THROW_UNLESS(
                      kinds == 1,
                      core::Where(source, item)
                          << ": an event needs exactly one of block, unblock, "
                             "move_goal");
                  s.events.push_back(event);
                }
              })
      .Custom("timing",
              [&](const YAML::Node& node) {
                internal::ReadEventTiming(node, source, s.timing);
              })
      .Field("episodes", s.episodes)
      .Field("max_steps", s.max_steps)
      .Field("eight_connected", s.eight_connected)
      .Field("expect_recovery", s.expect_recovery);
  core::WithYamlErrors(source, [&] { top.Apply(); });
  std::string given;
  for (const auto& [set, key] : {std::pair{!s.grid.empty(), "world.grid"},
                                 {!s.octree.empty(), "world.octree"},
                                 {!s.map.empty(), "world.map"}}) {
    if (set) given += std::string(given.empty() ? "" : " and ") + key;
  }
  VOLOHM_THROW_UNLESS(
      given.find(" and ") == std::string::npos && !given.empty(),
      source << ": the world gives " << (given.empty() ? "none" : given)
             << "; expected exactly one of world.grid, "
                "world.octree and world.map");
  for (std::string* path : {&s.octree, &s.map}) {
    if (!path->empty() && std::filesystem::path(*path).is_relative()) {
      *path = (std::filesystem::path(source).parent_path() / *path)
                  .lexically_normal()
                  .string();
    }
  }
  try {
    if (!s.map.empty()) ReadMapWorld(s, origin_given);
    if (!s.grid.empty()) {
      s.rows = static_cast<int>(s.grid.size());
      s.cols = static_cast<int>(s.grid[0].size());
    }
    s.Validate();
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
  return s;
}

NavScenario LoadScenarioFile(const std::string& path) {
  return ParseScenario(core::ReadTextFile(path, "scenario"), path);
}

NavScenario ResolveScenario(const std::string& spec,
                            const std::string& data_dir) {
  const std::string prefix = "builtin:";
  NavScenario scenario =
      spec.rfind(prefix, 0) == 0
          ? BuiltinScenario(spec.substr(prefix.size()), data_dir)
          : LoadScenarioFile(spec);
  scenario.spec = spec;
  return scenario;
}

}  // namespace volohm::navigation
