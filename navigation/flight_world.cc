#include "navigation/flight_world.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

#include "core/check.h"
#include "navigation/internal/scoped_timer.h"
#include "navigation/nav_world.h"
#include "planning/path_check.h"

namespace volohm::navigation {
namespace {

using internal::ScopedTimer;

// The truth's static geometry is ten times finer than a metre-cube belief
// needs; trunks and cylinders are drawn into it once per process for each
// scenario and forest seed, and shared by every world built from them.
constexpr double kTruthResolution = 0.1;

std::shared_ptr<const mapping::WorldModel> StaticGeometry(
    const FlightScenario& s) {
  if (!s.forest_trunks && s.cylinders.empty() && s.octree.empty()) {
    return nullptr;
  }
  // Every input of the geometry, so that two scenarios share it only when it
  // is the same.
  std::ostringstream key;
  key.precision(17);
  key << s.octree << "#" << s.forest_trunks << "#" << s.forest_seed << "#"
      << s.forest.min.transpose() << "#" << s.forest.max.transpose() << "#"
      << s.forest.height << "#" << s.forest.density << "#"
      << s.forest.min_radius << "#" << s.forest.max_radius;
  for (const mapping::Clearing& c : s.forest.clearings) {
    key << "#" << c.centre.transpose() << "," << c.radius;
  }
  for (const mapping::Cylinder& c : s.cylinders) {
    key << "#c" << c.centre.transpose() << "," << c.radius << "," << c.z_min
        << "," << c.z_max;
  }
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const mapping::WorldModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  std::shared_ptr<const mapping::WorldModel> built = cache[key.str()].lock();
  if (!built) {
    mapping::WorldModel octree;
    if (!s.octree.empty()) {
      octree = mapping::WorldModel::Load(s.octree);
    } else {
      mapping::WorldModelOptions options;
      options.resolution = kTruthResolution;
      octree = mapping::WorldModel(options);
    }
    const double drawn = DrawnVoxels(s, octree.resolution());
    VOLOHM_THROW_UNLESS(drawn <= kMaxDrawnVoxels,
                        "scenario '"
                            << s.name
                            << "': the trunks and cylinders would "
                               "fill "
                            << drawn << " voxels of " << octree.resolution()
                            << " m; expected at most " << kMaxDrawnVoxels);
    if (s.forest_trunks) {
      core::Rng rng(s.forest_seed);
      octree.FillCylinders(mapping::ForestTrunks(s.forest, rng),
                           mapping::WorldModel::Fill::kOccupied);
    }
    octree.FillCylinders(s.cylinders, mapping::WorldModel::Fill::kOccupied);
    octree.IndexOccupiedVoxels();  // the lidar's rays read bits
    built = std::make_shared<const mapping::WorldModel>(std::move(octree));
    cache[key.str()] = built;
  }
  // The truth is asked about the whole volume, in its voxels (a frame the
  // cache's key does not hold).
  VOLOHM_THROW_UNLESS(
      VolumeReach(s.frame) / built->resolution() < 32000,
      "scenario '" << s.name << "': the volume reaches beyond the keys of "
                   << (s.octree.empty() ? "the truth" : s.octree) << "'s "
                   << built->resolution()
                   << " m voxels; expected within 32000 voxels of the "
                      "origin");
  return built;
}

// As NavWorld's: half a metre of an obstacle's face must change before a
// cube flips (ChangeDetectorOptions's default of 5 is for 0.1 m voxels).
mapping::ChangeDetectorOptions DetectorOptions(const FlightScenario& s) {
  mapping::ChangeDetectorOptions options;
  options.min_changed_voxels =
      std::max(2, static_cast<int>(std::lround(0.5 / s.voxel_size)));
  return options;
}

mapping::WorldModelOptions BeliefOptions(const FlightScenario& s) {
  mapping::WorldModelOptions options;
  options.resolution = s.voxel_size;
  return options;
}

const FlightScenario& Validated(const FlightScenario& s) {
  s.Validate();
  return s;
}

mapping::GridAbstraction3dOptions AbstractionOptions(const FlightScenario& s) {
  return {s.frame, s.drone_radius};
}

}  // namespace

FlightWorld::FlightWorld(const FlightScenario& scenario, uint64_t seed)
    : scenario_(Validated(scenario)),
      rng_(seed),
      belief_(BeliefOptions(scenario)),
      detector_(scenario.frame, DetectorOptions(scenario)),
      goal_(scenario.goal) {
  static_octree_ = StaticGeometry(scenario_);
  if (static_octree_) truth_.SetStaticOctree(static_octree_);
  truth_.SetFloor(0.0);
  for (const mapping::Box& box : scenario_.boxes) {
    box_ids_.push_back(truth_.AddBox(box));
  }
  for (const auto& [what, cell] :
       {std::pair<const char*, core::Cell3>{"start", scenario_.start},
        {"goal", scenario_.goal}}) {
    VOLOHM_THROW_UNLESS(
        !truth_.CollidesSphere(Centre(cell), scenario_.drone_radius),
        "scenario '" << scenario_.name << "': the " << what << " cube "
                     << core::CellText(cell)
                     << " is not free: the drone's sphere at its centre "
                        "touches an obstacle; expected a free cube");
  }
  abstraction_ = std::make_unique<mapping::GridAbstraction3d>(
      belief_, AbstractionOptions(scenario_));
  MakeChecker();
  motion_resolution_ = planning::AutomaticMotionResolution(
      scenario_.voxel_size, scenario_.drone_radius);
  Teleport(Centre(scenario_.start));
}

void FlightWorld::Teleport(const Eigen::Vector3d& p) {
  position_ = p;
  FaceTowards(Centre(goal_));
}

void FlightWorld::FaceTowards(const Eigen::Vector3d& point) {
  const Eigen::Vector3d to = point - position_;
  if (to.head<2>().norm() > 1e-9) heading_ = std::atan2(to.y(), to.x());
}

FlightWorld::FlightWorld(const FlightWorld& other)
    : scenario_(other.scenario_),
      rng_(other.rng_),
      truth_(other.truth_),
      static_octree_(other.static_octree_),
      box_ids_(other.box_ids_),
      belief_(other.belief_),
      belief_log_(other.belief_log_),
      true_ranges_(other.true_ranges_),
      detector_(other.detector_),
      abstraction_(
          std::make_unique<mapping::GridAbstraction3d>(*other.abstraction_)),
      motion_resolution_(other.motion_resolution_),
      position_(other.position_),
      heading_(other.heading_),
      time_(other.time_),
      odometer_(other.odometer_),
      goal_(other.goal_),
      events_applied_(other.events_applied_),
      scans_(other.scans_),
      collisions_(other.collisions_),
      timings_(other.timings_) {
  MakeChecker();
}

FlightWorld::~FlightWorld() = default;

std::unique_ptr<FlightWorld> FlightWorld::Fork() const {
  return std::unique_ptr<FlightWorld>(new FlightWorld(*this));
}

void FlightWorld::MakeChecker() {
  checker_ = std::make_unique<planning::OctreeSphereChecker>(
      belief_, scenario_.drone_radius);
}

std::optional<mapping::OmEvent3d> FlightWorld::Scan() {
  ++scans_;
  mapping::Scan scan;
  {
    ScopedTimer timer(timings_.sensing_ms);
    scan = scenario_.sensor == FlightScenario::Sensor::kDepthCamera
               ? mapping::ScanDepthCamera(
                     truth_, {position_.x(), position_.y(), heading_},
                     position_.z(), scenario_.camera, rng_)
               : LidarSweep();
  }
  ScopedTimer timer(timings_.mapping_ms);
  const mapping::VoxelChanges changes = belief_.Insert(scan);
  for (const core::Cell3& cube : abstraction_->Update(belief_, changes)) {
    belief_log_.push_back({time_, cube, abstraction_->cells().at(cube)});
  }
  return detector_.Observe(belief_, changes, time_);
}

mapping::Scan FlightWorld::LidarSweep() {
  const mapping::Pose2 pose{position_.x(), position_.y(), 0.0};
  // As NavWorld's: the truth's ranges from a place are kept until the truth
  // changes (learners hover at cube centres, again and again); the noise is
  // drawn anew.
  const long beams =
      static_cast<long>(scenario_.lidar.rings) * scenario_.lidar.beams;
  const long places = static_cast<long>(true_ranges_.size()) + 1;
  if (places * beams > NavWorld::kMaxKeptBeams ||
      places > NavWorld::kMaxKeptPlaces) {
    true_ranges_.clear();
  }
  auto [kept, is_new] =
      true_ranges_.try_emplace({position_.x(), position_.y(), position_.z()});
  if (is_new) {
    kept->second = mapping::Lidar3dTrueRanges(truth_, pose, position_.z(),
                                              scenario_.lidar);
  }
  return mapping::Lidar3dScanFromRanges(kept->second, pose, position_.z(),
                                        scenario_.lidar, rng_);
}

bool FlightWorld::FeasibleOnBelief(const Eigen::Vector3d& from,
                                   const Eigen::Vector3d& to) const {
  if (checker_->IsValid(from) || (to - from).norm() < 1e-12) {
    return planning::IsMotionValid(*checker_, from, to, motion_resolution_);
  }
  // A drone stopped against an obstacle it had not seen hovers in collision
  // on the belief: its flight is checked from the first point clear of it,
  // when that lies within a drone radius (backing away).
  const Eigen::Vector3d direction = (to - from).normalized();
  const double reach = std::min((to - from).norm(), scenario_.drone_radius);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(reach / motion_resolution_)));
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector3d p = from + direction * (reach * i / steps);
    if (checker_->IsValid(p)) {
      return planning::IsMotionValid(*checker_, p, to, motion_resolution_);
    }
  }
  return false;
}

FlightMoveResult FlightWorld::MoveTo(const Eigen::Vector3d& target) {
  FlightMoveResult result;
  bool feasible;
  {
    ScopedTimer timer(timings_.checking_ms);
    feasible = FeasibleOnBelief(position_, target);
  }
  if (!feasible) {
    result.outcome = FlightMoveResult::Outcome::kInfeasible;
    return result;
  }
  const Eigen::Vector3d from = position_;
  FaceTowards(target);
  const int steps = std::max(
      1,
      static_cast<int>(std::ceil((target - from).norm() / motion_resolution_)));
  double since_scan = 0;
  const auto scan = [&] {
    if (auto event = Scan()) result.events.push_back(*event);
    since_scan = 0;
  };
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector3d next = from + (target - from) * (double(i) / steps);
    bool collides;
    {
      ScopedTimer timer(timings_.checking_ms);
      collides = truth_.CollidesSphere(next, scenario_.drone_radius);
    }
    if (collides) {
      result.outcome = FlightMoveResult::Outcome::kCollision;
      ++collisions_;
      break;
    }
    const double step = (next - position_).norm();
    result.distance += step;
    odometer_ += step;
    time_ += step / scenario_.speed;
    since_scan += step;
    position_ = next;
    if (since_scan >= scenario_.scan_spacing - 1e-9 && i < steps) scan();
  }
  scan();
  return result;
}

void FlightWorld::ApplyEvents() {
  VOLOHM_THROW_UNLESS(!events_applied_, "the scenario's events were applied");
  events_applied_ = true;
  for (const FlightEvent& event : scenario_.events) {
    switch (event.kind) {
      case FlightEvent::Kind::kBlock:
        truth_.AddBox(event.box);
        break;
      case FlightEvent::Kind::kUnblock:
        truth_.RemoveBox(box_ids_[event.obstacle]);
        break;
      case FlightEvent::Kind::kMoveGoal:
        goal_ = event.goal;
        break;
    }
  }
  detector_.NoteTrueChange(time_);
  true_ranges_.clear();
}

core::Grid3<uint8_t> FlightWorld::TrueBlockedCells() const {
  const mapping::CellFrame3d& f = frame();
  core::Grid3<uint8_t> blocked(f.layers, f.rows, f.cols, 0);
  for (int i = 0; i < blocked.size(); ++i) {
    blocked[i] = truth_.CollidesSphere(Centre(blocked.CellOf(i)),
                                       scenario_.drone_radius);
  }
  return blocked;
}

core::Grid3<uint8_t> FlightWorld::TrueBlockedFine(double h) const {
  const mapping::CellFrame3d& f = frame();
  const int per_cell = static_cast<int>(std::lround(f.cell_size / h));
  VOLOHM_THROW_UNLESS(per_cell >= 1 && std::abs(per_cell * h - f.cell_size) <
                                           1e-9 * f.cell_size,
                      "fine cube size " << h << " m: expected a divisor of "
                                        << f.cell_size << " m");
  core::Grid3<uint8_t> blocked(f.layers * per_cell, f.rows * per_cell,
                               f.cols * per_cell, 0);
  for (int i = 0; i < blocked.size(); ++i) {
    const core::Cell3 c = blocked.CellOf(i);
    const Eigen::Vector3d centre =
        f.origin + Eigen::Vector3d(c.col + 0.5, c.row + 0.5, c.layer + 0.5) * h;
    blocked[i] = truth_.CollidesSphere(centre, scenario_.drone_radius);
  }
  return blocked;
}

}  // namespace volohm::navigation
