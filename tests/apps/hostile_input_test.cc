// Issue 21's reproducers, end to end: each once crashed, hung, ran a shell
// command, overwrote an input, mixed two runs or left a torn file. Now each
// ends with exit 0 and a correct result, or exit 2 (exit 1 for a full disk)
// and one line naming the input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "core/text_file.h"
#include "tests/apps/bounded_process.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using volohm::testing::BoundedRun;
using volohm::testing::FreshTempPath;
using volohm::testing::VolohmBounded;

const std::string kData = VOLOHM_SHARED_DATA;
const std::string kGeb079 = kData + "/octomap/geb079.bt";
constexpr double kLimit = 60;  // seconds: far above any case here

// AddressSanitizer's shadow memory and quarantine inflate every peak, so the
// memory figures are checked in the plain build only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kMeasuresMemory = false;
#else
constexpr bool kMeasuresMemory = true;
#endif

std::string Slurp(const std::string& path) {
  return volohm::core::ReadTextFile(path, "file");
}

void ExpectRefused(const BoundedRun& run, const std::string& message) {
  EXPECT_FALSE(run.timed_out);
  EXPECT_EQ(run.signal, 0);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_THAT(run.output, StartsWith("volohm: "));
  EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1)
      << run.output;
  EXPECT_THAT(run.output, HasSubstr(message));
}

TEST(HostileInput, AnOutNameIsDataNeverAShellCommand) {
  const std::string dir = FreshTempPath("hostile", "shell");
  fs::create_directories(dir);
  for (const std::string out :
       {"'o$(touch INJECTED)'", "'o`touch INJECTED`'", "'a\"b'", "-o"}) {
    const BoundedRun run = VolohmBounded(
        "replicate --trials 2 --quiet --out " + out, kLimit, "", dir);
    EXPECT_EQ(run.exit_code, 0) << out << "\n" << run.output;
  }
  EXPECT_FALSE(fs::exists(dir + "/INJECTED"));
  EXPECT_TRUE(fs::exists(dir + "/o$(touch INJECTED)/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/a\"b/summary.json"));
  fs::remove_all(dir);
}

TEST(HostileInput, HeightBandsBeyondTheOctreeAreClippedNotCrashed) {
  const std::string png = FreshTempPath("hostile", "band.png");
  const std::string map = FreshTempPath("hostile", "band.map");
  for (const std::string& args :
       {"map info " + kGeb079 + " --z-max 3000",
        "map info " + kGeb079 + " --z-min -1e5",
        "map render " + kGeb079 + " --z-max 3000 --out " + png,
        "map convert " + kGeb079 + " " + map + " --z-min -1e5",
        "plan --map " + kGeb079 +
            " --start 4.5,-0.2 --goal 20,0 --planner astar --z-max 3000 "
            "--quiet"}) {
    const BoundedRun run = VolohmBounded(args, kLimit);
    EXPECT_EQ(run.exit_code, 0) << args << "\n" << run.output;
  }
  fs::remove(png);
  fs::remove(map);
}

TEST(HostileInput, HugeOrTinyOctreeResolutionsAreRefusedNamingTheLine) {
  const std::string text = Slurp(kGeb079);
  for (const std::string res : {"1e-300", "1e300", "1e-5"}) {
    std::string edited = text;
    edited.replace(edited.find("res 0.08"), 8, "res " + res);
    const std::string path = FreshTempPath("hostile", "res.bt");
    std::ofstream(path, std::ios::binary) << edited;
    ExpectRefused(VolohmBounded("map info " + path, kLimit),
                  path + ":6: the header's res = ");
    ExpectRefused(
        VolohmBounded("plan --map " + path + " --start 0,0 --goal 1,1 --quiet",
                      kLimit),
        path + ":6: the header's res = ");
    fs::remove(path);
  }
}

TEST(HostileInput, OversizedConversionsAreRefusedBeforeAnyWork) {
  const std::string out = FreshTempPath("hostile", "big.bt");
  ExpectRefused(
      VolohmBounded("map convert 8x8 " + out + " --cell-size 1000", kLimit),
      "an octree of 0.1 m voxels holds only");
  ExpectRefused(
      VolohmBounded("map convert 8x8 " + out + " --obstacle-height 1e18",
                    kLimit),
      "1e+18 m high");
  ExpectRefused(
      VolohmBounded("map convert 8x8 " + out + " --resolution 1e-6", kLimit),
      "resolution = 1e-06 m is outside");
  ExpectRefused(
      VolohmBounded("map convert " + kData + "/movingai/dao/arena.map " + out +
                        " --resolution 0.01",
                    kLimit),
      "more than the memory cap");
  EXPECT_FALSE(fs::exists(out));
}

TEST(HostileInput, InputsAreReadWithinACap) {
  const std::string sparse = FreshTempPath("hostile", "sparse.bt");
  { std::ofstream(sparse).close(); }
  fs::resize_file(sparse, std::uintmax_t{1} << 30);
  const BoundedRun big = VolohmBounded("map info " + sparse, kLimit);
  ExpectRefused(big,
                "the octree file is 1.00 GiB, more than the 512.0 MiB "
                "an input file may hold");
  if (kMeasuresMemory) {
    EXPECT_LT(big.peak_rss_kib, 200 * 1024) << "read before it was refused";
  }
  fs::remove(sparse);
  const BoundedRun zero = VolohmBounded("navigate --scenario /dev/zero --quiet",
                                        kLimit, "VOLOHM_MEMORY_CAP_MB=64");
  ExpectRefused(zero, "/dev/zero");
  if (kMeasuresMemory) {
    EXPECT_LT(zero.peak_rss_kib, 200 * 1024);
  }
  ExpectRefused(VolohmBounded("replicate --config /tmp --quiet", kLimit),
                "/tmp: the config file (YAML or JSON) is a directory");
  const std::string claim = FreshTempPath("hostile", "claim.map");
  std::ofstream(claim) << "type octile\nheight 100000\nwidth 100000\nmap\n"
                       << "...\n...\n...\n";
  ExpectRefused(VolohmBounded("map info " + claim, kLimit),
                "the map has 3 rows; the header declares height 100000");
  fs::remove(claim);
}

TEST(HostileInput, ScenariosThatHungOrRanBlindAreRefused) {
  const std::string base =
      "name: s\nworld:\n  grid: |\n    ....\n    ....\nstart: [0, 0]\n"
      "goal: [1, 3]\n";
  const auto scenario = [&](const std::string& extra) {
    const std::string path = FreshTempPath("hostile", "s.yaml");
    std::ofstream(path) << base << extra;
    return path;
  };
  ExpectRefused(VolohmBounded("navigate --quiet --scenario " +
                                  scenario("robot: {radius: 1e-9}\n"),
                              kLimit),
                "robot.radius = 1e-09 m; expected at least 0.001 m");
  ExpectRefused(VolohmBounded("navigate --quiet --scenario " +
                                  scenario("robot: {z_max: 100000}\n"),
                              kLimit),
                "robot.z_max reaches 100000 m");
  ExpectRefused(VolohmBounded("navigate --quiet --scenario " +
                                  scenario("sensor: {beams: 10000000}\n"),
                              kLimit),
                "lidar.beams = 10000000 is invalid");
  ExpectRefused(VolohmBounded("navigate --quiet --scenario " +
                                  scenario("sensor: {mount_height: .nan}\n"),
                              kLimit),
                "key 'sensor.mount_height' has the value '.nan'");
  ExpectRefused(
      VolohmBounded(
          "navigate --quiet --scenario " + scenario("start: [0, 1]\n"), kLimit),
      "key 'start' appears again (first at line 6)");
}

TEST(HostileInput, CountsThatExhaustedMemoryAreRefused) {
  ExpectRefused(VolohmBounded("replicate --trials 100000000 --quiet", kLimit),
                "trials = 100000000 is invalid; expected 1 to 100000");
  ExpectRefused(VolohmBounded("compare --trials 2147483647 --quiet", kLimit),
                "--trials 2147483647: expected 1 to 10000");
  for (const std::string flag : {"--trials", "--validate"}) {
    ExpectRefused(
        VolohmBounded("tune --sweep --quiet " + flag + " 2147483647", kLimit),
        flag + " 2147483647: expected");
  }
  ExpectRefused(
      VolohmBounded("tune --sweep --quiet --grid-search 2147483647", kLimit),
      "--grid-search 2147483647: expected at most 1000 rates");
  const std::string config = FreshTempPath("hostile", "counts.yaml");
  std::ofstream(config) << "bootstrap_resamples: 2000000000\n";
  ExpectRefused(VolohmBounded("replicate --quiet --config " + config, kLimit),
                "bootstrap_resamples = 2000000000 is invalid");
  std::ofstream(config) << "metrics: {sampen: {m: 2147483647}}\n";
  ExpectRefused(VolohmBounded("replicate --quiet --config " + config, kLimit),
                "sampen m = 2147483647 is invalid");
  fs::remove(config);
}

// A run refused by the memory cap, or by any other check, leaves no
// directory behind; and --out is checked before the work, not after it.
TEST(HostileInput, ARefusedRunLeavesNothingAndOutIsCheckedFirst) {
  const std::string out = FreshTempPath("hostile", "refused");
  ExpectRefused(VolohmBounded("compare --scenarios builtin:frozenlake4x4 "
                              "--trials 1 --quiet --out " +
                                  out,
                              kLimit, "VOLOHM_MEMORY_CAP_MB=0.001"),
                "more than the memory cap");
  EXPECT_FALSE(fs::exists(out));
  ExpectRefused(VolohmBounded("navigate --scenario /nonexistent.yaml --quiet "
                              "--out " +
                                  out,
                              kLimit),
                "/nonexistent.yaml");
  EXPECT_FALSE(fs::exists(out));
  // Each of these would run for minutes if --out were checked at the end.
  const std::string file = FreshTempPath("hostile", "a_file");
  std::ofstream(file) << "x";
  for (const std::string& args :
       {std::string("replicate --trials 100000 --no-traces"),
        std::string("tune --sweep --trials 10000"),
        "plan --map " + kData + "/movingai/dao/arena.map --scen " + kData +
            "/movingai/dao/arena.map.scen --planner prmstar --time-limit 10",
        std::string(
            "navigate --scenario builtin:warehouse --episodes 100000")}) {
    ExpectRefused(
        VolohmBounded(args + " --quiet --out " + file + "/sub", kLimit),
        "--out " + file + "/sub: cannot create the directory");
  }
  fs::remove(file);
}

TEST(HostileInput, TuneNeverWritesOverTheLogsItReads) {
  const std::string logs = FreshTempPath("hostile", "logs");
  ASSERT_EQ(VolohmBounded("replicate --trials 4 --quiet --out " + logs, kLimit)
                .exit_code,
            0);
  const std::string before = Slurp(logs + "/summary.json");
  ExpectRefused(
      VolohmBounded("tune --from " + logs + " --quiet --out " + logs, kLimit),
      "--out " + logs + " is also an input of this run");
  ExpectRefused(
      VolohmBounded("tune --from " + logs + " --quiet --out " + logs + "/.",
                    kLimit),
      "is also an input of this run");
  EXPECT_EQ(Slurp(logs + "/summary.json"), before);
  fs::remove_all(logs);
}

TEST(HostileInput, ASecondWriterOnOneOutIsRefusedNamingTheFirst) {
  const std::string out = FreshTempPath("hostile", "shared");
  BoundedRun first;
  std::thread writer([&] {
    first = VolohmBounded(
        "replicate --trials 300 --seed 1 --quiet --out " + out, kLimit);
  });
  while (!fs::exists(out + "/.volohm.lock")) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const BoundedRun second = VolohmBounded(
      "replicate --trials 2 --seed 2 --quiet --out " + out, kLimit);
  writer.join();
  ExpectRefused(second,
                "--out " + out + " is in use by another volohm run (PID ");
  EXPECT_EQ(first.exit_code, 0) << first.output;
  EXPECT_FALSE(fs::exists(out + "/.volohm.lock"));
  EXPECT_THAT(Slurp(out + "/summary.json"), HasSubstr("\"seed\": 1"));
  fs::remove_all(out);
}

// OctoMap announces every file it reads or writes on stderr; with --quiet a
// run that writes belief octrees says nothing there.
TEST(HostileInput, QuietRunsLeaveStderrEmpty) {
  const std::string out = FreshTempPath("hostile", "quiet");
  const std::string err = FreshTempPath("hostile", "quiet.err");
  const std::string command =
      std::string(VOLOHM_BINARY) +
      " navigate --scenario builtin:frozenlake4x4 --quiet --data-dir " + kData +
      " --out " + out + " >/dev/null 2>" + err;
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(Slurp(err), "");
  const std::string info = std::string(VOLOHM_BINARY) + " map info " + out +
                           "/planner_belief_after.bt >/dev/null 2>" + err;
  ASSERT_EQ(std::system(info.c_str()), 0);
  EXPECT_EQ(Slurp(err), "");
  fs::remove_all(out);
  fs::remove(err);
}

// The memory cap holds only if each estimate is at least what the run takes.
// With the cap set to the peak measured above the binary's own (a run that
// allocates nothing), every one of these runs must be refused.
TEST(MemoryEstimates, HoldAtOrAboveTheMeasuredPeak) {
  if (!kMeasuresMemory) GTEST_SKIP() << "peaks are not comparable under ASan";
  const long baseline = VolohmBounded("map info 4x4", kLimit).peak_rss_kib;
  const std::string out = FreshTempPath("hostile", "estimate.bt");
  for (const std::string& args :
       {"map convert 8x8 " + out + " --resolution 0.05",
        std::string("replicate --trials 300 --quiet"), "map info " + kGeb079,
        "navigate --quiet --scenario builtin:frozenlake8x8 --data-dir " + kData,
        "navigate --quiet --scenario builtin:warehouse --data-dir " + kData}) {
    const BoundedRun free_run = VolohmBounded(args, kLimit);
    ASSERT_EQ(free_run.exit_code, 0) << args << "\n" << free_run.output;
    const double used_mib =
        std::max(1L, free_run.peak_rss_kib - baseline) / 1024.0;
    const BoundedRun capped = VolohmBounded(
        args, kLimit, "VOLOHM_MEMORY_CAP_MB=" + std::to_string(used_mib));
    EXPECT_EQ(capped.exit_code, 2)
        << args << ": peak " << used_mib << " MiB above the baseline, "
        << "yet the estimate stays under it\n"
        << capped.output;
    EXPECT_THAT(capped.output, HasSubstr("more than the memory cap")) << args;
  }
  fs::remove(out);
}

// A 64 KiB tmpfs: every write that does not fit is exit 1 naming the file,
// and nothing torn is left under a final name. Needs root to mount.
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = FreshTempPath("hostile", "full");
    fs::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") != 0) {
      fs::remove(dir_);
      GTEST_SKIP() << "cannot mount a small tmpfs here (needs root); the "
                      "full-disk cases are not run";
    }
    // Leave 8 KiB: room for the first small file, not for the rest.
    std::ofstream(dir_ + "/filler") << std::string(56 * 1024, 'x');
  }
  void TearDown() override {
    if (dir_.empty() || !fs::exists(dir_)) return;
    ::umount(dir_.c_str());
    fs::remove_all(dir_);
  }
  // Every file under the tmpfs is whole: no temporary, none empty (but
  // compare's journal, runs.jsonl, which is empty until a run finishes and
  // from which --resume goes on).
  void ExpectNothingTorn() {
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << entry.path();
      if (name != "runs.jsonl") {
        EXPECT_GT(entry.file_size(), 0u) << entry.path();
      }
    }
  }
  std::string dir_;
};

TEST_F(FullDisk, ConvertIsExitOneNamingTheFileAndLeavesNoFile) {
  const BoundedRun run = VolohmBounded(
      "map convert 8x8 " + dir_ + "/x.bt --resolution 0.05", kLimit);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr(dir_ + "/x.bt"));
  EXPECT_FALSE(fs::exists(dir_ + "/x.bt"));
  ExpectNothingTorn();
}

TEST_F(FullDisk, CompareNavigateAndBenchmarkLeaveNothingTorn) {
  const std::vector<std::string> commands = {
      "compare --scenarios builtin:frozenlake4x4 --trials 2 --quiet --out " +
          dir_ + "/c --data-dir " + kData,
      "navigate --scenario builtin:frozenlake4x4 --quiet --out " + dir_ +
          "/n --data-dir " + kData,
      "plan --map 4x4 --start 0,0 --goal 3,3 --benchmark 2 --time-limit 0.05 "
      "--quiet --out " +
          dir_ + "/p"};
  for (const std::string& args : commands) {
    const BoundedRun run = VolohmBounded(args, kLimit);
    EXPECT_EQ(run.exit_code, 1) << args << "\n" << run.output;
    EXPECT_THAT(run.output, HasSubstr(dir_)) << args;
    ExpectNothingTorn();
  }
}

}  // namespace
