#include "navigation/planner_recovery.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/split.h"
#include "navigation/internal/controller_support.h"
#include "navigation/nav_world.h"

namespace volohm::navigation {
const core::EnumNames<RecoveryBehaviour>& RecoveryBehaviourNames() {
  static const core::EnumNames<RecoveryBehaviour> names = {
      {"clear-around", RecoveryBehaviour::kClearAround},
      {"clear-route", RecoveryBehaviour::kClearRoute},
      {"clear-all", RecoveryBehaviour::kClearAll},
      {"backup", RecoveryBehaviour::kBackUp},
      {"wait", RecoveryBehaviour::kWait}};
  return names;
}

const char* RecoveryBehaviourName(RecoveryBehaviour behaviour) {
  return core::NameOf(behaviour, RecoveryBehaviourNames());
}

std::vector<RecoveryBehaviour> RecoveryOptions::ParseBehaviours(
    const std::string& list) {
  std::vector<RecoveryBehaviour> behaviours;
  if (list == "none") return behaviours;
  for (const std::string& item : core::SplitCommaList(list)) {
    const auto behaviour = core::ValueNamed(item, RecoveryBehaviourNames());
    VOLOHM_THROW_UNLESS(behaviour, "unknown recovery behaviour '"
                                       << item
                                       << "'; expected clear-around, "
                                          "clear-route, clear-all, backup or "
                                          "wait, or none");
    behaviours.push_back(*behaviour);
  }
  return behaviours;
}

std::string RecoveryOptions::BehavioursText() const {
  std::string text;
  for (RecoveryBehaviour b : behaviours) {
    text += (text.empty() ? "" : ",") + std::string(RecoveryBehaviourName(b));
  }
  return text.empty() ? "none" : text;
}

void RecoveryOptions::Validate() const {
  VOLOHM_THROW_UNLESS(tries >= 0,
                      "recovery tries = " << tries << ", expected >= 0");
  VOLOHM_THROW_UNLESS(
      clear_radius >= 0 && std::isfinite(clear_radius),
      "recovery clear_radius = " << clear_radius << " m, expected >= 0");
  VOLOHM_THROW_UNLESS(
      backup_distance >= 0 && std::isfinite(backup_distance),
      "recovery backup_distance = " << backup_distance << " m, expected >= 0");
  VOLOHM_THROW_UNLESS(wait >= 0 && std::isfinite(wait),
                      "recovery wait = " << wait << " s, expected >= 0");
}

NavRecoveryRecord RunRecoveryBehaviour(
    RecoveryBehaviour behaviour, const RecoveryOptions& options,
    const std::vector<Eigen::Vector2d>& last_route,
    const Eigen::Vector2d& came_from, NavWorld& world,
    std::vector<mapping::OmEvent>* events) {
  NavRecoveryRecord record;
  record.time = world.time();
  record.position = world.position();
  record.behaviour = RecoveryBehaviourName(behaviour);
  const double radius = world.scenario().robot_radius;
  switch (behaviour) {
    case RecoveryBehaviour::kClearAround: {
      std::vector<core::Cell> cells;
      const mapping::CellFrame& f = world.frame();
      for (int r = 0; r < f.rows; ++r) {
        for (int c = 0; c < f.cols; ++c) {
          if ((world.Centre({r, c}) - world.position()).norm() <=
              options.clear_radius) {
            cells.push_back({r, c});
          }
        }
      }
      record.voxels_forgotten = world.Forget(cells, 0.0);
      break;
    }
    case RecoveryBehaviour::kClearRoute:
      record.voxels_forgotten =
          world.Forget(internal::CellsAlong(last_route, world), radius);
      break;
    case RecoveryBehaviour::kClearAll:
      record.voxels_forgotten = world.ForgetAll();
      break;
    case RecoveryBehaviour::kBackUp: {
      const Eigen::Vector2d back = came_from - world.position();
      if (back.norm() > 1e-9 && options.backup_distance > 0) {
        const MoveResult move = world.MoveTo(
            world.position() +
            back.normalized() * std::min(options.backup_distance, back.norm()));
        events->insert(events->end(), move.events.begin(), move.events.end());
      }
      break;
    }
    case RecoveryBehaviour::kWait:
      world.Wait(options.wait);
      break;
  }
  if (auto event = world.Scan()) events->push_back(*event);
  return record;
}

}  // namespace volohm::navigation
