// The crash-safety check: `replicate --out` and `compare --out` are
// killed (SIGKILL) at 20 seeded random moments each. After every kill no
// output file is half-written (temporary files aside, each output parses in
// full; a JSON-lines log may end in one torn line), and the resumed run
// (replicate: run again; compare: --resume) ends with the uninterrupted
// run's summary.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "core/csv_table.h"
#include "core/rng.h"
#include "core/text_file.h"
#include "tests/apps/volohm_process.h"

namespace {

namespace fs = std::filesystem;
using volohm::testing::CommandRun;
using volohm::testing::Volohm;

constexpr int kKills = 20;

std::string Temp(const std::string& name) {
  return volohm::testing::FreshTempPath("crash", name);
}

std::string Read(const fs::path& p) {
  return volohm::core::ReadTextFile(p.string(), "output");
}

// summary.json without what a clock decides.
nlohmann::json Summary(const std::string& dir) {
  nlohmann::json j = nlohmann::json::parse(Read(dir + "/summary.json"));
  j.erase("timing");
  j.erase("wall_seconds");
  if (j.contains("controllers")) {
    for (auto& [name, c] : j["controllers"].items()) c.erase("compute_ms");
  }
  return j;
}

// Every output in `dir` is whole: JSON parses, CSV rows match their header,
// PNGs end in their IEND chunk, text files are not empty, and a JSON-lines
// log's complete lines parse (its last line may be torn). A killed writer's
// temporaries (NAME.tmp.PID.N) are skipped.
void ExpectWholeFiles(const std::string& dir, const std::string& context) {
  if (!fs::exists(dir)) return;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path p = entry.path();
    const std::string name = p.filename().string();
    if (name.find(".tmp.") != std::string::npos || p.extension() == ".tmp") {
      continue;
    }
    SCOPED_TRACE(context + ": " + name);
    const std::string text = Read(p);
    const std::string ext = p.extension().string();
    if (ext == ".json") {
      EXPECT_FALSE(nlohmann::json::parse(text, nullptr, false).is_discarded());
    } else if (ext == ".jsonl") {
      std::istringstream in(text);
      std::string line;
      while (std::getline(in, line)) {
        if (in.eof() && text.back() != '\n') break;  // the torn last line
        EXPECT_FALSE(
            nlohmann::json::parse(line, nullptr, false).is_discarded());
      }
    } else if (ext == ".csv") {
      EXPECT_NO_THROW(volohm::core::CsvDocument::Read(p.string()));
    } else if (ext == ".png") {
      ASSERT_GE(text.size(), 12u);
      EXPECT_EQ(text.substr(text.size() - 8, 4), "IEND");
    } else {
      EXPECT_FALSE(text.empty());
    }
  }
}

// Starts `args` in the background and kills it after `delay`; true when the
// kill landed before the process ended by itself.
bool KillAfter(const std::string& args, std::chrono::microseconds delay) {
  const std::string command =
      std::string(VOLOHM_BINARY) + " " + args + " > /dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  std::this_thread::sleep_for(delay);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// Kills `args --out DIR` kKills times at seeded moments over its measured
// duration, checks the files each time, resumes with `resume_args --out DIR`
// and compares the summary with an uninterrupted run's.
void KillAndResume(const std::string& name, const std::string& args,
                   const std::string& resume_args, uint64_t seed) {
  const std::string reference = Temp(name + "_reference");
  const auto start = std::chrono::steady_clock::now();
  const CommandRun ref = Volohm(args + " --out " + reference);
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  // The reference's wall time bounds the kill moments. A run that ended
  // before its kill was shorter than the delay, which then bounds the rest
  // (the reference may have run slower, beside another test's load).
  auto duration = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::steady_clock::now() - start);
  volohm::core::Rng rng(seed);
  int landed = 0;
  for (int i = 0; i < kKills; ++i) {
    const std::string dir = Temp(name + "_" + std::to_string(i));
    const auto delay = std::chrono::duration_cast<std::chrono::microseconds>(
        duration * rng.Uniform(0.0, 1.1));
    const bool killed = KillAfter(args + " --out " + dir, delay);
    landed += killed;
    if (!killed) duration = std::min(duration, delay);
    ExpectWholeFiles(dir, name + " kill " + std::to_string(i));
    const CommandRun resumed = Volohm(resume_args + " --out " + dir);
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(Summary(dir), Summary(reference)) << name << " kill " << i;
    fs::remove_all(dir);
  }
  // Most kills must land while the run is going, or the test proves little.
  EXPECT_GE(landed, kKills / 2);
  fs::remove_all(reference);
}

TEST(CrashSafety, ReplicateKilledAtRandomMomentsRerunsToTheSameSummary) {
  const std::string args = "replicate --trials 100 --quiet";
  // A kill after the summary landed leaves a finished run: --force reruns.
  KillAndResume("replicate", args, args + " --force", 11);
}

TEST(CrashSafety, CompareKilledAtRandomMomentsResumesToTheSameSummary) {
  const std::string args =
      "compare --scenarios builtin:frozenlake4x4 --trials 6 --quiet "
      "--controllers planner,hybrid,volitional";
  KillAndResume("compare", args, args + " --resume", 12);
}

}  // namespace
