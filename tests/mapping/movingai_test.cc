#include "mapping/movingai.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/check.h"
#include "core/text_file.h"

namespace volohm::mapping {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kData = std::string(VOLOHM_SHARED_DATA) + "/movingai/";

struct Benchmark {
  const char* map;
  const char* scen;
  int width, height;
  int problems;
};

void PrintTo(const Benchmark& b, std::ostream* os) { *os << b.map; }

class MovingAiBenchmarks : public ::testing::TestWithParam<Benchmark> {};

TEST_P(MovingAiBenchmarks, LoadWithTheirSizesAndEveryScenarioLine) {
  const Benchmark& b = GetParam();
  const MovingAiMap map = LoadMovingAiMap(kData + b.map);
  EXPECT_EQ(map.type, "octile");
  EXPECT_EQ(map.width(), b.width);
  EXPECT_EQ(map.height(), b.height);
  const auto problems = LoadMovingAiScenario(kData + b.scen);
  EXPECT_EQ(static_cast<int>(problems.size()), b.problems);
  EXPECT_NO_THROW(CheckScenarioAgainstMap(problems, map, b.scen));
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, MovingAiBenchmarks,
    ::testing::Values(
        Benchmark{"dao/arena.map", "dao/arena.map.scen", 49, 49, 130},
        Benchmark{"maze/maze512-1-0.map", "maze/maze512-1-0.map.scen", 512, 512,
                  12120},
        Benchmark{"random/random512-10-0.map", "random/random512-10-0.map.scen",
                  512, 512, 1780},
        Benchmark{"room/8room_000.map", "room/8room_000.map.scen", 512, 512,
                  2140},
        Benchmark{"street/Berlin_0_512.map", "street/Berlin_0_512.map.scen",
                  512, 512, 1870},
        Benchmark{"mapf/random-32-32-20.map",
                  "mapf/random-32-32-20-random-1.scen", 32, 32, 409}));

// Issue 21: the header's size was allocated before any row was read.
TEST(MovingAiMap, AClaimedSizeNeedsItsRowsBeforeAnyAllocation) {
  EXPECT_THAT(
      [] {
        ParseMovingAiMap(
            "type octile\nheight 100000\nwidth 100000\nmap\n.\n.\n.\n", "m");
      },
      ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr(
          "m: the map has 3 rows; the header declares height 100000")));
}

TEST(MovingAiScenario, ReadsBothVersionsAndSeparators) {
  const auto a = ParseMovingAiScenario(
      "version 1.0\n3 m.map 4 4 0 1 2 3 2.41421356\n", "a");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].bucket, 3);
  EXPECT_EQ(a[0].goal_y, 3);
  EXPECT_DOUBLE_EQ(a[0].optimal_length, 2.41421356);
  EXPECT_EQ(a[0].line, 2);
  const auto b = ParseMovingAiScenario(
      "version 1\r\n0\tm.map\t4\t4\t0\t1\t2\t3\t2.5\r\n\n", "b");
  EXPECT_EQ(b.size(), 1u);
}

TEST(MovingAiScenario, RejectsBadLinesNamingThem) {
  EXPECT_THAT([] { ParseMovingAiScenario("version 2\n", "s.scen"); },
              ThrowsMessage<core::InputError>(HasSubstr("s.scen:1:")));
  EXPECT_THAT(
      [] { ParseMovingAiScenario("version 1\n0 m.map 4 4 0 1 2\n", "s.scen"); },
      ThrowsMessage<core::InputError>(
          HasSubstr("s.scen:2: '0 m.map 4 4 0 1 2' is "
                    "not a problem line")));
  EXPECT_THAT(
      [] {
        ParseMovingAiScenario("version 1\n0 m.map 4 4 0 1 2 3 -1\n", "s.scen");
      },
      ThrowsMessage<core::InputError>(HasSubstr("optimal length >= 0")));
}

TEST(MovingAiScenario, RejectsProblemsForAnotherMap) {
  const MovingAiMap map =
      ParseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n", "m");
  const auto wrong_size =
      ParseMovingAiScenario("version 1\n0 m 4 2 0 0 2 1 2\n", "s.scen");
  EXPECT_THAT([&] { CheckScenarioAgainstMap(wrong_size, map, "s.scen"); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "s.scen:2: the problem is for a 4x2 map; the map is 3x2")));
  const auto blocked =
      ParseMovingAiScenario("version 1\n0 m 3 2 1 1 2 1 2\n", "s.scen");
  EXPECT_THAT([&] { CheckScenarioAgainstMap(blocked, map, "s.scen"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("start (1, 1) is outside the map or "
                            "blocked")));
}

TEST(MovingAiMap, TerrainRules) {
  const MovingAiMap map =
      ParseMovingAiMap("type octile\nheight 1\nwidth 7\nmap\n.G@OTSW\n", "m");
  EXPECT_TRUE(map.Passable(0, 0));
  EXPECT_TRUE(map.Passable(1, 0));
  for (int x = 2; x <= 4; ++x) EXPECT_FALSE(map.Passable(x, 0));
  EXPECT_TRUE(map.Passable(5, 0));
  EXPECT_FALSE(map.Passable(6, 0));
  EXPECT_TRUE(map.Passable(6, 0, {true, true}));
  EXPECT_FALSE(map.Passable(7, 0));
  EXPECT_EQ(map.Blocked().at({0, 2}), 1);
}

TEST(MovingAiMap, RejectsCorruptFilesNamingTheLine) {
  EXPECT_THAT(
      [] {
        ParseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n..\n",
                         "m.map");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("m.map:6: row has 2 cells; expected "
                    "width 3")));
  EXPECT_THAT(
      [] {
        ParseMovingAiMap("type octile\nheight 2\nwidth 3\nmap\n...\n", "m.map");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("the map has 1 rows; the header "
                    "declares height 2")));
  EXPECT_THAT(
      [] {
        ParseMovingAiMap("type octile\nheight 1\nwidth 3\nmap\n.x.\n", "m.map");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("m.map:5: unknown map character 'x'")));
  EXPECT_THAT(
      [] {
        ParseMovingAiMap("type octile\nheight -4\nwidth 3\nmap\n", "m.map");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("m.map:2: 'height -4' is not a valid "
                    "header")));
  EXPECT_THAT([] { ParseMovingAiMap("type octile\n", "m.map"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("expected the 4 header lines")));
  EXPECT_THAT([] { LoadMovingAiMap("/nonexistent.map"); },
              ThrowsMessage<core::InputError>(
                  HasSubstr("/nonexistent.map: cannot open")));
}

}  // namespace
}  // namespace volohm::mapping
