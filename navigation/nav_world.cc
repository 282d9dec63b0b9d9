#include "navigation/nav_world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "core/check.h"
#include "core/decimal.h"
#include "mapping/map_files.h"
#include "navigation/internal/scoped_timer.h"
#include "planning/path_check.h"

namespace volohm::navigation {
namespace {

using internal::ScopedTimer;

// The robot's cylinder against the ground truth.
class TruthChecker : public planning::StateValidityChecker {
 public:
  TruthChecker(const mapping::GroundTruthWorld& truth, const NavScenario& s)
      : truth_(truth),
        radius_(s.robot_radius),
        z_min_(s.z_min),
        z_max_(s.z_max) {}
  bool IsValid(const Eigen::Vector2d& xy) const override {
    return !truth_.Collides(xy, radius_, z_min_, z_max_);
  }

 private:
  const mapping::GroundTruthWorld& truth_;
  double radius_, z_min_, z_max_;
};

// A scenario's static geometry (its octree file, or its map_server map) is
// immutable ground truth: every world of a process that uses it shares one
// copy (a compare sweep builds hundreds of worlds), for as long as one of
// them lives.
std::shared_ptr<const mapping::WorldModel> LoadStaticOctree(
    const NavScenario& s) {
  mapping::GridWorldOptions obstacles;
  obstacles.obstacle_height = s.obstacle_height;
  const std::string key =
      s.octree.empty() ? s.map + "@" + core::ShortestDecimal(s.obstacle_height)
                       : s.octree;
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<const mapping::WorldModel>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto shared = cache[key].lock()) return shared;
  mapping::WorldModel octree =
      s.octree.empty() ? mapping::MapServerWorldOctree(s.map, obstacles)
                       : mapping::WorldModel::Load(s.octree);
  octree.IndexOccupiedVoxels();  // the lidar's rays read bits
  auto loaded = std::make_shared<const mapping::WorldModel>(std::move(octree));
  cache[key] = loaded;
  return loaded;
}

mapping::CellFrame FrameOf(const NavScenario& s) {
  mapping::CellFrame frame;
  frame.origin_x = s.origin.x();
  frame.origin_y = s.origin.y();
  frame.cell_size = s.cell_size;
  frame.rows = s.rows;
  frame.cols = s.cols;
  frame.z_min = s.z_min;
  frame.z_max = s.z_max;
  return frame;
}

bool IsUnblocked(const NavScenario& s, core::Cell cell) {
  for (const NavEvent& e : s.events) {
    if (e.kind != NavEvent::Kind::kUnblock) continue;
    if (std::find(e.cells.begin(), e.cells.end(), cell) != e.cells.end()) {
      return true;
    }
  }
  return false;
}

// A new obstacle's face crosses the lidar's plane in about 1 m / voxel
// voxels per metre of face; half a metre's worth must change before a cell
// flips (ChangeDetectorOptions's default of 5 is for 0.1 m voxels).
mapping::ChangeDetectorOptions DetectorOptions(const NavScenario& s) {
  mapping::ChangeDetectorOptions options;
  options.min_changed_voxels =
      std::max(2, static_cast<int>(std::lround(0.5 / s.voxel_size)));
  return options;
}

mapping::GridAbstractionOptions AbstractionOptions(
    const mapping::CellFrame& frame, const NavScenario& s) {
  mapping::GridAbstractionOptions options;
  options.frame = frame;
  options.robot_radius = s.robot_radius;
  return options;
}

mapping::WorldModelOptions BeliefOptions(const NavScenario& s) {
  mapping::WorldModelOptions options;
  options.resolution = s.voxel_size;
  return options;
}

}  // namespace

NavWorld::NavWorld(const NavScenario& scenario, uint64_t seed)
    : scenario_(scenario),
      frame_(FrameOf(scenario)),
      rng_(seed),
      belief_(BeliefOptions(scenario)),
      detector_(frame_, DetectorOptions(scenario)),
      goal_(scenario.goal) {
  scenario_.Validate();
  // The static obstacles' cells, once: the grid's, or the loaded octree's
  // as a robot with a perfect map would see them.
  static_blocked_ = core::Grid<uint8_t>(frame_.rows, frame_.cols, 0);
  if (!scenario_.octree.empty() || scenario_.MapServerWorld()) {
    static_octree_ = LoadStaticOctree(scenario_);
    truth_.SetStaticOctree(static_octree_);
    const mapping::GridAbstraction truth(*static_octree_,
                                         AbstractionOptions(frame_, scenario_));
    for (int i = 0; i < static_blocked_.size(); ++i) {
      static_blocked_[i] = truth.cells()[i] == mapping::CellState::kBlocked;
    }
  } else {
    for (int i = 0; i < static_blocked_.size(); ++i) {
      static_blocked_[i] = scenario_.Blocked(static_blocked_.CellOf(i));
    }
  }
  // One box per obstacle cell, so that unblock events can remove theirs.
  // Faces stand inside their cells towards every cell that is ever free, a
  // cell an unblock event opens included, so that no face of a remaining
  // wall lies on the opened cell's boundary.
  if (!scenario_.grid.empty()) {
    const core::Grid<uint8_t> blocked = TrueBlockedCells();
    core::Grid<uint8_t> never_free = blocked;
    for (const NavEvent& e : scenario_.events) {
      if (e.kind != NavEvent::Kind::kUnblock) continue;
      for (const core::Cell& cell : e.cells) never_free.at(cell) = 0;
    }
    for (int r = 0; r < scenario_.rows; ++r) {
      for (int c = 0; c < scenario_.cols; ++c) {
        if (!blocked.at({r, c})) continue;
        const int id = truth_.AddBox(CellObstacle({r, c}, never_free));
        if (IsUnblocked(scenario_, {r, c})) cell_boxes_.push_back({{r, c}, id});
      }
    }
  }
  abstraction_ = std::make_unique<mapping::GridAbstraction>(
      belief_, AbstractionOptions(frame_, scenario_));
  MakeCheckers();
  motion_resolution_ = planning::AutomaticMotionResolution(
      scenario_.voxel_size, scenario_.robot_radius);
  position_ = Centre(scenario_.start);
}

NavWorld::NavWorld(const NavWorld& other)
    : scenario_(other.scenario_),
      frame_(other.frame_),
      rng_(other.rng_),
      truth_(other.truth_),
      static_octree_(other.static_octree_),
      static_blocked_(other.static_blocked_),
      cell_boxes_(other.cell_boxes_),
      belief_(other.belief_),
      belief_log_(other.belief_log_),
      true_ranges_(other.true_ranges_),
      detector_(other.detector_),
      abstraction_(
          std::make_unique<mapping::GridAbstraction>(*other.abstraction_)),
      motion_resolution_(other.motion_resolution_),
      position_(other.position_),
      time_(other.time_),
      odometer_(other.odometer_),
      goal_(other.goal_),
      events_applied_(other.events_applied_),
      scans_(other.scans_),
      collisions_(other.collisions_),
      timings_(other.timings_) {
  MakeCheckers();
}

long NavWorld::Forget(const std::vector<core::Cell>& cells, double margin) {
  VOLOHM_THROW_UNLESS(margin >= 0 && std::isfinite(margin),
                      "forget margin = " << margin << " m, expected >= 0");
  const double s = frame_.cell_size;
  const int reach = static_cast<int>(std::ceil(margin / s));
  std::vector<mapping::Box> boxes;
  std::vector<core::Cell> touched;
  for (const core::Cell& cell : cells) {
    const Eigen::Vector2d lo(frame_.origin_x + cell.col * s - margin,
                             frame_.origin_y + cell.row * s - margin);
    const Eigen::Vector2d hi = lo + Eigen::Vector2d::Constant(s + 2 * margin);
    boxes.push_back({{lo.x(), lo.y(), frame_.z_min - s},
                     {hi.x(), hi.y(), frame_.z_max + s}});
    for (int dr = -reach; dr <= reach; ++dr) {
      for (int dc = -reach; dc <= reach; ++dc) {
        touched.push_back({cell.row + dr, cell.col + dc});
      }
    }
  }
  return ForgetBoxes(boxes, touched);
}

long NavWorld::ForgetAll() {
  std::vector<core::Cell> cells;
  for (int r = 0; r < frame_.rows; ++r) {
    for (int c = 0; c < frame_.cols; ++c) cells.push_back({r, c});
  }
  const double inf = std::numeric_limits<double>::infinity();
  return ForgetBoxes(
      {{Eigen::Vector3d::Constant(-inf), Eigen::Vector3d::Constant(inf)}},
      cells);
}

long NavWorld::ForgetBoxes(const std::vector<mapping::Box>& boxes,
                           const std::vector<core::Cell>& cells) {
  ScopedTimer timer(timings_.mapping_ms);
  long forgotten = 0;
  for (const mapping::Box& box : boxes) forgotten += belief_.Forget(box);
  detector_.Forget(cells);
  const core::Grid<mapping::CellState> before = abstraction_->cells();
  abstraction_ = std::make_unique<mapping::GridAbstraction>(
      belief_, AbstractionOptions(frame_, scenario_));
  for (int i = 0; i < before.size(); ++i) {
    if (abstraction_->cells()[i] != before[i]) {
      belief_log_.push_back(
          {time_, before.CellOf(i), abstraction_->cells()[i]});
    }
  }
  return forgotten;
}

bool NavWorld::FeasibleOnBelief(const Eigen::Vector2d& from,
                                const Eigen::Vector2d& to) const {
  if (checker_->IsValid(from) || (to - from).norm() < 1e-12) {
    return planning::IsMotionValid(*checker_, from, to, motion_resolution_);
  }
  const Eigen::Vector2d direction = (to - from).normalized();
  const double reach = std::min((to - from).norm(), scenario_.robot_radius);
  const int steps =
      std::max(1, static_cast<int>(std::ceil(reach / motion_resolution_)));
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d p = from + direction * (reach * i / steps);
    if (checker_->IsValid(p)) {
      return planning::IsMotionValid(*checker_, p, to, motion_resolution_);
    }
  }
  return false;
}

std::unique_ptr<NavWorld> NavWorld::Fork() const {
  return std::unique_ptr<NavWorld>(new NavWorld(*this));
}

void NavWorld::MakeCheckers() {
  planning::RobotShape robot;
  robot.radius = scenario_.robot_radius;
  robot.z_min = scenario_.z_min;
  robot.z_max = scenario_.z_max;
  checker_ = std::make_unique<planning::OctreeCollisionChecker>(belief_, robot);
  truth_checker_ = std::make_unique<TruthChecker>(truth_, scenario_);
}

NavWorld::~NavWorld() = default;

Eigen::Vector2d NavWorld::Centre(core::Cell cell) const {
  return {frame_.origin_x + (cell.col + 0.5) * frame_.cell_size,
          frame_.origin_y + (cell.row + 0.5) * frame_.cell_size};
}

std::optional<core::Cell> NavWorld::CellAt(const Eigen::Vector2d& xy) const {
  return frame_.CellAt(xy.x(), xy.y());
}

mapping::Box NavWorld::CellObstacle(core::Cell cell,
                                    const core::Grid<uint8_t>& blocked) const {
  const double s = frame_.cell_size;
  mapping::Box box;
  box.min = {frame_.origin_x + cell.col * s, frame_.origin_y + cell.row * s,
             0.0};
  box.max = box.min + Eigen::Vector3d(s, s, scenario_.obstacle_height);
  // Faces towards free cells stand kObstacleInset inside the cell.
  const auto free = [&](int dr, int dc) {
    const core::Cell n{cell.row + dr, cell.col + dc};
    return blocked.Contains(n) && !blocked.at(n);
  };
  if (free(0, -1)) box.min.x() += kObstacleInset;
  if (free(0, 1)) box.max.x() -= kObstacleInset;
  if (free(-1, 0)) box.min.y() += kObstacleInset;
  if (free(1, 0)) box.max.y() -= kObstacleInset;
  return box;
}

std::optional<mapping::OmEvent> NavWorld::Scan() {
  ++scans_;
  mapping::Scan scan;
  {
    ScopedTimer timer(timings_.sensing_ms);
    const mapping::Pose2 pose{position_.x(), position_.y(), 0.0};
    // The truth's ranges from a place do not change until an event does:
    // kept (learners scan from cell centres, again and again); the noise is
    // drawn anew.
    const long beams = scenario_.lidar.beams;
    const long places = static_cast<long>(true_ranges_.size()) + 1;
    if (places * beams > kMaxKeptBeams || places > kMaxKeptPlaces) {
      true_ranges_.clear();
    }
    auto [kept, is_new] = true_ranges_.try_emplace({pose.x, pose.y});
    if (is_new) {
      kept->second =
          mapping::LidarTrueRanges(truth_, pose, 0.0, scenario_.lidar);
    }
    scan = mapping::LidarScanFromRanges(kept->second, pose, 0.0,
                                        scenario_.lidar, rng_);
  }
  ScopedTimer timer(timings_.mapping_ms);
  const mapping::VoxelChanges changes = belief_.Insert(scan);
  for (const core::Cell& cell : abstraction_->Update(belief_, changes)) {
    belief_log_.push_back({time_, cell, abstraction_->cells().at(cell)});
  }
  return detector_.Observe(belief_, changes, time_);
}

MoveResult NavWorld::MoveTo(const Eigen::Vector2d& target) {
  MoveResult result;
  bool feasible;
  {
    ScopedTimer timer(timings_.checking_ms);
    feasible = FeasibleOnBelief(position_, target);
  }
  if (!feasible) {
    result.outcome = MoveResult::Outcome::kInfeasible;
    return result;
  }
  const Eigen::Vector2d from = position_;
  const double length = (target - from).norm();
  const int steps =
      std::max(1, static_cast<int>(std::ceil(length / motion_resolution_)));
  double since_scan = 0;
  const auto scan = [&] {
    if (auto event = Scan()) result.events.push_back(*event);
    since_scan = 0;
  };
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d next = from + (target - from) * (double(i) / steps);
    bool collides;
    {
      ScopedTimer timer(timings_.checking_ms);
      collides = !truth_checker_->IsValid(next);
    }
    if (collides) {
      result.outcome = MoveResult::Outcome::kCollision;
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

void NavWorld::ApplyEvents() {
  VOLOHM_THROW_UNLESS(!events_applied_, "the scenario's events were applied");
  events_applied_ = true;
  const core::Grid<uint8_t> after = TrueBlockedCells();
  for (const NavEvent& event : scenario_.events) {
    for (const core::Cell& cell : event.cells) {
      switch (event.kind) {
        case NavEvent::Kind::kBlock:
          truth_.AddBox(CellObstacle(cell, after));
          break;
        case NavEvent::Kind::kUnblock:
          for (const auto& [box_cell, id] : cell_boxes_) {
            if (box_cell == cell) truth_.RemoveBox(id);
          }
          break;
        case NavEvent::Kind::kMoveGoal:
          goal_ = cell;
          break;
      }
    }
  }
  detector_.NoteTrueChange(time_);
  true_ranges_.clear();
}

core::Grid<uint8_t> NavWorld::TrueBlockedCells() const {
  core::Grid<uint8_t> blocked = static_blocked_;
  if (events_applied_) {
    for (const NavEvent& event : scenario_.events) {
      if (event.kind == NavEvent::Kind::kMoveGoal) continue;
      for (const core::Cell& cell : event.cells) {
        blocked.at(cell) = event.kind == NavEvent::Kind::kBlock ? 1 : 0;
      }
    }
  }
  return blocked;
}

}  // namespace volohm::navigation
