#include "navigation/scenario_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "navigation/builtin_scenarios.h"

namespace volohm::navigation {
namespace {

const std::string kData = VOLOHM_SHARED_DATA;

// Every field ParseScenario reads, compared one by one.
void ExpectSameScenario(const NavScenario& a, const NavScenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.grid, b.grid);
  for (const auto& [x, y] : {std::pair{a.octree, b.octree}, {a.map, b.map}}) {
    ASSERT_EQ(x.empty(), y.empty());
    if (x.empty()) continue;
    EXPECT_EQ(std::filesystem::absolute(x).lexically_normal(),
              std::filesystem::absolute(y).lexically_normal());
  }
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.cols, b.cols);
  EXPECT_EQ(a.cell_size, b.cell_size);
  EXPECT_EQ(a.obstacle_height, b.obstacle_height);
  EXPECT_EQ(a.voxel_size, b.voxel_size);
  EXPECT_EQ(a.robot_radius, b.robot_radius);
  EXPECT_EQ(a.z_min, b.z_min);
  EXPECT_EQ(a.z_max, b.z_max);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.lidar.beams, b.lidar.beams);
  EXPECT_EQ(a.lidar.field_of_view, b.lidar.field_of_view);
  EXPECT_EQ(a.lidar.max_range, b.lidar.max_range);
  EXPECT_EQ(a.lidar.mount_height, b.lidar.mount_height);
  EXPECT_EQ(a.lidar.range_noise_sd, b.lidar.range_noise_sd);
  EXPECT_EQ(a.lidar.dropout, b.lidar.dropout);
  EXPECT_EQ(a.scan_spacing, b.scan_spacing);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_EQ(a.events[i].cells, b.events[i].cells);
  }
  EXPECT_EQ(a.timing.min_episodes, b.timing.min_episodes);
  EXPECT_EQ(a.timing.max_episodes, b.timing.max_episodes);
  EXPECT_EQ(a.timing.mastery_streak, b.timing.mastery_streak);
  EXPECT_EQ(a.timing.route_fraction, b.timing.route_fraction);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.eight_connected, b.eight_connected);
  EXPECT_EQ(a.expect_recovery, b.expect_recovery);
}

class PrintedBuiltin : public ::testing::TestWithParam<std::string> {};

TEST_P(PrintedBuiltin, ReadsBackToTheSameScenario) {
  const NavScenario builtin = BuiltinScenario(GetParam(), kData);
  const std::string text = FormatScenario(builtin);
  const NavScenario read = ParseScenario(text, "/elsewhere/printed.yaml");
  ExpectSameScenario(read, builtin);
  EXPECT_EQ(FormatScenario(read), text);
}

INSTANTIATE_TEST_SUITE_P(EveryBuiltin, PrintedBuiltin,
                         ::testing::ValuesIn(BuiltinScenarioNames()),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

// The examples' worlds (a grid, an octree, a Moving AI map, a map_server
// map) read back the same from anywhere.
TEST(FormatScenario, RoundTripsEveryExample) {
  for (const auto& entry :
       std::filesystem::directory_iterator(VOLOHM_EXAMPLES)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const NavScenario example = LoadScenarioFile(entry.path().string());
    const std::string text = FormatScenario(example);
    const NavScenario read = ParseScenario(text, "/elsewhere/printed.yaml");
    ExpectSameScenario(read, example);
    EXPECT_EQ(FormatScenario(read), text);
  }
}

TEST(FormatScenario, QuotesNamesAndWritesMoveGoalEvents) {
  NavScenario s = BuiltinScenario("frozenlake4x4", kData);
  s.name = "a \"quoted\" name";
  s.events = {{NavEvent::Kind::kMoveGoal, {{0, 3}}, 0}};
  const NavScenario read = ParseScenario(FormatScenario(s), "x.yaml");
  EXPECT_EQ(read.name, s.name);
  ASSERT_EQ(read.events.size(), 1u);
  EXPECT_EQ(read.events[0].kind, NavEvent::Kind::kMoveGoal);
}

}  // namespace
}  // namespace volohm::navigation
