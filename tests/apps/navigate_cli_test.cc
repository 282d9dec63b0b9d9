// End-to-end: `volohm navigate` on the lifted lake and the warehouse, its
// outputs and their determinism, the built-in list, --config, and its
// messages on bad scenario and config files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/text_file.h"
#include "tests/apps/bounded_process.h"
#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using volohm::testing::BoundedRun;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;
using volohm::testing::VolohmBounded;

const std::string kData = VOLOHM_SHARED_DATA;

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("volohm_navigate_e2e_" + std::to_string(getpid()) + "_" + name))
      .string();
}

nlohmann::json Summary(const std::string& dir) {
  return nlohmann::json::parse(
      volohm::core::ReadTextFile(dir + "/summary.json", "summary"));
}

TEST(NavigateCli, ListsTheBuiltins) {
  const CommandRun run = Volohm("navigate --list --data-dir " + kData);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* name : {"frozenlake4x4", "frozenlake8x8", "blocking-maze",
                           "shortcut-maze", "warehouse", "geb079"}) {
    EXPECT_THAT(run.output, HasSubstr(std::string("builtin:") + name + "  "));
  }
}

TEST(NavigateCli, ListsTheFlightBuiltinsAndRefusesDStarLite) {
  const CommandRun list = Volohm("navigate --list --data-dir " + kData);
  EXPECT_THAT(list.output,
              HasSubstr("builtin:drone-forest  3x10x10  (flight)"));
  EXPECT_THAT(list.output, HasSubstr("builtin:drone-warehouse  4x12x20"));
  EXPECT_THAT(list.output, HasSubstr("builtin:geb079-3d  3x3x27  (flight)"));
  const CommandRun dstar =
      Volohm("navigate --scenario builtin:drone-warehouse --controllers dstar");
  EXPECT_EQ(dstar.exit_code, 2) << dstar.output;
  EXPECT_THAT(dstar.output, HasSubstr("controller 'dstar' on flight scenario "
                                      "'drone-warehouse': D* Lite repairs"));
}

// A built-in flight printed as a file reads back as the same scenario, and
// the dry run shows it with its optima before and after the fallen trunk.
TEST(NavigateCli, PrintsAndDryRunsAFlightScenario) {
  const CommandRun printed =
      Volohm("navigate --scenario builtin:drone-forest --print-scenario");
  ASSERT_EQ(printed.exit_code, 0) << printed.output;
  EXPECT_THAT(printed.output, HasSubstr("  forest:  # vertical trunks"));
  const std::string file = Temp("printed_forest.yaml");
  std::ofstream(file) << printed.output;
  const CommandRun again =
      Volohm("navigate --scenario " + file + " --print-scenario");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output, printed.output);
  const CommandRun dry = Volohm("navigate --scenario " + file + " --dry-run");
  ASSERT_EQ(dry.exit_code, 0) << dry.output;
  EXPECT_THAT(dry.output, HasSubstr("scenario drone-forest (" + file +
                                    "): valid (flight)"));
  EXPECT_THAT(dry.output, HasSubstr("before the events: "));
  EXPECT_THAT(dry.output, HasSubstr("fewest subgoals 11, shortest flight "
                                    "13.66 m"));
  EXPECT_THAT(dry.output, HasSubstr("fewest subgoals 13, shortest flight "
                                    "13.93 m"));
  EXPECT_THAT(dry.output, HasSubstr("each learner at most 70000 subgoals"));
  std::filesystem::remove(file);
}

// The hall with its wall raised to the ceiling: navigate refuses to fly it,
// naming the event, and the dry run says why (and no longer once the file
// says expect_recovery: false).
TEST(NavigateCli, RefusesAFlightWhoseEventsCutTheGoalOff) {
  std::ifstream in(std::string(VOLOHM_TEST_DATA) + "/flight_hall.yaml");
  std::stringstream hall;
  hall << in.rdbuf();
  std::string text = hall.str();
  const std::string wall = "[2.95, 3.0, 2.0]]";
  ASSERT_NE(text.find(wall), std::string::npos);
  text.replace(text.find(wall), wall.size(), "[2.95, 3.0, 3.5]]");
  const std::string file = Temp("walled_hall.yaml");
  std::ofstream(file) << text;
  const CommandRun refused = Volohm("navigate --quiet --scenario " + file);
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_THAT(refused.output,
              HasSubstr("scenario 'hall': after its events (block (2.050, "
                        "0.000, 0.000) to (2.950, 3.000, 3.500)) no route of "
                        "cubes leads"));
  const CommandRun dry = Volohm("navigate --scenario " + file + " --dry-run");
  ASSERT_EQ(dry.exit_code, 0) << dry.output;
  EXPECT_THAT(dry.output, HasSubstr("after the events: "));
  EXPECT_THAT(dry.output, HasSubstr("NO ROUTE of cubes"));
  EXPECT_THAT(dry.output,
              HasSubstr("navigate, compare and tune refuse to fly it: after "
                        "its events (block (2.050, 0.000, 0.000) to (2.950, "
                        "3.000, 3.500)) no route of cubes leads"));
  std::ofstream(file, std::ios::app) << "expect_recovery: false\n";
  const CommandRun allowed =
      Volohm("navigate --scenario " + file + " --dry-run");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_THAT(allowed.output, Not(HasSubstr("refuse to fly it")));
  std::filesystem::remove(file);
}

// A flight scenario file, run from another directory (about 3 s).
TEST(NavigateCli, FliesAFlightScenarioFile) {
  const std::string out = Temp("flight_hall");
  const CommandRun run =
      Volohm("navigate --quiet --scenario " + std::string(VOLOHM_TEST_DATA) +
             "/flight_hall.yaml --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("volohm navigate hall (flight): 3 x 3 x 6 "
                                    "cubes of 1 m"));
  EXPECT_THAT(run.output, HasSubstr("top.png, side.png (the routes after the "
                                    "change: planner blue, learner orange, "
                                    "hybrid green)"));
  const nlohmann::json summary = Summary(out);
  EXPECT_EQ(summary["scenario"]["flight"], true);
  EXPECT_EQ(summary["scenario"]["cubes"], nlohmann::json({3, 3, 6}));
  EXPECT_TRUE(summary["controllers"]["hybrid"]["recovered"].get<bool>());
  std::filesystem::remove_all(out);
}

// The two end-to-end scenarios: the lifted lake and the warehouse
// (about 6 s a run).
class NavigateCliEndToEnd : public ::testing::TestWithParam<const char*> {};

TEST_P(NavigateCliEndToEnd, WritesCompleteDeterministicOutputs) {
  const std::string a = Temp(std::string(GetParam()) + "_a");
  const std::string b = Temp(std::string(GetParam()) + "_b");
  const std::string args = std::string("navigate --scenario builtin:") +
                           GetParam() + " --seed 4 --quiet --out ";
  const CommandRun run = Volohm(args + a);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("detected the block from the map"));
  EXPECT_THAT(run.output, HasSubstr("times count from it"));
  ASSERT_EQ(Volohm(args + b).exit_code, 0);
  nlohmann::json sa = Summary(a), sb = Summary(b);
  for (const char* file :
       {"summary.json", "trajectory.csv", "episodes.csv", "map.png",
        "traces.png", "report.md", "planner_belief_before.bt",
        "planner_belief_after.bt", "learner_belief_after.bt",
        "hybrid_belief_after.bt"}) {
    EXPECT_TRUE(std::filesystem::exists(a + "/" + file)) << file;
  }
  ASSERT_FALSE(sa["events"].empty());
  for (const auto& e : sa["events"]) {
    for (const char* key :
         {"verdict", "type", "source", "true_time", "detected_time",
          "time_from_change", "latency", "cells"}) {
      EXPECT_TRUE(e.contains(key)) << key;
    }
    // From the scans, never from the schedule: after the change, not before.
    EXPECT_EQ(e["source"], "map");
    if (e["type"] != "false_alarm") {
      EXPECT_GE(e["detected_time"].get<double>(), e["true_time"].get<double>());
    }
  }
  for (const char* name : {"planner", "learner", "hybrid"}) {
    const auto& c = sa["controllers"][name];
    for (const char* key :
         {"recovered", "recovery_time", "recovery_episodes", "hazards",
          "collisions", "path_length", "optimal_length", "change_time",
          "goal_distance", "goal_optimum", "detection", "compute_ms"}) {
      EXPECT_TRUE(c.contains(key)) << name << "." << key;
    }
    if (std::string(GetParam()) == "warehouse") {
      // The pallet, detected once by every controller; nothing else raised.
      const auto& d = c["detection"];
      EXPECT_EQ(d["changes"], 1) << name;
      EXPECT_EQ(d["detected"], 1) << name;
      EXPECT_EQ(d["false_alarms_before"], 0) << name;
      EXPECT_EQ(d["false_alarms_after"], 0) << name;
      EXPECT_GT(d["latency"].get<double>(), 0) << name;
      int detections = 0;
      for (const auto& e : sa["events"]) {
        if (e["controller"] != name || e["verdict"] != "detection") continue;
        ++detections;
        EXPECT_EQ(e["latency"], d["latency"]);
        for (const auto& cell : e["cells"]) {
          EXPECT_EQ(cell[0], 5);
          EXPECT_TRUE(cell[1] == 10 || cell[1] == 11) << cell;
        }
      }
      EXPECT_EQ(detections, 1) << name;
    }
    // Everything but the wall-clock time repeats.
    for (const char* timing : {"compute_ms", "profile_ms"}) {
      sa["controllers"][name].erase(timing);
      sb["controllers"][name].erase(timing);
    }
  }
  EXPECT_EQ(sa, sb);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

INSTANTIATE_TEST_SUITE_P(Builtins, NavigateCliEndToEnd,
                         ::testing::Values("frozenlake4x4", "warehouse"),
                         [](const auto& info) {
                           return std::string(info.param);
                         });

// Off a terminal (stderr to a pipe here) a run writes a progress line per
// interval with an ETA, and a last one whose count is the total.
TEST(NavigateCli, WritesProgressLinesOffATerminal) {
  ::setenv("VOLOHM_PROGRESS_SECONDS", "0.2", 1);
  const CommandRun run =
      Volohm("navigate --scenario builtin:frozenlake8x8 --data-dir " + kData);
  ::unsetenv("VOLOHM_PROGRESS_SECONDS");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("elapsed, ETA "));
  const size_t last = run.output.rfind("navigate: ");
  ASSERT_NE(last, std::string::npos) << run.output;
  long done = 0, total = 0;
  ASSERT_EQ(std::sscanf(run.output.c_str() + last, "navigate: %ld/%ld (100%%)",
                        &done, &total),
            2)
      << run.output.substr(last, 80);
  EXPECT_EQ(done, total);
  EXPECT_THAT(run.output.substr(last), HasSubstr("elapsed, done\n"));
  // --quiet silences it.
  ::setenv("VOLOHM_PROGRESS_SECONDS", "0.2", 1);
  const CommandRun quiet = Volohm(
      "navigate --quiet --scenario builtin:frozenlake8x8 --data-dir " + kData);
  ::unsetenv("VOLOHM_PROGRESS_SECONDS");
  EXPECT_THAT(quiet.output, Not(HasSubstr("navigate: ")));
}

// The `config` block of a summary, fed back through --config, repeats the
// run; a flag given beside the file wins.
// Every scenario under examples/ (docs/scenarios.md points users at them)
// loads and runs: the planner through each one's events, the learners too
// where the world is a grid (geb079's pre-training takes minutes).
class ExampleScenarios : public ::testing::TestWithParam<std::string> {};

TEST_P(ExampleScenarios, Run) {
  const std::string file = std::string(VOLOHM_EXAMPLES) + "/" + GetParam();
  // Scanned worlds (an octree, or a ROS map's pixels) take the learners
  // minutes: their planner runs here.
  const std::string text = volohm::core::ReadTextFile(file, "scenario");
  const bool scanned =
      text.find("octree:") != std::string::npos ||
      std::regex_search(text, std::regex("\n  map: .*\\.yaml\n"));
  const CommandRun run =
      Volohm("navigate --quiet --scenario " + file +
             (scanned ? " --controllers planner" : " --episodes 20"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("world changes"));
}

INSTANTIATE_TEST_SUITE_P(
    Examples, ExampleScenarios, ::testing::ValuesIn([] {
      std::vector<std::string> files;
      for (const auto& entry :
           std::filesystem::directory_iterator(VOLOHM_EXAMPLES)) {
        if (entry.path().extension() == ".yaml") {
          files.push_back(entry.path().filename().string());
        }
      }
      std::sort(files.begin(), files.end());
      return files;
    }()),
    [](const auto& info) {
      std::string name = info.param.substr(0, info.param.size() - 5);
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

// The built-ins find the shared data from the binary, not the working
// directory; VOLOHM_DATA_DIR overrides it, and a wrong one is named.
TEST(NavigateCli, BuiltinsFindTheirDataFromAnyDirectory) {
  const BoundedRun found = VolohmBounded(
      "navigate --scenario builtin:geb079 --controllers planner --quiet", 120,
      "", "/");
  EXPECT_EQ(found.exit_code, 0) << found.output;
  const BoundedRun wrong = VolohmBounded(
      "navigate --scenario builtin:geb079 --controllers planner --quiet", 120,
      "VOLOHM_DATA_DIR=/nonexistent", "/");
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_THAT(wrong.output,
              HasSubstr("the octree /nonexistent/octomap/geb079.bt is not a "
                        "readable file"));
}

// A printed built-in is a scenario file that runs the same run: the
// trajectories of every controller agree to the byte.
// --dry-run checks and shows a scenario without running it, from any
// directory; a broken one is named as a run would name it.
TEST(NavigateCli, ADryRunChecksAndShowsTheScenario) {
  const BoundedRun run = VolohmBounded("navigate --dry-run --scenario " +
                                           std::string(VOLOHM_EXAMPLES) +
                                           "/movingai_random32.yaml",
                                       60, "", "/");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("scenario movingai-random32"));
  EXPECT_THAT(run.output, HasSubstr("world: 32 x 32 cells of 1.00 m"));
  EXPECT_THAT(run.output, HasSubstr("before the events: shortest route"));
  EXPECT_THAT(run.output, HasSubstr("cost, measured here: a scan"));
  EXPECT_THAT(run.output, Not(HasSubstr("recovered")));  // nothing ran

  const std::string bad = Temp("dry_bad.yaml");
  std::ofstream(bad) << "world:\n  grid: |\n    ...\nstart: [0, 0]\n"
                        "goal: [0, 5]\n";
  const CommandRun refused = Volohm("navigate --dry-run --scenario " + bad);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("goal [0, 5] (line 5) is outside the "
                                        "1 x 3 grid"));
}

// --threads below 1 is refused in the words compare uses, before anything
// runs.
TEST(NavigateCli, ThreadsBelowOneAreRefused) {
  const CommandRun refused = Volohm("navigate --quiet --threads 0");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output, HasSubstr("--threads 0: expected >= 1"));
  EXPECT_THAT(refused.output, Not(HasSubstr("recovered")));
}

// A scenario whose events wall the goal in is refused before it runs (it
// ran its whole budget without a word), unless it expects no recovery.
TEST(NavigateCli, AScenarioThatCannotRecoverIsRefusedUnlessExpected) {
  const std::string file = Temp("walled.yaml");
  const std::string text =
      "world:\n  grid: |\n    ....\n    ....\nstart: [0, 0]\n"
      "goal: [1, 3]\nevents:\n  - block: [[0, 3], [1, 2]]\nepisodes: 3\n"
      "timing:\n  max_episodes: 30\n";
  std::ofstream(file) << text;
  const CommandRun refused =
      Volohm("navigate --quiet --controllers planner --scenario " + file);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.output,
              HasSubstr("after its events (block [0, 3] [1, 2]) no route "
                        "leads from the start [0, 0] to the goal [1, 3]"));
  const CommandRun compare = Volohm(
      "compare --quiet --trials 1 --controllers planner --scenario " + file);
  EXPECT_EQ(compare.exit_code, 2);
  EXPECT_THAT(compare.output, HasSubstr("expect_recovery: false"));
  std::ofstream(file) << text << "expect_recovery: false\n";
  const CommandRun ran =
      Volohm("navigate --quiet --controllers planner --scenario " + file);
  EXPECT_EQ(ran.exit_code, 0) << ran.output;
}

TEST(NavigateCli, APrintedBuiltinRunsTheSameRun) {
  const std::string file = Temp("printed.yaml");
  const CommandRun print = Volohm(
      "navigate --print-scenario --scenario builtin:frozenlake4x4 --data-dir " +
      kData);
  ASSERT_EQ(print.exit_code, 0) << print.output;
  std::ofstream(file) << print.output;
  const std::string a = Temp("builtin_run"), b = Temp("file_run");
  ASSERT_EQ(Volohm("navigate --quiet --scenario builtin:frozenlake4x4 "
                   "--data-dir " +
                   kData + " --out " + a)
                .exit_code,
            0);
  ASSERT_EQ(
      Volohm("navigate --quiet --scenario " + file + " --out " + b).exit_code,
      0);
  EXPECT_EQ(volohm::core::ReadTextFile(a + "/trajectory.csv", "trajectory"),
            volohm::core::ReadTextFile(b + "/trajectory.csv", "trajectory"));
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
  std::filesystem::remove(file);
}

TEST(NavigateCli, TheSummarysConfigRepeatsTheRunAndFlagsWin) {
  const std::string a = Temp("cfg_a"), b = Temp("cfg_b"), c = Temp("cfg_c");
  const std::string base =
      "navigate --scenario builtin:frozenlake4x4 --quiet --controllers "
      "learner --seed 6 --out ";
  ASSERT_EQ(Volohm(base + a).exit_code, 0);
  nlohmann::json sa = Summary(a);
  const std::string config = Temp("cfg.json");
  std::ofstream(config) << sa["config"].dump();
  const std::string from_file =
      "navigate --scenario builtin:frozenlake4x4 --quiet --config " + config;
  ASSERT_EQ(Volohm(from_file + " --out " + b).exit_code, 0);
  ASSERT_EQ(Volohm(from_file + " --seed 7 --out " + c).exit_code, 0);
  nlohmann::json sb = Summary(b), sc = Summary(c);
  EXPECT_EQ(sb["config"]["controllers"], "learner");
  EXPECT_EQ(sc["config"]["seed"], 7);
  for (nlohmann::json* s : {&sa, &sb}) {
    (*s)["controllers"]["learner"].erase("compute_ms");
    (*s)["controllers"]["learner"].erase("profile_ms");
  }
  EXPECT_EQ(sa, sb);
  for (const std::string& dir : {a, b, c, config}) {
    std::filesystem::remove_all(dir);
  }
}

// A bad file given to `flag` (--scenario or --config).
struct BadFile {
  const char* name;
  const char* flag;
  const char* text;
  const char* message;
};

class NavigateCliRejects : public ::testing::TestWithParam<BadFile> {};

TEST_P(NavigateCliRejects, WithExitTwoTheFileTheLineAndTheExpectation) {
  const std::string path = Temp(std::string(GetParam().name) + ".yaml");
  std::ofstream(path) << GetParam().text;
  const CommandRun run =
      Volohm(std::string("navigate --quiet ") + GetParam().flag + " " + path);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr(path));
  EXPECT_THAT(run.output, HasSubstr(GetParam().message));
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(
    BadFiles, NavigateCliRejects,
    ::testing::Values(
        BadFile{"missing_key", "--scenario",
                "world:\n  grid: \"..\"\nstart: [0, 0]\n",
                ":1: missing key 'goal'"},
        BadFile{"wrong_type", "--scenario",
                "world:\n  grid: \"..\"\nstart: [0, 0]\ngoal: [0, 1]\n"
                "episodes: lots\n",
                ":5: key 'episodes' has the value 'lots'; expected an "
                "integer"},
        BadFile{"start_in_obstacle", "--scenario",
                "world:\n  grid: \"#.\"\nstart: [0, 0]\ngoal: [0, 1]\n",
                "start [0, 0] (line 3) is inside an obstacle"},
        BadFile{"event_outside", "--scenario",
                "world:\n  grid: \"...\"\nstart: [0, 0]\ngoal: [0, 2]\n"
                "events:\n  - block: [4, 4]\n",
                "the block event (line 6) at [4, 4] is outside the 1 x 3 "
                "grid"},
        BadFile{"unknown_key", "--config", "seed: 1\nlearner:\n  gama: 0.9\n",
                ":3: unknown key 'learner.gama'; expected one of alpha, "
                "gamma, initial_q"},
        BadFile{"bad_controller", "--config", "controllers: planner,robot\n",
                ":1: key 'controllers': unknown controller 'robot'"},
        BadFile{"out_of_range", "--config", "volitional:\n  spike: 2.0\n",
                "volitional.spike = 2 is invalid"},
        BadFile{"bad_notify", "--config", "notify: loudly\n",
                ":1: key 'notify' has the value 'loudly'; expected one of "
                "none, flag, cells"},
        BadFile{"bad_recovery", "--config",
                "planner:\n  recovery:\n    behaviours: clear-around,spin\n",
                "unknown recovery behaviour 'spin'; expected clear-around, "
                "clear-route, clear-all, backup or wait, or none"}),
    [](const ::testing::TestParamInfo<BadFile>& info) {
      return std::string(info.param.name);
    });

}  // namespace
