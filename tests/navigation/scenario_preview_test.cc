#include "navigation/scenario_preview.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "navigation/builtin_scenarios.h"

namespace volohm::navigation {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kData = VOLOHM_SHARED_DATA;

// The warehouse's pallet cuts the central aisle: 13 m before, 19 m after
// (the README's figures), and the text shows both routes.
TEST(ScenarioPreview, ShowsTheRoutesBeforeAndAfterTheEvents) {
  const ScenarioPreview p =
      PreviewScenario(BuiltinScenario("warehouse", kData), 0, 1, 2);
  ASSERT_TRUE(p.route_before.found);
  ASSERT_TRUE(p.route_after.found);
  EXPECT_DOUBLE_EQ(p.route_before.length, 13);
  EXPECT_DOUBLE_EQ(p.route_after.length, 19);
  EXPECT_EQ(p.truth_before.at({5, 10}), 0);
  EXPECT_EQ(p.truth_after.at({5, 10}), 1);
  EXPECT_EQ(p.episodes, 300);
  EXPECT_EQ(p.max_learner_decisions, (400 + 300) * 100);
  EXPECT_GT(p.scan_ms, 0);
  EXPECT_GT(p.motion_ms, 0);
  const std::string text = FormatScenarioPreview(p);
  EXPECT_THAT(text, HasSubstr("before the events: shortest route 13.00 m, 13 "
                              "subgoals"));
  EXPECT_THAT(text, HasSubstr("after the events: shortest route 19.00 m"));
  // Row 5 of the picture before: the pallet's cells marked on the route.
  EXPECT_THAT(text, HasSubstr("  .######.##xx##.######.\n"));
  EXPECT_THAT(text, HasSubstr("  ..........S...........\n"));
}

TEST(ScenarioPreview, SaysWhenTheEventsCutEveryRoute) {
  NavScenario s =
      GridNavScenario("cut", "", {"...", "...", "..."}, {0, 0}, {2, 2}, {});
  s.events = {{NavEvent::Kind::kBlock, {{1, 0}, {1, 1}, {1, 2}}, 0}};
  const ScenarioPreview p = PreviewScenario(s, 5, 1, 1);
  EXPECT_TRUE(p.route_before.found);
  EXPECT_FALSE(p.route_after.found);
  EXPECT_THAT(FormatScenarioPreview(p),
              HasSubstr("after the events: NO ROUTE from start to goal"));
}

// A scenario that cannot succeed is refused before it runs, unless it says
// it expects no recovery; one with no route at all is always refused.
TEST(RequireFeasible, RefusesEventsThatCutTheGoalOff) {
  NavScenario s =
      GridNavScenario("walled", "", {"...", "...", "..."}, {0, 0}, {2, 2}, {});
  s.events = {{NavEvent::Kind::kBlock, {{1, 0}, {1, 1}, {1, 2}}, 0}};
  EXPECT_THAT([&] { RequireFeasible(s); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "scenario 'walled': after its events (block [1, 0] [1, 1] "
                  "[1, 2]) no route leads from the start [0, 0] to the goal "
                  "[2, 2] on the true cells")));
  s.expect_recovery = false;
  EXPECT_NO_THROW(RequireFeasible(s));
  NavScenario shut =
      GridNavScenario("shut", "", {"...", "###", "..."}, {0, 0}, {2, 2}, {});
  shut.expect_recovery = false;
  EXPECT_THAT([&] { RequireFeasible(shut); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("no route leads from the start [0, 0] to the goal "
                            "[2, 2] on the true cells (as a robot of radius")));
  for (const std::string& name : BuiltinScenarioNames()) {
    if (name == "geb079") continue;  // octree: covered by the CLI tests
    EXPECT_NO_THROW(RequireFeasible(BuiltinScenario(name, kData))) << name;
  }
}

TEST(ScenarioPreview, TakesTheNewGoalOfAMoveGoalEvent) {
  NavScenario s =
      GridNavScenario("move", "", {"....", "...."}, {0, 0}, {0, 3}, {});
  s.events = {{NavEvent::Kind::kMoveGoal, {{1, 1}}, 0}};
  const ScenarioPreview p = PreviewScenario(s, 5, 1, 1);
  EXPECT_EQ(p.goal_after, (core::Cell{1, 1}));
  EXPECT_DOUBLE_EQ(p.route_after.length, 2);
}

}  // namespace
}  // namespace volohm::navigation
