#include "core/output_dir.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "core/check.h"
#include "tests/temp_path.h"

namespace volohm::core {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;
using volohm::testing::FreshTempPath;

TEST(OutputDir, CreatesLocksAndReleasesTheDirectory) {
  const std::string dir = FreshTempPath("output_dir", "fresh/nested");
  {
    const OutputDir out(dir);
    EXPECT_TRUE(fs::is_directory(dir));
    std::ifstream lock(dir + "/.volohm.lock");
    std::string pid;
    lock >> pid;
    EXPECT_EQ(pid, std::to_string(::getpid()));
    std::ofstream(dir + "/result.txt") << "kept";
  }
  EXPECT_FALSE(fs::exists(dir + "/.volohm.lock"));
  EXPECT_TRUE(fs::exists(dir + "/result.txt"));
  const OutputDir again(dir);  // free once released
}

TEST(OutputDir, ASecondClaimIsRefusedNamingTheHolder) {
  const std::string dir = FreshTempPath("output_dir", "held");
  const OutputDir first(dir);
  EXPECT_THAT([&] { OutputDir second(dir); },
              ThrowsMessage<InputError>(HasSubstr(
                  "--out " + dir + " is in use by another volohm run (PID " +
                  std::to_string(::getpid()) + ")")));
}

TEST(OutputDir, ARefusedRunLeavesNoDirectoryItCreated) {
  const std::string dir = FreshTempPath("output_dir", "refused");
  { const OutputDir out(dir); }
  EXPECT_FALSE(fs::exists(dir));
  const std::string nested = FreshTempPath("output_dir", "refused_top");
  { const OutputDir out(nested + "/a/b"); }
  EXPECT_FALSE(fs::exists(nested)) << "every directory it created goes";
  fs::create_directories(dir);
  { const OutputDir out(dir + "/sub"); }
  EXPECT_FALSE(fs::exists(dir + "/sub"));
  EXPECT_TRUE(fs::exists(dir)) << "a directory the user made stays";
}

TEST(OutputDir, RefusesAnInputAFileAndAnUnwritablePlace) {
  const std::string dir = FreshTempPath("output_dir", "input");
  fs::create_directories(dir);
  EXPECT_THAT([&] { OutputDir out(dir + "/.", {dir}); },
              ThrowsMessage<InputError>(
                  HasSubstr("is also an input of this run (" + dir + ")")));
  const std::string file = FreshTempPath("output_dir", "file");
  std::ofstream(file) << "x";
  EXPECT_THAT(
      [&] { OutputDir out(file); },
      ThrowsMessage<InputError>(HasSubstr("exists and is not a directory")));
  EXPECT_THAT(
      [&] { OutputDir out(file + "/sub"); },
      ThrowsMessage<InputError>(HasSubstr("cannot create the directory")));
  EXPECT_THAT([&] { OutputDir out("/proc/volohm_never"); },
              ThrowsMessage<InputError>(HasSubstr("/proc/volohm_never")));
}

}  // namespace
}  // namespace volohm::core
