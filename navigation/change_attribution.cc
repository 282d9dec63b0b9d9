#include "navigation/change_attribution.h"

#include <algorithm>
#include <cmath>

namespace volohm::navigation {
namespace {

// Whether `event` saw the true change `change` happen: one of its cells
// turned the change's way on one of the change's cells.
bool Sees(const NavEventRecord& event, const NavEvent& change) {
  const bool blocked = change.kind == NavEvent::Kind::kBlock;
  for (size_t i = 0; i < event.cells.size(); ++i) {
    if ((event.turned_blocked[i] != 0) != blocked) continue;
    if (std::find(change.cells.begin(), change.cells.end(), event.cells[i]) !=
        change.cells.end()) {
      return true;
    }
  }
  return false;
}

bool IsMapChange(const NavEvent& e) {
  return e.kind == NavEvent::Kind::kBlock || e.kind == NavEvent::Kind::kUnblock;
}

// Whether the robot, after the change, came within the lidar's range of a
// point of a changed cell.
bool CameInRange(const NavScenario& s, double change_time,
                 const std::vector<NavTrajectoryPoint>& trajectory) {
  const double reach = s.lidar.max_range + s.cell_size * std::sqrt(0.5);
  for (const NavTrajectoryPoint& p : trajectory) {
    if (p.time < change_time) continue;
    for (const NavEvent& e : s.events) {
      if (!IsMapChange(e)) continue;
      for (const core::Cell& c : e.cells) {
        const Eigen::Vector2d centre =
            s.origin + Eigen::Vector2d(c.col + 0.5, c.row + 0.5) * s.cell_size;
        if ((p.position - centre).norm() <= reach) return true;
      }
    }
  }
  return false;
}

}  // namespace

NavDetection AttributeEvents(const NavScenario& scenario, double change_time,
                             long scans_before,
                             const std::vector<NavTrajectoryPoint>& trajectory,
                             std::vector<NavEventRecord>& events) {
  NavDetection d;
  d.scans_before = scans_before;
  const bool changed = std::isfinite(change_time);
  std::vector<bool> detected(scenario.events.size(), false);
  if (changed) {
    for (const NavEvent& e : scenario.events) d.changes += IsMapChange(e);
    d.in_range =
        d.changes > 0 && CameInRange(scenario, change_time, trajectory);
  }
  for (NavEventRecord& event : events) {
    event.verdict = kFalseAlarm;
    event.type = kFalseAlarm;
    event.change = -1;
    event.latency = NAN;
    event.true_time = NAN;
    if (!changed || event.detected_time < change_time) {
      ++d.false_alarms_before;
      continue;
    }
    event.true_time = change_time;
    for (size_t k = 0; k < scenario.events.size(); ++k) {
      const NavEvent& change = scenario.events[k];
      if (!IsMapChange(change) || !Sees(event, change)) continue;
      if (event.change < 0) {
        event.change = static_cast<int>(k);
        event.type = NavEventKindName(change.kind);
        event.verdict = kRepeat;
      }
      if (!detected[k]) {
        detected[k] = true;
        ++d.detected;
        event.change = static_cast<int>(k);
        event.type = NavEventKindName(change.kind);
        event.verdict = kDetection;
        event.latency = event.detected_time - change_time;
        if (std::isnan(d.latency)) d.latency = event.latency;
      }
    }
    if (event.verdict == kFalseAlarm) ++d.false_alarms_after;
    if (event.verdict == kRepeat) ++d.repeats;
    if (event.verdict != kFalseAlarm) ++d.true_events;
  }
  return d;
}

std::string CellList(const std::vector<core::Cell>& cells, size_t limit) {
  std::string text;
  for (size_t i = 0; i < cells.size() && i < limit; ++i) {
    text += (i == 0 ? "" : " ") + core::CellText(cells[i]);
  }
  if (cells.size() > limit) {
    text += " and " + std::to_string(cells.size() - limit) + " more";
  }
  return text;
}

}  // namespace volohm::navigation
