// Flight scenario files (navigation/flight_scenario.h): YAML with a `volume`
// where a ground scenario has its `world` (docs/scenarios.md).
#include <filesystem>
#include <string>

#include "core/check.h"
#include "core/text_file.h"
#include "core/yaml_section.h"
#include "navigation/flight_scenario.h"
#include "navigation/internal/scenario_yaml.h"

namespace volohm::navigation {
namespace {

// [a, b, c] of numbers (T: int or double), named `what` in errors.
template <typename T>
std::array<T, 3> Triple(const YAML::Node& node, const std::string& source,
                        const std::string& key, const char* what) {
  VOLOHM_THROW_UNLESS(node.IsSequence() && node.size() == 3,
                      core::Where(source, node)
                          << ": key '" << key << "' has the value '"
                          << YAML::Dump(node) << "'; expected " << what);
  return {core::YamlNumber<T>(node[0], source, key + "[0]"),
          core::YamlNumber<T>(node[1], source, key + "[1]"),
          core::YamlNumber<T>(node[2], source, key + "[2]")};
}

core::Cell3 CubeOf(const YAML::Node& node, const std::string& source,
                   const std::string& key) {
  const auto c = Triple<int>(node, source, key, "[layer, row, col]");
  return {c[0], c[1], c[2]};
}

Eigen::Vector3d PointOf(const YAML::Node& node, const std::string& source,
                        const std::string& key) {
  const auto p = Triple<double>(node, source, key, "[x, y, z] in metres");
  return {p[0], p[1], p[2]};
}

Eigen::Vector2d FloorPointOf(const YAML::Node& node, const std::string& source,
                             const std::string& key) {
  VOLOHM_THROW_UNLESS(node.IsSequence() && node.size() == 2,
                      core::Where(source, node)
                          << ": key '" << key << "' has the value '"
                          << YAML::Dump(node)
                          << "'; expected [x, y] in metres");
  return {core::YamlNumber<double>(node[0], source, key + "[0]"),
          core::YamlNumber<double>(node[1], source, key + "[1]")};
}

// [[x, y, z], [x, y, z]]: a box's lowest and highest corners.
mapping::Box BoxOf(const YAML::Node& node, const std::string& source,
                   const std::string& key) {
  VOLOHM_THROW_UNLESS(node.IsSequence() && node.size() == 2,
                      core::Where(source, node)
                          << ": key '" << key << "' has the value '"
                          << YAML::Dump(node)
                          << "'; expected [[x, y, z], [x, y, z]], the box's "
                             "lowest and highest corners");
  mapping::Box box{PointOf(node[0], source, key + "[0]"),
                   PointOf(node[1], source, key + "[1]")};
  VOLOHM_THROW_UNLESS((box.min.array() < box.max.array()).all(),
                      core::Where(source, node)
                          << ": key '" << key
                          << "': each of the first corner's coordinates must "
                             "be below the second's");
  return box;
}

// {centre: [x, y], radius: r, z: [z_min, z_max]}: a vertical cylinder.
mapping::Cylinder CylinderOf(const YAML::Node& node,
                             const std::string& source) {
  const std::string key = "volume.cylinders[]";
  mapping::Cylinder c;
  core::Section(node, source, key)
      .Require({"centre", "radius", "z"})
      .Custom("centre",
              [&](const YAML::Node& p) {
                c.centre = FloorPointOf(p, source, key + ".centre");
              })
      .Field("radius", c.radius)
      .Custom("z",
              [&](const YAML::Node& z) {
                const Eigen::Vector2d band =
                    FloorPointOf(z, source, key + ".z");
                c.z_min = band.x();
                c.z_max = band.y();
              })
      .Apply();
  return c;
}

void ReadVolume(const YAML::Node& node, const std::string& source,
                FlightScenario& s) {
  core::Section(node, source, "volume")
      .Require({"cubes"})
      .Custom("origin",
              [&](const YAML::Node& o) {
                s.frame.origin = PointOf(o, source, "volume.origin");
              })
      .Custom("cubes",
              [&](const YAML::Node& c) {
                const auto n = Triple<int>(c, source, "volume.cubes",
                                           "[layers, rows, cols]");
                s.frame.layers = n[0];
                s.frame.rows = n[1];
                s.frame.cols = n[2];
              })
      .Field("cube_size", s.frame.cell_size)
      .Field("voxel_size", s.voxel_size)
      .Field("octree", s.octree)
      .Custom("forest",
              [&](const YAML::Node& f) {
                s.forest_trunks = true;
                core::Section(f, source, "volume.forest")
                    .Custom("min",
                            [&](const YAML::Node& p) {
                              s.forest.min =
                                  FloorPointOf(p, source, "volume.forest.min");
                            })
                    .Custom("max",
                            [&](const YAML::Node& p) {
                              s.forest.max =
                                  FloorPointOf(p, source, "volume.forest.max");
                            })
                    .Field("height", s.forest.height)
                    .Field("density", s.forest.density)
                    .Field("min_radius", s.forest.min_radius)
                    .Field("max_radius", s.forest.max_radius)
                    .Field("seed", s.forest_seed)
                    .Custom("clearings",
                            [&](const YAML::Node& list) {
                              VOLOHM_THROW_UNLESS(
                                  list.IsSequence(),
                                  core::Where(source, list)
                                      << ": key 'volume.forest.clearings' "
                                         "expects a list");
                              for (const YAML::Node& item : list) {
                                mapping::Clearing clearing;
                                core::Section(item, source,
                                              "volume.forest.clearings[]")
                                    .Require({"centre"})
                                    .Custom("centre",
                                            [&](const YAML::Node& p) {
                                              clearing.centre = FloorPointOf(
                                                  p, source,
                                                  "volume.forest.clearings[]."
                                                  "centre");
                                            })
                                    .Field("radius", clearing.radius)
                                    .Apply();
                                s.forest.clearings.push_back(clearing);
                              }
                            })
                    .Apply();
              })
      .Custom("cylinders",
              [&](const YAML::Node& list) {
                VOLOHM_THROW_UNLESS(list.IsSequence(),
                                    core::Where(source, list)
                                        << ": key 'volume.cylinders' expects "
                                           "a list of {centre, radius, z}");
                for (const YAML::Node& item : list) {
                  s.cylinders.push_back(CylinderOf(item, source));
                }
              })
      .Custom("boxes",
              [&](const YAML::Node& list) {
                VOLOHM_THROW_UNLESS(list.IsSequence(),
                                    core::Where(source, list)
                                        << ": key 'volume.boxes' expects a "
                                           "list of [[x, y, z], [x, y, z]]");
                for (const YAML::Node& item : list) {
                  s.boxes.push_back(BoxOf(item, source, "volume.boxes[]"));
                }
              })
      .Apply();
}

// `kind` (lidar, the default, or depth_camera) chooses the keys the rest of
// the section may hold.
void ReadSensor(const YAML::Node& node, const std::string& source,
                FlightScenario& s) {
  core::Section section(node, source, "sensor");  // a mapping
  std::string kind = "lidar";
  if (node["kind"]) kind = node["kind"].IsScalar() ? node["kind"].Scalar() : "";
  section.Field("kind", kind).Field("scan_spacing", s.scan_spacing);
  if (kind == "lidar") {
    s.sensor = FlightScenario::Sensor::kLidar;
    section.Field("rings", s.lidar.rings)
        .Field("beams", s.lidar.beams)
        .Field("vertical_fov", s.lidar.vertical_fov)
        .Field("max_range", s.lidar.max_range)
        .Field("mount_height", s.lidar.mount_height)
        .Field("range_noise_sd", s.lidar.range_noise_sd)
        .Field("dropout", s.lidar.dropout);
  } else if (kind == "depth_camera") {
    s.sensor = FlightScenario::Sensor::kDepthCamera;
    section.Field("rows", s.camera.rows)
        .Field("cols", s.camera.cols)
        .Field("vertical_fov", s.camera.vertical_fov)
        .Field("horizontal_fov", s.camera.horizontal_fov)
        .Field("pitch", s.camera.pitch)
        .Field("max_range", s.camera.max_range)
        .Field("mount_height", s.camera.mount_height)
        .Field("range_noise_sd", s.camera.range_noise_sd)
        .Field("dropout", s.camera.dropout);
  } else {
    VOLOHM_THROW_UNLESS(false, core::Where(source, node["kind"])
                                   << ": key 'sensor.kind' has the value '"
                                   << kind
                                   << "'; expected lidar or depth_camera");
  }
  section.Apply();
}

void ReadEvents(const YAML::Node& node, const std::string& source,
                FlightScenario& s) {
  VOLOHM_THROW_UNLESS(node.IsSequence(),
                      core::Where(source, node)
                          << ": key 'events' expects a list");
  for (const YAML::Node& item : node) {
    FlightEvent event;
    int kinds = 0;
    core::Section(item, source, "events[]")
        .Custom("block",
                [&](const YAML::Node& b) {
                  event.kind = FlightEvent::Kind::kBlock;
                  event.box = BoxOf(b, source, "events[].block");
                  ++kinds;
                })
        .Custom("unblock",
                [&](const YAML::Node& i) {
                  event.kind = FlightEvent::Kind::kUnblock;
                  event.obstacle =
                      core::YamlNumber<int>(i, source, "events[].unblock");
                  ++kinds;
                })
        .Custom("move_goal",
                [&](const YAML::Node& g) {
                  event.kind = FlightEvent::Kind::kMoveGoal;
                  event.goal = CubeOf(g, source, "events[].move_goal");
                  ++kinds;
                })
        .Apply();
    VOLOHM_THROW_UNLESS(kinds == 1,
                        core::Where(source, item)
                            << ": an event needs exactly one of block (a box), "
                               "unblock (an index into volume.boxes), "
                               "move_goal (a cube)");
    s.events.push_back(event);
  }
}

}  // namespace

bool IsFlightScenarioFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  try {
    const YAML::Node root =
        core::ParseYaml(core::ReadTextFile(path, "scenario"), path);
    return root.IsMap() && root["volume"];
  } catch (const core::InputError&) {
    return false;  // the ground's parser names what is wrong
  }
}

FlightScenario ParseFlightScenario(const std::string& text,
                                   const std::string& source) {
  const YAML::Node root = core::ParseYaml(text, source);
  VOLOHM_THROW_UNLESS(!root.IsNull(), source << ": the scenario is empty");
  FlightScenario s;
  s.name = std::filesystem::path(source).stem().string();
  s.spec = source;
  core::Section top(root, source, "");
  top.Require({"volume", "start", "goal"})
      .Field("name", s.name)
      .Field("description", s.description)
      .Custom("volume",
              [&](const YAML::Node& node) { ReadVolume(node, source, s); })
      .Custom("drone",
              [&](const YAML::Node& node) {
                core::Section(node, source, "drone")
                    .Field("radius", s.drone_radius)
                    .Field("speed", s.speed)
                    .Apply();
              })
      .Custom("sensor",
              [&](const YAML::Node& node) { ReadSensor(node, source, s); })
      .Custom(
          "start",
          [&](const YAML::Node& n) { s.start = CubeOf(n, source, "start"); })
      .Custom("goal",
              [&](const YAML::Node& n) { s.goal = CubeOf(n, source, "goal"); })
      .Custom("events",
              [&](const YAML::Node& node) { ReadEvents(node, source, s); })
      .Custom("timing",
              [&](const YAML::Node& node) {
                internal::ReadEventTiming(node, source, s.timing);
              })
      .Field("episodes", s.episodes)
      .Field("max_steps", s.max_steps)
      .Field("diagonal", s.diagonal)
      .Field("expect_recovery", s.expect_recovery);
  core::WithYamlErrors(source, [&] { top.Apply(); });
  if (!s.octree.empty() && std::filesystem::path(s.octree).is_relative()) {
    s.octree = (std::filesystem::path(source).parent_path() / s.octree)
                   .lexically_normal()
                   .string();
  }
  try {
    s.Validate();
  } catch (const core::InputError& e) {
    throw core::InputError(source + ": " + e.what());
  }
  return s;
}

}  // namespace volohm::navigation
