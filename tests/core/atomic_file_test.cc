#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/json_file.h"

namespace volohm::core {
namespace {

std::string TempDir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("volohm_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Issue 21's symlink attack: another user plants a link where the
// temporary would go. The writer neither follows it nor fails.
TEST(AtomicFile, APlantedLinkIsNeitherFollowedNorOverwritten) {
  namespace fs = std::filesystem;
  const std::string dir = TempDir("atomic_link");
  const std::string victim = dir + "/victim";
  WriteFileAtomically(victim, "precious");
  const std::string target = dir + "/out.bt";
  for (const std::string& planted :
       {target + ".tmp",
        target + ".tmp." + std::to_string(::getpid()) + ".0"}) {
    fs::create_symlink(victim, planted);
  }
  WriteFileAtomically(target, "new");
  EXPECT_EQ(Read(target), "new");
  EXPECT_EQ(Read(victim), "precious");
  EXPECT_TRUE(
      fs::is_symlink(target + ".tmp." + std::to_string(::getpid()) + ".0"));
  fs::remove_all(dir);
}

TEST(AtomicFile, WritesContentsAndLeavesNoTemporary) {
  const std::string dir = TempDir("atomic");
  WriteFileAtomically(dir + "/a.txt", "first");
  WriteFileAtomically(dir + "/a.txt", "second");
  EXPECT_EQ(Read(dir + "/a.txt"), "second");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++files;
  }
  EXPECT_EQ(files, 1);
}

// Written piece by piece: nothing under the name until Commit; destroyed
// uncommitted, the earlier file stays and no temporary is left.
TEST(AtomicFileWriter, AppearsWholeOnCommitAndNotAtAllWithout) {
  const std::string dir = TempDir("atomic_writer");
  const std::string path = dir + "/out.csv";
  WriteFileAtomically(path, "old\n");
  {
    AtomicFileWriter file(path);
    file.Write("new ");
    EXPECT_EQ(Read(path), "old\n");
  }
  EXPECT_EQ(Read(path), "old\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  AtomicFileWriter file(path);
  file.Write("new ");
  file.Write("rows\n");
  file.Commit();
  EXPECT_EQ(Read(path), "new rows\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(AtomicFile, UnwritableDirectoryIsNamed) {
  try {
    WriteFileAtomically("/nonexistent_dir/x.txt", "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir/x.txt"),
              std::string::npos);
  }
}

TEST(JsonFile, NonFiniteNumbersBecomeNull) {
  const std::string dir = TempDir("json");
  WriteJsonAtomically(dir + "/s.json",
                      {{"a", JsonNumber(NAN)}, {"b", JsonNumber(1.5)}});
  const auto parsed = nlohmann::json::parse(Read(dir + "/s.json"));
  EXPECT_TRUE(parsed["a"].is_null());
  EXPECT_DOUBLE_EQ(parsed["b"].get<double>(), 1.5);
}

}  // namespace
}  // namespace volohm::core
