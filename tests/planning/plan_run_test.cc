#include "planning/plan_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/check.h"
#include "planning/plan_summary.h"

namespace volohm::planning {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kArena =
    std::string(VOLOHM_SHARED_DATA) + "/movingai/dao/arena.map";

PlanRunOptions AStarOnArena() {
  PlanRunOptions o;
  o.scenario = kArena + ".scen";  // the map is found beside it
  o.problems = 3;
  o.job.planners = {PlannerKind::kAStar};
  return o;
}

TEST(PlanRunOptions, DefaultIsValid) {
  EXPECT_NO_THROW(PlanRunOptions().Validate());
}

TEST(RunPlan, SolvesAScenariosProblemsAtTheirOptimum) {
  long announced = 0;
  int finished = 0;
  PlanHooks hooks;
  hooks.start = [&](long rows) { announced = rows; };
  hooks.row_finished = [&] { ++finished; };
  const PlanRun run = RunPlan(AStarOnArena(), hooks);
  EXPECT_EQ(run.map, kArena);
  ASSERT_EQ(run.rows.size(), 3u);
  EXPECT_EQ(announced, 3);
  EXPECT_EQ(finished, 3);
  for (const PlanRow& row : run.rows) {
    EXPECT_TRUE(row.result.solved());
    EXPECT_NEAR(row.ratio(), 1.0, 1e-6);
  }
  EXPECT_THAT(FormatPlanReport(run), HasSubstr("3 problem(s) from"));
  EXPECT_EQ(PlanSummaryJson(run).at("command"), "plan");
}

TEST(RunPlan, OneStartAndGoalIsAProblem) {
  PlanRunOptions o;
  o.map = kArena;
  o.start = Eigen::Vector2d(19, 26);
  o.goal = Eigen::Vector2d(19, 29);
  o.job.planners = {PlannerKind::kAStar};
  const PlanRun run = RunPlan(o);
  ASSERT_EQ(run.rows.size(), 1u);
  EXPECT_NEAR(run.rows[0].length, 3.0, 1e-9);
}

TEST(RunPlan, NamesWhatIsMissingOrTooMuch) {
  PlanRunOptions neither;
  neither.map = kArena;
  EXPECT_THAT([&] { RunPlan(neither); },
              ThrowsMessage<core::InputError>(HasSubstr("not neither")));
  PlanRunOptions both = AStarOnArena();
  both.start = Eigen::Vector2d(1, 1);
  EXPECT_THAT([&] { RunPlan(both); },
              ThrowsMessage<core::InputError>(HasSubstr("not both")));
  PlanRunOptions start_only = neither;
  start_only.start = Eigen::Vector2d(1, 1);
  EXPECT_THAT([&] { RunPlan(start_only); },
              ThrowsMessage<core::InputError>(HasSubstr(
                  "--start and --goal go together; got only --start")));
  PlanRunOptions bench = AStarOnArena();
  bench.benchmark_runs = 2;
  EXPECT_THAT([&] { RunPlan(bench); },
              ThrowsMessage<core::InputError>(HasSubstr("into --out DIR")));
  bench.benchmark_log = "/tmp/never.log";
  EXPECT_THAT([&] { RunPlan(bench); }, ThrowsMessage<core::InputError>(
                                           HasSubstr("needs an OMPL planner")));
}

}  // namespace
}  // namespace volohm::planning
