// Which Om events detected the world's true change, and which were false
// alarms (DESIGN.md, "Detection"). The scenario's block and unblock events are
// its true changes, each with its cells, all made at one moment. An Om event
// after that moment detects a change when one of its cells turned the way the
// change went (blocked for a block, free for an unblock) on one of the
// change's cells: no smear margin, since NavWorld's obstacle faces stand
// inside their cells (nav_world.h), so range noise does not spill a face into
// a neighbour. The first such event is the change's detection; a later one
// that only sees it again is a repeat. Every other event, before or after the
// change, is a false alarm; a change with no detection by the end of the run
// is missed. A goal that moves changes the task, not the map: the map cannot
// detect it, and it is not counted.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "navigation/run_navigation.h"
#include "navigation/scenario.h"

namespace volohm::navigation {

// The verdicts, as NavEventRecord::verdict names them.
inline constexpr const char* kDetection = "detection";
inline constexpr const char* kRepeat = "repeat";
inline constexpr const char* kFalseAlarm = "false_alarm";

// Sets every event's verdict, type, change and latency, and returns the
// run's detection figures. `change_time` is NaN when the change never came
// (every event is then a false alarm); `scans_before` is how many scans the
// robot made of the static world; `trajectory` says whether the robot came
// within the lidar's range of a changed cell.
NavDetection AttributeEvents(const NavScenario& scenario, double change_time,
                             long scans_before,
                             const std::vector<NavTrajectoryPoint>& trajectory,
                             std::vector<NavEventRecord>& events);

// "[5, 10] [5, 11]": cells as the timeline prints them, at most `limit`
// (then "and N more").
std::string CellList(const std::vector<core::Cell>& cells, size_t limit = 6);

}  // namespace volohm::navigation
