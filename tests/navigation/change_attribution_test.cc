#include "navigation/change_attribution.h"

#include <gtest/gtest.h>

#include <cmath>

namespace volohm::navigation {
namespace {

// A 10 x 10 room of 1 m cells whose change blocks [5, 5] and [5, 6] at
// t = 100 s.
NavScenario Room() {
  NavScenario s;
  s.rows = s.cols = 10;
  s.cell_size = 1.0;
  s.lidar.max_range = 4.0;
  s.events = {{NavEvent::Kind::kBlock, {{5, 5}, {5, 6}}, 0}};
  return s;
}

NavEventRecord Event(double t, std::vector<core::Cell> cells,
                     bool blocked = true) {
  NavEventRecord e;
  e.source = "map";
  e.detected_time = t;
  e.cells = cells;
  e.turned_blocked.assign(cells.size(), blocked);
  return e;
}

// The robot stood at `x`, y = 5.5 from t = 100 s on.
std::vector<NavTrajectoryPoint> StoodAt(double x) {
  return {{100.0, {x, 5.5}, -1}, {200.0, {x, 5.5}, -1}};
}

TEST(AttributeEvents, TheFirstEventOnTheChangedCellsDetectsIt) {
  std::vector<NavEventRecord> events = {Event(106, {{5, 6}}),
                                        Event(110, {{5, 5}})};
  const NavDetection d = AttributeEvents(Room(), 100, 40, StoodAt(2.5), events);
  EXPECT_EQ(d.changes, 1);
  EXPECT_EQ(d.detected, 1);
  EXPECT_EQ(d.missed(), 0);
  EXPECT_DOUBLE_EQ(d.latency, 6);
  EXPECT_EQ(d.repeats, 1);
  EXPECT_EQ(d.false_alarms_before + d.false_alarms_after, 0);
  EXPECT_EQ(d.scans_before, 40);
  EXPECT_TRUE(d.in_range);
  EXPECT_EQ(events[0].verdict, kDetection);
  EXPECT_EQ(events[0].type, "block");
  EXPECT_EQ(events[0].change, 0);
  EXPECT_DOUBLE_EQ(events[0].latency, 6);
  EXPECT_EQ(events[1].verdict, kRepeat);
  EXPECT_TRUE(std::isnan(events[1].latency));
}

// A shelf that was always there, seen late after the change, is a false
// alarm, as is every event before the change.
TEST(AttributeEvents, AStaticFaceSeenLateIsAFalseAlarm) {
  std::vector<NavEventRecord> events = {
      Event(50, {{2, 2}}), Event(106, {{5, 6}}), Event(190, {{5, 8}})};
  const NavDetection d = AttributeEvents(Room(), 100, 40, StoodAt(2.5), events);
  EXPECT_EQ(d.detected, 1);
  EXPECT_EQ(d.false_alarms_before, 1);
  EXPECT_EQ(d.false_alarms_after, 1);
  EXPECT_EQ(events[0].verdict, kFalseAlarm);
  EXPECT_TRUE(std::isnan(events[0].true_time));
  EXPECT_EQ(events[2].verdict, kFalseAlarm);
  EXPECT_EQ(events[2].type, "false_alarm");
  EXPECT_EQ(events[2].true_time, 100);
}

// A change nobody saw is missed; whether the robot came within the lidar's
// range of it is said. A cell turning free on a blocked cell is not seeing
// a block.
TEST(AttributeEvents, AChangeNeverSeenIsMissed) {
  std::vector<NavEventRecord> events = {Event(120, {{5, 5}}, false)};
  NavDetection d = AttributeEvents(Room(), 100, 40, StoodAt(0.5), events);
  EXPECT_EQ(d.detected, 0);
  EXPECT_EQ(d.missed(), 1);
  EXPECT_TRUE(std::isnan(d.latency));
  EXPECT_EQ(d.false_alarms_after, 1);
  EXPECT_FALSE(d.in_range);  // 5 m from [5, 5]'s centre, 4 m range
  events.clear();
  d = AttributeEvents(Room(), 100, 40, StoodAt(2.5), events);
  EXPECT_EQ(d.missed(), 1);
  EXPECT_TRUE(d.in_range);
}

TEST(AttributeEvents, WithoutAChangeEveryEventIsAFalseAlarm) {
  std::vector<NavEventRecord> events = {Event(106, {{5, 6}})};
  const NavDetection d = AttributeEvents(Room(), NAN, 40, StoodAt(2.5), events);
  EXPECT_EQ(d.changes, 0);
  EXPECT_EQ(d.false_alarms_before, 1);
  EXPECT_EQ(events[0].verdict, kFalseAlarm);
}

// A moved goal changes the task, not the map: nothing to detect.
TEST(AttributeEvents, AMovedGoalIsNotAMapChange) {
  NavScenario s = Room();
  s.events = {{NavEvent::Kind::kMoveGoal, {{1, 1}}, 0}};
  std::vector<NavEventRecord> events;
  const NavDetection d = AttributeEvents(s, 100, 40, StoodAt(2.5), events);
  EXPECT_EQ(d.changes, 0);
  EXPECT_EQ(d.missed(), 0);
}

TEST(CellList, ListsAtMostTheLimit) {
  EXPECT_EQ(CellList({{5, 10}, {5, 11}}), "[5, 10] [5, 11]");
  EXPECT_EQ(CellList({{1, 1}, {1, 2}, {1, 3}}, 2), "[1, 1] [1, 2] and 1 more");
}

}  // namespace
}  // namespace volohm::navigation
