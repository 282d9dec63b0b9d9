// End-to-end: `volohm plan` on a Moving AI scenario, a grid with points and
// an octree, OMPL's benchmark log, and its messages on bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/text_file.h"
#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;

const std::string kData = VOLOHM_SHARED_DATA;
const std::string kArena = kData + "/movingai/dao/arena.map";

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("volohm_plan_e2e_" + std::to_string(getpid()) + "_" + name))
      .string();
}

std::vector<std::vector<std::string>> ReadCsv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(volohm::core::ReadTextFile(path, "csv"));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream fields_in(line);
    std::string field;
    while (std::getline(fields_in, field, ',')) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

TEST(PlanCli, AStarOnAScenarioReproducesItsOptima) {
  const std::string out = Temp("astar");
  const CommandRun run = Volohm("plan --scen " + kArena +
                                ".scen --problems 12 --planner astar --quiet "
                                "--out " +
                                out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("12/12"));
  const auto rows = ReadCsv(out + "/results.csv");
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"id", "start_x", "start_y",
                                               "goal_x", "goal_y", "optimal",
                                               "length", "status", "plan_ms"}));
  for (size_t i = 1; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i][7], "exact");
    EXPECT_NEAR(std::stod(rows[i][6]), std::stod(rows[i][5]), 1e-7);
  }
  for (const char* file : {"summary.json", "report.md", "paths.png"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
  std::filesystem::remove_all(out);
}

TEST(PlanCli, RrtConnectOnGridPointsWritesTheSummary) {
  const std::string out = Temp("rrt");
  const CommandRun run = Volohm("plan --map " + kArena +
                                " --start 3,3 --goal 45,44 --seed 5 --quiet "
                                "--out " +
                                out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto summary = nlohmann::json::parse(
      volohm::core::ReadTextFile(out + "/summary.json", "summary"));
  EXPECT_EQ(summary["units"], "cells");
  EXPECT_EQ(summary["config"]["seed"], 5);
  const auto& rrt = summary["planners"]["rrtconnect"];
  EXPECT_EQ(rrt["solved"], 1);
  EXPECT_TRUE(rrt["repeatable"]);
  // Any-angle paths can beat the octile optimum, but not by more than the
  // octile metric overestimates a straight line (8%).
  EXPECT_GT(rrt["median_length_ratio"].get<double>(), 0.92);
  std::filesystem::remove_all(out);
}

TEST(PlanCli, PlansOnTheGeb079OctreeAndWritesTheBenchmarkLog) {
  const std::string out = Temp("geb");
  const CommandRun run =
      Volohm("plan --map " + kData +
             "/octomap/geb079.bt --start 4.5,-0.2 --goal 20,0 --z-min 0.2 "
             "--z-max 1.5 --planner rrtconnect,astar --time-limit 0.1 "
             "--benchmark 2 --quiet --out " +
             out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("lengths in m"));
  const auto rows = ReadCsv(out + "/results.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].back(), "planner");
  EXPECT_EQ(rows[1][7], "exact");
  const std::string log =
      volohm::core::ReadTextFile(out + "/benchmark.log", "log");
  EXPECT_THAT(log, HasSubstr("Experiment volohm plan"));
  EXPECT_THAT(log, HasSubstr("geometric_RRTConnect"));
  std::filesystem::remove_all(out);
}

TEST(PlanCli, AStartInsideAnObstacleIsAStatusNotAFailure) {
  const CommandRun run =
      Volohm("plan --map " + kArena + " --start 0,0 --goal 20,20 --quiet");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("invalid_start"));
}

struct BadPlan {
  const char* args;
  const char* message;
};

class PlanCliRejects : public ::testing::TestWithParam<BadPlan> {};

TEST_P(PlanCliRejects, WithExitTwoAndAMessage) {
  const CommandRun run = Volohm(std::string("plan ") + GetParam().args);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, PlanCliRejects,
    ::testing::Values(
        BadPlan{"--map 4x4 --start 1 --goal 2,2",
                "--start '1': expected X,Y (two numbers)"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --planner rrt",
                "unknown planner 'rrt'; expected one of: astar"},
        BadPlan{"--map 4x4", "expected either --start and --goal, or --scen"},
        BadPlan{"--map 4x4 --start 0,0", "--start and --goal go together"},
        BadPlan{"--map /nonexistent/x.map --start 0,0 --goal 1,1",
                "/nonexistent/x.map"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --space se3",
                "unknown state space 'se3'; expected r2 or se2"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --robot-radius 0",
                "robot radius = 0 m, expected [0.001, 1000] metres"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --planner astar "
                "--benchmark 2 --out /tmp/volohm_plan_never",
                "--benchmark needs an OMPL planner"},
        // Issue 21's reproducers: each hung, crashed or surfaced OMPL's words.
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --robot-radius 1e-9",
                "robot radius = 1e-09 m, expected [0.001, 1000] metres"},
        BadPlan{
            "--map 4x4 --start 0,0 --goal 3,3 --z-max 1e18",
            "1e+18 m high, reaches 4 m from the origin and spans [0, 1e+18] m "
            "in height; an octree of 1 "
            "m voxels holds only (-32768, 32768) m"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --cell-size 1e18",
                "is outside [0.0001, 1000] m"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --motion-resolution 8",
                "motion resolution = 8 m is longer than the map's diagonal"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --z-min ''",
                "--z-min: '': expected a number"},
        BadPlan{"--map 4x4 --start 0,0 --goal 3,3 --seed -1",
                "--seed: '-1': expected an integer >= 0"}));

}  // namespace
