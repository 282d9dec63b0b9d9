#include "navigation/flight_scenario.h"

#include <cmath>
#include <filesystem>

#include "core/check.h"
#include "core/text_file.h"
#include "core/text_table.h"

namespace volohm::navigation {
namespace {

constexpr const char* kBuiltinPrefix = "builtin:";
// The most trunks a forest may hold (drone-forest has 45), and the most
// cylinders a volume may hold.
constexpr long kMaxTrunks = 100000;
constexpr long kMaxCylinders = 100000;
// The belief's finest voxel, and the most voxels along a cube's edge.
constexpr double kMinVoxel = 0.01;
constexpr int kMaxVoxelsPerCube = 20;

bool InFrame(const mapping::CellFrame3d& f, core::Cell3 c) {
  return c.layer >= 0 && c.layer < f.layers && c.row >= 0 && c.row < f.rows &&
         c.col >= 0 && c.col < f.cols;
}

// The drone's sensor in the built-ins: 8 rings over 60 degrees, a beam every
// 6 degrees, to 8 m, with 2 cm noise.
mapping::Lidar3dOptions BuiltinLidar() {
  mapping::Lidar3dOptions lidar;
  lidar.rings = 8;
  lidar.beams = 60;
  lidar.vertical_fov = M_PI / 3;
  lidar.max_range = 8.0;
  lidar.mount_height = 0.0;
  lidar.range_noise_sd = 0.02;
  return lidar;
}

FlightScenario Common(const std::string& name, const std::string& description,
                      int layers, int rows, int cols) {
  FlightScenario s;
  s.name = name;
  s.spec = kBuiltinPrefix + name;
  s.description = description;
  s.frame.layers = layers;
  s.frame.rows = rows;
  s.frame.cols = cols;
  s.frame.cell_size = 1.0;
  // The cubes start one voxel above the floor: range noise flickers the
  // floor's surface between the voxels on either side of z = 0, and those
  // flickers would be changes in the lowest cubes.
  s.frame.origin = {0.0, 0.0, s.voxel_size};
  s.lidar = BuiltinLidar();
  return s;
}

// 15 x 15 x 5 m of trunks (0.2 per square metre, as the mav_voxblox_planning
// benchmark's middle density), the drone crossing it at 1.7 m; a trunk falls
// across the route and lodges between the others at 1.45-1.75 m. Obstacle
// faces stand a quarter voxel off the voxel boundaries (multiples of 0.2 m).
FlightScenario DroneForest() {
  FlightScenario s = Common(
      "drone-forest",
      "15 x 15 x 5 m of tree trunks (0.2 per square metre) in 1.5 m cubes; a "
      "trunk falls across the route and lodges at the drone's height",
      3, 10, 10);
  s.frame.cell_size = 1.5;
  s.forest_trunks = true;
  s.forest.min = {0, 0};
  s.forest.max = {15, 15};
  s.forest.height = 5.0;
  s.forest.density = 0.2;
  s.start = {1, 5, 0};  // (0.75, 8.25, 2.45)
  s.goal = {1, 5, 9};   // (14.25, 8.25, 2.45)
  s.forest.clearings = {{{0.75, 8.25}, 1.0}, {{14.25, 8.25}, 1.0}};
  s.diagonal = false;
  FlightEvent fall;
  fall.box = {{6.65, 1.05, 2.25}, {6.95, 13.95, 2.55}};
  s.events = {fall};
  return s;
}

// A 20 x 12 x 4 m warehouse: two rows of shelves 2.95 m tall, each with a
// 0.85 m-high stretch (x in [9, 11]) that the drone flies over at 1.7 m; a
// pallet is lifted onto the stretch of the first row, up to 2.55 m, and the
// drone must climb over the shelves at 3.7 m. Faces stand a quarter voxel
// off the voxel boundaries.
FlightScenario DroneWarehouse() {
  FlightScenario s = Common(
      "drone-warehouse",
      "20 x 12 x 4 m of 3 m shelves with low stretches to fly over; a pallet "
      "is lifted into the gap above the route's",
      4, 12, 20);
  for (const double y : {3.05, 7.05}) {
    s.boxes.push_back({{0.05, y, 0.0}, {8.95, y + 0.9, 2.95}});
    s.boxes.push_back({{9.05, y, 0.0}, {10.95, y + 0.9, 0.85}});
    s.boxes.push_back({{11.05, y, 0.0}, {19.95, y + 0.9, 2.95}});
  }
  s.start = {1, 1, 10};
  s.goal = {1, 10, 10};
  s.diagonal = false;
  FlightEvent pallet;
  pallet.box = {{9.05, 3.05, 1.05}, {10.95, 3.95, 2.55}};
  s.events = {pallet};
  return s;
}

// OctoMap's scanned building floor (geb079, 0.08 m voxels) flown through:
// its corridor, about 2.7 m between the walls and 2.8 m high, in 0.8 m
// cubes at 0.6, 1.4 and 2.2 m (the lamps hang into the top layer), the drone
// crossing 16 m of it at 1.4 m. A 0.95 m box appears in mid-air at head
// height, centred on the corridor's axis: the drone ducks under it, climbs
// over it or passes it at either side.
FlightScenario Geb0793d(const std::string& data_dir) {
  FlightScenario s =
      Common("geb079-3d",
             "OctoMap's scanned building floor, its corridor in 0.8 m cubes; "
             "a box appears at head height on the route",
             3, 3, 27);
  s.frame.cell_size = 0.8;
  s.voxel_size = 0.1;
  s.frame.origin = {2.0, -1.2, 0.2};
  s.octree = data_dir + "/octomap/geb079.bt";
  s.drone_radius = 0.2;
  s.start = {1, 1, 3};  // (4.8, 0, 1.4)
  s.goal = {1, 1, 23};  // (20.8, 0, 1.4)
  s.diagonal = false;
  FlightEvent box;
  box.box = {{12.325, -0.475, 0.925}, {13.275, 0.475, 1.875}};
  s.events = {box};
  return s;
}

}  // namespace

void FlightScenario::Validate() const {
  const auto fail = [&](const std::string& what) {
    VOLOHM_THROW_UNLESS(false, "scenario '" << name << "': " << what);
  };
  try {
    frame.Validate();
    forest.Validate();
    if (sensor == Sensor::kLidar) {
      lidar.Validate();
    } else {
      camera.Validate();
    }
    timing.Validate();
  } catch (const core::InputError& e) {
    fail(e.what());
  }
  if (!(voxel_size >= kMinVoxel && voxel_size <= frame.cell_size &&
        frame.cell_size <= kMaxVoxelsPerCube * voxel_size)) {
    fail("volume.voxel_size = " + std::to_string(voxel_size) +
         " m; expected at least " + std::to_string(kMinVoxel) +
         " m and from 1/" + std::to_string(kMaxVoxelsPerCube) +
         " of volume.cube_size to all of it (a cube is judged voxel by voxel)");
  }
  const double mount =
      sensor == Sensor::kLidar ? lidar.mount_height : camera.mount_height;
  if (!(std::abs(mount) <= frame.cell_size)) {
    fail("sensor.mount_height = " + std::to_string(mount) +
         " m; expected within a cube of the drone's centre");
  }
  // What a scenario file could ask for beyond the machine: a learner's
  // values per cube and move (two tables per rule), and an octree whose
  // 16-bit keys must reach the whole volume.
  const long long cubes =
      static_cast<long long>(frame.layers) * frame.rows * frame.cols;
  if (cubes > kMaxFlightCubes) {
    fail("the volume holds " + std::to_string(cubes) +
         " cubes; expected at most " + std::to_string(kMaxFlightCubes));
  }
  const double reach = VolumeReach(frame) / voxel_size;
  if (!(reach < 32000)) {
    fail("the volume reaches " + std::to_string(reach) +
         " voxels from the origin; expected fewer than 32000 (OctoMap's keys): "
         "a larger voxel_size or a smaller volume");
  }
  if (static_cast<long>(cylinders.size()) > kMaxCylinders) {
    fail("the volume holds " + std::to_string(cylinders.size()) +
         " cylinders; expected at most " + std::to_string(kMaxCylinders));
  }
  if (forest_trunks || !cylinders.empty()) {
    // Drawn at kTruthResolution (flight_world.cc).
    if (!(VolumeReach(frame) / 0.1 < 32000)) {
      fail(
          "a volume with trunks or cylinders must lie within 3200 m of the "
          "origin");
    }
  }
  const Eigen::Vector3d top = frame.origin + frame.Size();
  for (size_t i = 0; i < cylinders.size(); ++i) {
    const mapping::Cylinder& c = cylinders[i];
    const std::string which = "volume.cylinders[" + std::to_string(i) + "]";
    const bool inside =
        c.radius > 0 && c.z_min >= 0 && c.z_min < c.z_max &&
        c.z_max <= top.z() + 1e-9 &&
        (c.centre.array() - c.radius >= frame.origin.head<2>().array() - 1e-9)
            .all() &&
        (c.centre.array() + c.radius <= top.head<2>().array() + 1e-9).all();
    if (!inside) {
      fail(which +
           ": expected a radius > 0 and 0 <= z_min < z_max, the cylinder "
           "within the volume (between the floor and its top)");
    }
  }
  if (forest_trunks) {
    if ((forest.min.array() < frame.origin.head<2>().array() - 1e-9).any() ||
        (forest.max.array() > top.head<2>().array() + 1e-9).any()) {
      fail("the forest's floor must lie within the volume's");
    }
    const double trunks = forest.density * (forest.max - forest.min).prod();
    if (!(trunks <= kMaxTrunks)) {
      fail("the forest would hold " + std::to_string(std::lround(trunks)) +
           " trunks; expected at most " + std::to_string(kMaxTrunks));
    }
  }
  // At the truth's 0.1 m here; an octree file's own resolution is checked
  // when it is read (flight_world.cc).
  const double drawn = DrawnVoxels(*this, 0.1);
  if (!(drawn <= kMaxDrawnVoxels)) {
    fail("the trunks and cylinders would fill " + std::to_string(drawn) +
         " voxels of 0.1 m; expected at most " +
         std::to_string(kMaxDrawnVoxels));
  }
  // Checked here, not when a world is first built minutes into a sweep.
  if (!octree.empty() && !std::filesystem::is_regular_file(octree)) {
    fail("the octree " + octree +
         " is not a readable file (built-ins read the shared data: see "
         "--data-dir and VOLOHM_DATA_DIR)");
  }
  if (!(drone_radius >= 0 && drone_radius < frame.cell_size / 2)) {
    fail("drone.radius = " + std::to_string(drone_radius) +
         " m; expected in [0, volume.cube_size / 2)");
  }
  if (!(speed > 0 && std::isfinite(speed))) fail("speed must be > 0");
  if (!(scan_spacing > 0 && std::isfinite(scan_spacing))) {
    fail("scan_spacing must be > 0");
  }
  if (!InFrame(frame, start))
    fail("start " + core::CellText(start) + " is outside the cubes");
  if (!InFrame(frame, goal))
    fail("goal " + core::CellText(goal) + " is outside the cubes");
  if (start == goal) fail("start and goal are the same cube");
  for (const FlightEvent& e : events) {
    if (e.kind == FlightEvent::Kind::kUnblock &&
        (e.obstacle < 0 || e.obstacle >= static_cast<int>(boxes.size()))) {
      fail("an unblock event removes obstacle " + std::to_string(e.obstacle) +
           "; expected an index into the " + std::to_string(boxes.size()) +
           " boxes");
    }
    if (e.kind == FlightEvent::Kind::kMoveGoal && !InFrame(frame, e.goal)) {
      fail("move_goal " + core::CellText(e.goal) + " is outside the cubes");
    }
  }
  if (episodes < 1) fail("episodes must be >= 1");
  if (max_steps < 1) fail("max_steps must be >= 1");
}

const char* FlightEventKindName(FlightEvent::Kind kind) {
  switch (kind) {
    case FlightEvent::Kind::kBlock:
      return "block";
    case FlightEvent::Kind::kUnblock:
      return "unblock";
    case FlightEvent::Kind::kMoveGoal:
      return "move_goal";
  }
  return "?";
}

namespace {

std::string BoxText(const mapping::Box& b) {
  const auto point = [](const Eigen::Vector3d& p) {
    return "(" + core::Fixed(p.x(), 3) + ", " + core::Fixed(p.y(), 3) + ", " +
           core::Fixed(p.z(), 3) + ")";
  };
  return point(b.min) + " to " + point(b.max);
}

}  // namespace

std::string FlightEventText(const FlightScenario& s, const FlightEvent& e) {
  const std::string kind = std::string(FlightEventKindName(e.kind)) + " ";
  switch (e.kind) {
    case FlightEvent::Kind::kBlock:
      return kind + BoxText(e.box);
    case FlightEvent::Kind::kUnblock:
      return kind + "box " + std::to_string(e.obstacle) + ", " +
             BoxText(s.boxes[e.obstacle]);
    case FlightEvent::Kind::kMoveGoal:
      return kind + core::CellText(e.goal);
  }
  return kind;
}

double DrawnVoxels(const FlightScenario& s, double resolution) {
  const auto column = [resolution](double radius, double height) {
    const double side = std::ceil(2 * radius / resolution) + 1;
    return side * side * (std::ceil(height / resolution) + 1);
  };
  double voxels = 0;
  for (const mapping::Cylinder& c : s.cylinders) {
    voxels += column(c.radius, c.z_max - c.z_min);
  }
  if (s.forest_trunks) {
    voxels += s.forest.density * (s.forest.max - s.forest.min).prod() *
              column(s.forest.max_radius, s.forest.height);
  }
  return voxels;
}

double VolumeReach(const mapping::CellFrame3d& frame) {
  return (frame.origin.cwiseAbs() + frame.Size()).maxCoeff();
}

std::vector<std::string> FlightScenarioNames() {
  return {"drone-forest", "drone-warehouse", "geb079-3d"};
}

bool IsFlightScenario(const std::string& spec) {
  for (const std::string& name : FlightScenarioNames()) {
    if (spec == kBuiltinPrefix + name) return true;
  }
  return spec.rfind(kBuiltinPrefix, 0) != 0 && IsFlightScenarioFile(spec);
}

FlightScenario ResolveFlightScenario(const std::string& spec,
                                     const std::string& data_dir) {
  FlightScenario s;
  if (spec == "builtin:drone-forest") {
    s = DroneForest();
  } else if (spec == "builtin:drone-warehouse") {
    s = DroneWarehouse();
  } else if (spec == "builtin:geb079-3d") {
    s = Geb0793d(data_dir);
  } else if (spec.rfind(kBuiltinPrefix, 0) != 0) {
    return ParseFlightScenario(core::ReadTextFile(spec, "scenario"), spec);
  } else {
    std::string known;
    for (const std::string& n : FlightScenarioNames()) known += " " + n;
    VOLOHM_THROW_UNLESS(
        false, "unknown flight scenario '"
                   << spec << "'; expected builtin: and one of:" << known);
  }
  s.Validate();
  return s;
}

}  // namespace volohm::navigation
