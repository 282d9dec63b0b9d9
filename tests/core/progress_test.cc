#include "core/progress.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace volohm::core {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Everything written to `file` so far.
std::string Contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char buffer[256];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    text.append(buffer, n);
  }
  return text;
}

void Sleep(double seconds) {
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

// Off a terminal (a scheduler's log): a line per interval with done/total,
// the share and an ETA, and a last line at the end.
TEST(Progress, WritesLinesWithAnEtaOffATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress("compare", 10, true, file, false, 0.05);
    progress.Tick(2);
    Sleep(0.08);
    progress.Tick(2);  // 4/10 after one interval: a line
    progress.Tick(1);  // too soon for another
  }
  const std::string text = Contents(file);
  EXPECT_THAT(text, HasSubstr("compare: 4/10 (40%), 0s elapsed, ETA 0s\n"));
  EXPECT_THAT(text, Not(HasSubstr("5/10 (50%), 0s elapsed, ETA")));
  EXPECT_THAT(text, HasSubstr("compare: 5/10 (50%), 0s elapsed, done\n"));
  EXPECT_THAT(text, Not(HasSubstr("\r")));
  std::fclose(file);
}

// A run shorter than one interval leaves the log alone, and --quiet
// silences everything.
TEST(Progress, ShortAndQuietRunsWriteNothing) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress("navigate", 10, true, file, false, 60);
    progress.Tick(10);
  }
  {
    Progress progress("navigate", 10, false, file, true, 0);
    Sleep(0.01);
    progress.Tick(10);
  }
  EXPECT_EQ(Contents(file), "");
  std::fclose(file);
}

TEST(Progress, DrawsABarWithTheTotalOnATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    Progress progress("replicate", 4, true, file, true, 0);
    Sleep(0.12);
    progress.Tick(1);
    Sleep(0.12);
    progress.Tick(3);
  }
  const std::string text = Contents(file);
  EXPECT_THAT(text, HasSubstr("\rreplicate [#######"));
  EXPECT_THAT(text, HasSubstr("] 1/4  0s  ETA 0s"));
  EXPECT_THAT(text, HasSubstr("] 4/4  0s  done"));
  EXPECT_EQ(text.back(), '\n');
  std::fclose(file);
}

TEST(Progress, PrintsDurations) {
  EXPECT_EQ(Progress::Duration(42.4), "42s");
  EXPECT_EQ(Progress::Duration(65), "1m05s");
  EXPECT_EQ(Progress::Duration(3720), "1h02m");
  EXPECT_EQ(Progress::Duration(-1), "0s");
}

}  // namespace
}  // namespace volohm::core
