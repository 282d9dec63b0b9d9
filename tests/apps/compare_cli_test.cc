// End-to-end: `volohm compare` on the lifted lake. The same summary whatever
// the thread count, from two merged shards, and after a SIGKILL and
// --resume; bad input exits 2 and writes nothing --resume would trust.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "core/text_file.h"
#include "tests/apps/volohm_process.h"

namespace {

using ::testing::HasSubstr;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;

const std::string kSweep =
    "compare --scenarios builtin:frozenlake4x4 --trials 6 --quiet "
    "--controllers planner,hybrid,volitional";

std::string Temp(const std::string& name) {
  return volohm::testing::FreshTempPath("compare_e2e", name);
}

// summary.json without its one wall-clock figure.
nlohmann::json Summary(const std::string& dir) {
  nlohmann::json j = nlohmann::json::parse(
      volohm::core::ReadTextFile(dir + "/summary.json", "summary"));
  for (auto& [name, c] : j["controllers"].items()) c.erase("compute_ms");
  return j;
}

int Lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n;
}

class CompareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    reference_ = new std::string(Temp("reference"));
    const CommandRun run = Volohm(kSweep + " --out " + *reference_);
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*reference_);
    delete reference_;
  }
  static std::string* reference_;
};
std::string* CompareCli::reference_ = nullptr;

TEST_F(CompareCli, WritesTheSummaryTheIssueNames) {
  const nlohmann::json s = Summary(*reference_);
  EXPECT_EQ(s["suite"], "scenarios");
  EXPECT_EQ(s["runs"], 6);
  for (const char* name : {"planner", "hybrid", "volitional"}) {
    const auto& c = s["controllers"][name];
    for (const char* key : {"n", "recovered", "recovery_time", "hazards",
                            "path_ratio", "recovery_episodes"}) {
      EXPECT_TRUE(c.contains(key)) << name << "." << key;
    }
    EXPECT_EQ(c["n"], 6);
  }
  EXPECT_TRUE(s["controllers"]["planner"]["recovery_episodes"].is_null());
  EXPECT_FALSE(s["comparisons"].empty());
  EXPECT_EQ(Lines(*reference_ + "/runs.jsonl"), 6);
  for (const char* file :
       {"manifest.json", "report.md", "recovery_km.png", "recovery_box.png"}) {
    EXPECT_TRUE(std::filesystem::exists(*reference_ + "/" + file)) << file;
  }
}

TEST_F(CompareCli, TheThreadCountDoesNotChangeTheSummary) {
  const std::string dir = Temp("threads");
  ASSERT_EQ(Volohm(kSweep + " --threads 2 --out " + dir).exit_code, 0);
  EXPECT_EQ(Summary(dir), Summary(*reference_));
  std::filesystem::remove_all(dir);
}

TEST_F(CompareCli, TwoShardsMergeIntoTheUnshardedSummary) {
  const std::string a = Temp("shard1"), b = Temp("shard2"), m = Temp("merged");
  ASSERT_EQ(Volohm(kSweep + " --shard 1/2 --out " + a).exit_code, 0);
  ASSERT_EQ(Volohm(kSweep + " --shard 2/2 --out " + b).exit_code, 0);
  EXPECT_EQ(Lines(a + "/runs.jsonl"), 3);
  const CommandRun merge =
      Volohm("compare --merge " + a + " " + b + " --out " + m);
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(Summary(m), Summary(*reference_));
  // Resuming a shard's directory as another shard would compute runs that
  // shard does not hold: refused, naming the shard it holds.
  const CommandRun wrong = Volohm(kSweep + " --shard 2/2 --resume --out " + a);
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_THAT(wrong.output,
              HasSubstr("holds shard 1/2 of this sweep, not 2/2; --resume "
                        "continues the same shard (--shard 1/2)"));
  for (const auto& d : {a, b, m}) std::filesystem::remove_all(d);
}

TEST_F(CompareCli, AKilledRunResumesToTheSameSummary) {
  const std::string dir = Temp("killed");
  const std::string command = std::string(VOLOHM_BINARY) + " " + kSweep +
                              " --out " + dir + " > /dev/null 2>&1";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once some runs, not all, have landed.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (Lines(dir + "/runs.jsonl") < 2 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
  const int landed = Lines(dir + "/runs.jsonl");
  EXPECT_GE(landed, 2);
  EXPECT_LT(landed, 6);
  const CommandRun resumed = Volohm(kSweep + " --out " + dir + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(Lines(dir + "/runs.jsonl"), 6);
  EXPECT_EQ(Summary(dir), Summary(*reference_));
  // Without --resume, a directory with runs is not overwritten.
  const CommandRun again = Volohm(kSweep + " --out " + dir);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.output, HasSubstr("pass --resume"));
  std::filesystem::remove_all(dir);
}

// --config's settings reach the runs and the manifest; a sweep with other
// settings does not resume into it.
TEST(CompareCliConfig, SettingsReachTheRunsAndGuardTheResume) {
  const std::string dir = Temp("config");
  const std::string config = Temp("config.yaml");
  std::ofstream(config) << "volitional:\n  spike: 0.5\n";
  const std::string sweep =
      "compare --scenarios builtin:frozenlake4x4 --trials 1 --quiet "
      "--controllers volitional";
  ASSERT_EQ(Volohm(sweep + " --config " + config + " --out " + dir).exit_code,
            0);
  const nlohmann::json manifest = nlohmann::json::parse(
      volohm::core::ReadTextFile(dir + "/manifest.json", "manifest"));
  EXPECT_EQ(manifest["settings"]["volitional"]["spike"], 0.5);
  const CommandRun other = Volohm(sweep + " --out " + dir + " --resume");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_THAT(other.output, HasSubstr("holds another sweep"));
  std::filesystem::remove_all(dir);
  std::filesystem::remove(config);
}

// The book's mazes, step-wise: a summary per maze and its curves.
TEST(CompareCliSuttonBarto, WritesCumulativeRewardPerMaze) {
  const std::string dir = Temp("sutton_barto");
  const CommandRun run =
      Volohm("compare --suite sutton-barto --trials 2 --quiet --out " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("blocking maze: the walls change after "
                                    "1000 of 3000 steps"));
  const nlohmann::json s = Summary(dir);
  EXPECT_EQ(s["suite"], "sutton-barto");
  EXPECT_EQ(s["runs"], 4);
  for (const char* maze : {"blocking", "shortcut"}) {
    for (const char* agent : {"fixed", "dyna-q", "dyna-q-plus", "volitional"}) {
      EXPECT_EQ(s["mazes"][maze]["controllers"][agent]["n"], 2)
          << maze << " " << agent;
    }
    EXPECT_TRUE(std::filesystem::exists(dir + "/cumulative_" +
                                        std::string(maze) + ".png"));
  }
  std::filesystem::remove_all(dir);
}

struct BadCompare {
  const char* name;
  const char* args;
  const char* message;
};

class CompareCliRejects : public ::testing::TestWithParam<BadCompare> {};

TEST_P(CompareCliRejects, WithExitTwoAndNothingWritten) {
  const std::string dir = Temp(GetParam().name);
  const CommandRun run = Volohm(std::string("compare --quiet ") +
                                GetParam().args + " --out " + dir);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, HasSubstr(GetParam().message));
  EXPECT_FALSE(std::filesystem::exists(dir + "/runs.jsonl"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/manifest.json"));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    BadInput, CompareCliRejects,
    ::testing::Values(
        BadCompare{"controller", "--controllers planner,robot",
                   "unknown controller 'robot'; expected planner[:PLANNER], "
                   "dstar, learner[:RULE], hybrid[:RULE], or a RULE alone"},
        BadCompare{"suite", "--suite mall",
                   "unknown suite 'mall'; expected one of: builtin drones "
                   "movingai sutton-barto"},
        BadCompare{"maze_planner", "--suite sutton-barto --controllers planner",
                   "unknown controller 'planner' for the sutton-barto suite"},
        BadCompare{"shard", "--shard 3/2",
                   "--shard '3/2': expected K/N with 1 <= K <= N"},
        BadCompare{"glob", "--scenarios '/nonexistent/*.yaml'",
                   "scenario pattern '/nonexistent/*.yaml' matches no file"},
        BadCompare{"scen_of_another_map",
                   "--map " VOLOHM_SHARED_DATA
                   "/movingai/dao/arena.map --scen " VOLOHM_SHARED_DATA
                   "/movingai/room/8room_000.map.scen",
                   "8room_000.map.scen"},
        BadCompare{"data_dir", "--suite builtin --data-dir /nonexistent",
                   "the octree /nonexistent/octomap/geb079.bt is not a "
                   "readable file"},
        BadCompare{"trials", "--suite builtin --trials 0",
                   "--trials 0: expected 1 to 10000"},
        BadCompare{"huge_trials", "--suite builtin --trials 2147483647",
                   "--trials 2147483647: expected 1 to 10000"},
        BadCompare{"merge_with_shard", "--merge /tmp --shard 1/2",
                   "--shard belongs to a sweep; --merge combines the shards' "
                   "runs as they are"},
        BadCompare{"merge_with_trials", "--merge /tmp --trials 3",
                   "--trials belongs to a sweep"},
        BadCompare{"merge_with_resume", "--merge /tmp --resume",
                   "--resume belongs to a sweep"}),
    [](const ::testing::TestParamInfo<BadCompare>& info) {
      return std::string(info.param.name);
    });

}  // namespace
