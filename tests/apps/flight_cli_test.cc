// End-to-end: `volohm navigate` on a flight built-in (issue 20), as a user
// runs it: the report, summary.json and the trajectories in 3D (about 20 s).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/text_file.h"
#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;

TEST(FlightCli, TheWarehouseRunsEndToEnd) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("volohm_flight_e2e_" + std::to_string(getpid())))
                              .string();
  const CommandRun run = Volohm(
      "navigate --scenario builtin:drone-warehouse --quiet --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output,
              HasSubstr("volohm navigate drone-warehouse (flight): 4 x 12 x "
                        "20 cubes of 1 m"));
  const nlohmann::json summary = nlohmann::json::parse(
      volohm::core::ReadTextFile(out + "/summary.json", "summary"));
  EXPECT_EQ(summary["scenario"]["flight"], true);
  for (const char* name : {"planner", "learner", "hybrid"}) {
    SCOPED_TRACE(name);
    const nlohmann::json& c = summary["controllers"][name];
    ASSERT_TRUE(c.is_object());
    EXPECT_GE(c["detection"]["detections"].get<int>(), 1);
  }
  EXPECT_TRUE(summary["controllers"]["planner"]["recovered"].get<bool>());
  const std::string trajectory =
      volohm::core::ReadTextFile(out + "/trajectory.csv", "trajectory");
  EXPECT_THAT(trajectory, HasSubstr("controller,episode,time,x,y,z\n"));
  std::filesystem::remove_all(out);
}

}  // namespace
