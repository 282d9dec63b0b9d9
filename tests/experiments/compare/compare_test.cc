#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/check.h"
#include "experiments/compare/compare_runs.h"
#include "experiments/compare/compare_store.h"
#include "experiments/compare/compare_summary.h"
#include "experiments/compare/movingai_suite.h"
#include "planning/grid_astar.h"

namespace volohm::compare {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(RunList, SeedsDependOnTheScenarioAndTrialAlone) {
  const std::vector<std::string> two = {"builtin:frozenlake4x4",
                                        "builtin:blocking-maze"};
  const std::vector<std::string> one = {"builtin:blocking-maze"};
  const auto a = RunList(two, 3, 9);
  const auto b = RunList(one, 3, 9);
  ASSERT_EQ(a.size(), 6u);
  for (int t = 0; t < 3; ++t) {
    EXPECT_EQ(a[3 + t].seed, b[t].seed);  // the maze's runs, either list
    EXPECT_NE(a[t].seed, a[3 + t].seed);
  }
  EXPECT_NE(RunList(one, 1, 10)[0].seed, b[0].seed);
}

TEST(SuiteScenarios, TheDronesSuiteHoldsTheFlightBuiltins) {
  const std::vector<SuiteScenario> drones =
      SuiteScenarios("drones", VOLOHM_SHARED_DATA);
  ASSERT_EQ(drones.size(), 3u);
  EXPECT_EQ(drones[0].id, "builtin:drone-forest");
  ASSERT_TRUE(drones[0].flight.has_value());
  EXPECT_EQ(drones[0].flight->name, "drone-forest");
  EXPECT_EQ(drones[1].id, "builtin:drone-warehouse");
  EXPECT_EQ(drones[2].id, "builtin:geb079-3d");
  // Ground and flight scenarios in one list keep their kinds.
  const std::vector<SuiteScenario> mixed = ScenarioList(
      {"builtin:frozenlake4x4", "builtin:drone-warehouse"}, VOLOHM_SHARED_DATA);
  EXPECT_FALSE(mixed[0].flight.has_value());
  EXPECT_EQ(mixed[0].scenario.name, "frozenlake4x4");
  EXPECT_TRUE(mixed[1].flight.has_value());
}

TEST(Shard, SlicesPartitionTheRuns) {
  EXPECT_THAT([] { ParseShard("3/2"); },
              ThrowsMessage<core::InputError>(HasSubstr("1 <= K <= N")));
  EXPECT_THROW(ParseShard("1/0"), core::InputError);
  EXPECT_THROW(ParseShard("1/2x"), core::InputError);
  const auto runs = RunList({"builtin:frozenlake4x4"}, 7, 1);
  const Shard a = ParseShard("1/3"), b = ParseShard("2/3"),
              c = ParseShard("3/3");
  for (const CompareRun& r : runs) {
    EXPECT_EQ(a.Contains(r) + b.Contains(r) + c.Contains(r), 1);
  }
}

RunRecord Record(int index, const std::string& name, bool recovered,
                 double time) {
  RunRecord r;
  r.run.index = index;
  r.run.trial = index;
  r.run.seed = 100 + index;
  r.scenario_id = "builtin:x";
  ControllerOutcome o;
  o.name = name;
  o.recovered = recovered;
  o.recovery_time = recovered ? time : NAN;
  o.post_time = time;
  o.recovery_episodes = recovered ? index + 1 : -1;
  o.episode_budget = 10;
  o.path_length = 11;
  o.optimal_length = 10;
  r.controllers.push_back(o);
  return r;
}

TEST(RunRecord, RoundTripsThroughJson) {
  const RunRecord r = Record(3, "volitional", false, 42.5);
  const RunRecord back = RunRecordFromJson(RunRecordToJson(r), "test");
  EXPECT_EQ(back.run.index, 3);
  EXPECT_EQ(back.run.seed, 103u);
  ASSERT_EQ(back.controllers.size(), 1u);
  EXPECT_FALSE(back.controllers[0].recovered);
  EXPECT_TRUE(std::isnan(back.controllers[0].recovery_time));
  EXPECT_EQ(back.controllers[0].post_time, 42.5);
  EXPECT_THAT(
      [] {
        RunRecordFromJson({{"run", 1}}, "runs.jsonl:4");
      },
      ThrowsMessage<core::InputError>(
          HasSubstr("runs.jsonl:4: not a run record")));
}

// Censored runs count at their post time and past the episode budget; the
// summary does not depend on the records' order.
TEST(SummarizeCompare, CountsCensoredRunsAsLowerBounds) {
  const auto controllers = navigation::ParseNavControllers("volitional");
  std::vector<RunRecord> records = {Record(0, "volitional", true, 10),
                                    Record(1, "volitional", true, 30),
                                    Record(2, "volitional", false, 50)};
  const CompareSummary s = SummarizeCompare("x", controllers, records, 1);
  ASSERT_EQ(s.controllers.size(), 1u);
  const ControllerStats& v = s.controllers[0];
  EXPECT_EQ(v.n, 3);
  EXPECT_EQ(v.recovered, 2);
  EXPECT_DOUBLE_EQ(v.time_median, 30);
  EXPECT_DOUBLE_EQ(v.episodes_median, 2);  // 1, 2 and the censored 11
  EXPECT_DOUBLE_EQ(v.path_ratio_median, 1.1);
  EXPECT_EQ(v.times.observed, (std::vector<bool>{true, true, false}));
  std::swap(records[0], records[2]);
  EXPECT_EQ(
      CompareSummaryToJson(SummarizeCompare("x", controllers, records, 1)),
      CompareSummaryToJson(s));
  EXPECT_THAT(
      [&] {
        SummarizeCompare("x", navigation::ParseNavControllers("fixed"), records,
                         1);
      },
      ThrowsMessage<core::InputError>(HasSubstr("no controller 'fixed'")));
}

TEST(SummarizeCompare, ComparesAgainstTheVolitionalLearnerAndThePlanner) {
  std::vector<RunRecord> records;
  for (int i = 0; i < 8; ++i) {
    RunRecord r = Record(i, "volitional", true, 100 + i);
    r.controllers.push_back(Record(i, "planner", true, 1 + i).controllers[0]);
    r.controllers.push_back(Record(i, "fixed", true, 200 + i).controllers[0]);
    records.push_back(r);
  }
  const CompareSummary s = SummarizeCompare(
      "x", navigation::ParseNavControllers("planner,fixed,volitional"), records,
      1);
  // 2 against volitional, 1 against the planner (volitional against the
  // planner is planner against volitional read the other way).
  ASSERT_EQ(s.comparisons.size(), 3u);
  EXPECT_EQ(s.comparisons[0].controller, "planner");
  EXPECT_EQ(s.comparisons[0].against, "volitional");
  EXPECT_DOUBLE_EQ(s.comparisons[0].probability_of_improvement, 1.0);
  EXPECT_LT(s.comparisons[0].van_elteren_p, 0.01);
  EXPECT_DOUBLE_EQ(s.comparisons[1].probability_of_improvement, 0.0);
}

// Every controller x scenario gets its own figures, and detection adds up:
// precision over events, recall over changes (and those in range), false
// alarms per 1,000 scans of the static world.
TEST(SummarizeCompare, TabulatesEachScenarioAndDetection) {
  std::vector<RunRecord> records;
  for (int i = 0; i < 6; ++i) {
    RunRecord r = Record(i, "planner", true, i < 3 ? 10 + i : 100 + i);
    r.scenario_id = i < 3 ? "builtin:a" : "builtin:b";
    ControllerOutcome& o = r.controllers[0];
    o.changes = 1;
    o.detected = i == 5 ? 0 : 1;  // b's last run missed it
    o.in_range = i != 5;
    o.detection_latency = i == 5 ? NAN : 2.0 * i;
    o.repeats = 1;
    o.true_events = o.detected + o.repeats;
    o.false_alarms_after = i == 0 ? 2 : 0;
    o.false_alarms_before = i == 1 ? 1 : 0;
    o.scans_before = 100;
    o.goal_distance = 12;
    o.goal_optimum = 10;
    records.push_back(r);
  }
  const CompareSummary s = SummarizeCompare(
      "x", navigation::ParseNavControllers("planner"), records, 1);
  ASSERT_EQ(s.scenarios.size(), 2u);
  EXPECT_EQ(s.scenarios[0].id, "builtin:a");
  EXPECT_EQ(s.scenarios[0].runs, 3);
  EXPECT_DOUBLE_EQ(s.scenarios[0].controllers[0].time_median, 11);
  EXPECT_DOUBLE_EQ(s.scenarios[1].controllers[0].time_median, 104);
  const ControllerStats& all = s.controllers[0];
  EXPECT_EQ(all.changes, 6);
  EXPECT_EQ(all.detected, 5);
  EXPECT_DOUBLE_EQ(all.recall(), 5.0 / 6);
  EXPECT_DOUBLE_EQ(all.recall_in_range(), 1.0);
  EXPECT_EQ(all.true_events, 11);     // 5 detections + 6 repeats
  EXPECT_EQ(all.events, 11 + 2 + 1);  // and the false alarms
  EXPECT_DOUBLE_EQ(all.false_alarm_rate(), 1000.0 * 1 / 600);
  EXPECT_DOUBLE_EQ(all.latency_median, 4);  // 0, 2, 4, 6, 8
  EXPECT_DOUBLE_EQ(all.goal_ratio_median, 1.2);
  const nlohmann::json j = CompareSummaryToJson(s);
  EXPECT_EQ(j["scenarios"]["builtin:b"]["controllers"]["planner"]["detection"]
             ["detected"],
            2);
  const std::string text = FormatCompareReport(s);
  EXPECT_NE(text.find("per scenario"), std::string::npos);
  EXPECT_NE(text.find("builtin:b"), std::string::npos);
  EXPECT_NE(text.find("0.83 (5/6)"), std::string::npos);
}

// A suite with strata (movingai's near, mid, far) is also pooled per
// stratum, in that order whatever order the runs came in.
TEST(SummarizeCompare, PoolsPerStratum) {
  std::vector<RunRecord> records;
  const char* strata[] = {"far", "near", "mid"};
  for (int i = 0; i < 9; ++i) {
    RunRecord r = Record(i, "planner", true, 10.0 * (i % 3) + i);
    r.stratum = strata[i % 3];
    r.scenario_id =
        std::string("movingai:m:") + std::to_string(i / 3) + ":" + r.stratum;
    records.push_back(r);
  }
  const CompareSummary s = SummarizeCompare(
      "movingai", navigation::ParseNavControllers("planner"), records, 1);
  ASSERT_EQ(s.strata.size(), 3u);
  EXPECT_EQ(s.strata[0].id, "near");
  EXPECT_EQ(s.strata[2].id, "far");
  EXPECT_EQ(s.strata[0].runs, 3);
  EXPECT_DOUBLE_EQ(s.strata[0].controllers[0].time_median, 14);  // 11,14,17
  EXPECT_DOUBLE_EQ(s.strata[2].controllers[0].time_median, 3);   // 0, 3, 6
  const nlohmann::json j = CompareSummaryToJson(s);
  EXPECT_EQ(j["strata"]["mid"]["runs"], 3);
  EXPECT_NE(FormatCompareReport(s).find("per stratum"), std::string::npos);
  const RunRecord back = RunRecordFromJson(RunRecordToJson(records[1]), "t");
  EXPECT_EQ(back.stratum, "near");
}

// A run killed after it created runs.jsonl but before the manifest (the old
// order, found by the random-kill test) resumes as a fresh sweep when the log
// is empty; with runs in it and no manifest, it is refused.
TEST(RunStore, ResumesAnEmptyLogWithoutAManifestAndRefusesRunsWithoutOne) {
  const std::string dir =
      (std::filesystem::temp_directory_path() /
       ("volohm_store_nomanifest_" + std::to_string(getpid())))
          .string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/runs.jsonl").flush();
  CompareManifest m;
  m.suite = "builtin";
  m.scenarios = {"builtin:x"};
  m.controllers = "volitional";
  m.trials = 1;
  {
    RunStore resumed(dir, m, EarlierRuns::kResume);
    EXPECT_TRUE(resumed.finished().empty());
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/manifest.json"));
  std::filesystem::remove(dir + "/manifest.json");
  std::ofstream(dir + "/runs.jsonl")
      << RunRecordToJson(Record(0, "volitional", true, 1)).dump() << "\n";
  EXPECT_THAT(
      [&] { RunStore refused(dir, m, EarlierRuns::kResume); },
      ThrowsMessage<core::InputError>(HasSubstr("holds runs but " + dir +
                                                "/manifest.json is "
                                                "missing")));
  std::filesystem::remove_all(dir);
}

TEST(RunStore, KeepsFinishedRunsDropsATornLineAndRefusesAnotherSweep) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("volohm_store_" + std::to_string(getpid())))
                              .string();
  std::filesystem::remove_all(dir);
  CompareManifest m;
  m.suite = "builtin";
  m.scenarios = {"builtin:x"};
  m.controllers = "volitional";
  m.trials = 3;
  {
    RunStore store(dir, m, EarlierRuns::kRefuse);
    store.Append(RunRecordToJson(Record(0, "volitional", true, 1)));
    store.Append(RunRecordToJson(Record(1, "volitional", true, 2)));
  }
  std::ofstream(dir + "/runs.jsonl", std::ios::app) << "{\"run\": 2, \"sc";
  EXPECT_THAT([&] { RunStore again(dir, m, EarlierRuns::kRefuse); },
              ThrowsMessage<core::InputError>(HasSubstr("pass --resume")));
  {
    RunStore resumed(dir, m, EarlierRuns::kResume);
    EXPECT_EQ(resumed.finished().size(), 2u);
  }
  EXPECT_EQ(ReadRunRecords(dir + "/runs.jsonl").size(), 2u);
  CompareManifest other = m;
  other.trials = 4;
  EXPECT_THAT([&] { RunStore wrong(dir, other, EarlierRuns::kResume); },
              ThrowsMessage<core::InputError>(HasSubstr("another sweep")));
  // --force starts again: another sweep's runs are gone, the file is empty.
  {
    RunStore replaced(dir, other, EarlierRuns::kReplace);
    EXPECT_TRUE(replaced.finished().empty());
  }
  EXPECT_TRUE(ReadRunRecords(dir + "/runs.jsonl").empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace volohm::compare

namespace volohm::compare {
namespace {

const std::string kMovingAi = std::string(VOLOHM_SHARED_DATA) + "/movingai";

core::Grid<uint8_t> CellsOf(const navigation::NavScenario& s, bool after) {
  core::Grid<uint8_t> cells(s.rows, s.cols, 0);
  for (int i = 0; i < cells.size(); ++i) cells[i] = s.Blocked(cells.CellOf(i));
  if (after) {
    for (const navigation::NavEvent& e : s.events) {
      for (const core::Cell& c : e.cells) cells.at(c) = 1;
    }
  }
  return cells;
}

// Each problem's obstacle lands on a shortest route of its abstracted map
// and leaves the goal reachable; the same seed gives the same scenarios.
TEST(MovingAiScenarios, DropAnObstacleOnTheRouteThatKeepsTheGoalReachable) {
  MovingAiSuiteOptions o;
  o.map = kMovingAi + "/dao/arena.map";
  o.scen = kMovingAi + "/dao/arena.map.scen";
  o.problems = 4;
  o.cell_size = 4;
  o.change_at = "mid";
  const std::vector<SuiteScenario> a = MovingAiScenarios(o);
  ASSERT_EQ(a.size(), 4u);
  for (const SuiteScenario& s : a) {
    EXPECT_THAT(s.id, HasSubstr("movingai:arena:"));
    EXPECT_EQ(s.scenario.rows, 13);  // 49 map cells / 4, rounded up
    ASSERT_EQ(s.scenario.events.size(), 1u);
    const auto before =
        planning::GridAStar(CellsOf(s.scenario, false), s.scenario.start,
                            s.scenario.goal, planning::Connectivity::kFour);
    const auto after =
        planning::GridAStar(CellsOf(s.scenario, true), s.scenario.start,
                            s.scenario.goal, planning::Connectivity::kFour);
    ASSERT_TRUE(before.found);
    ASSERT_TRUE(after.found) << s.id;
    const core::Cell block = s.scenario.events[0].cells[0];
    EXPECT_NE(std::find(before.path.begin(), before.path.end(), block),
              before.path.end())
        << s.id;
  }
  const std::vector<SuiteScenario> b = MovingAiScenarios(o);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].scenario.events[0].cells, b[i].scenario.events[0].cells);
  }
}

// With all, each problem once per third of the route ahead of where the
// planners stand at the change: near before mid before far along it.
TEST(MovingAiScenarios, PlaceTheChangeNearHalfwayOrFarAlongTheRoute) {
  MovingAiSuiteOptions o;
  o.map = kMovingAi + "/dao/arena.map";
  o.scen = kMovingAi + "/dao/arena.map.scen";
  o.problems = 3;
  o.cell_size = 2;
  const std::vector<SuiteScenario> all = MovingAiScenarios(o);
  ASSERT_EQ(all.size(), 9u);
  for (size_t p = 0; p < 3; ++p) {
    int last = -1;
    for (size_t k = 0; k < 3; ++k) {
      const SuiteScenario& s = all[3 * p + k];
      EXPECT_EQ(s.stratum, (std::vector<std::string>{"near", "mid", "far"})[k]);
      EXPECT_THAT(s.id, HasSubstr(":" + s.stratum));
      const auto route =
          planning::GridAStar(CellsOf(s.scenario, false), s.scenario.start,
                              s.scenario.goal, planning::Connectivity::kFour);
      const auto at = std::find(route.path.begin(), route.path.end(),
                                s.scenario.events[0].cells[0]);
      ASSERT_NE(at, route.path.end()) << s.id;
      const int index = static_cast<int>(at - route.path.begin());
      const double ahead_of_planner =
          s.scenario.timing.route_fraction * (route.path.size() - 1);
      EXPECT_GT(index, ahead_of_planner) << s.id;
      EXPECT_GT(index, last) << s.id;
      last = index;
    }
  }
  o.change_at = "sideways";
  EXPECT_THAT([&] { MovingAiScenarios(o); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "--change-at sideways: expected near, mid, far or all")));
}

TEST(MovingAiScenarios, RejectsAScenarioFileOfAnotherMap) {
  MovingAiSuiteOptions o;
  o.map = kMovingAi + "/dao/arena.map";
  o.scen = kMovingAi + "/room/8room_000.map.scen";
  EXPECT_THAT([&] { MovingAiScenarios(o); },
              ThrowsMessage<core::InputError>(HasSubstr("8room_000.map.scen")));
  o.scen.clear();
  EXPECT_THAT([&] { MovingAiScenarios(o); },
              ThrowsMessage<core::InputError>(HasSubstr("needs --map FILE")));
}

}  // namespace
}  // namespace volohm::compare
