#include "core/gnuplot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/temp_path.h"

namespace volohm::core {
namespace {

namespace fs = std::filesystem;

// A directory name a shell would run (issue 21's reproducer): it is only a
// path, the plot lands in it, and no command ran.
TEST(RenderGnuplot, ADirectoryNameIsNeverRunAsACommand) {
  const fs::path root = volohm::testing::FreshTempPath("gnuplot", "shell");
  const fs::path marker = root / "INJECTED";
  const std::vector<std::string> names = {"o$(touch " + marker.string() + ")",
                                          "b`touch " + marker.string() + "`",
                                          "a\"b", "-o", "with space"};
  for (const std::string& name : names) {
    const fs::path dir = root / name;
    fs::create_directories(dir);
    const bool rendered =
        RenderGnuplot(dir.string(), "line", "plot x with lines notitle");
    EXPECT_TRUE(fs::exists(dir / "line.gp")) << name;
    EXPECT_EQ(rendered, GnuplotAvailable()) << name;
    if (rendered) {
      EXPECT_GT(fs::file_size(dir / "line.png"), 0u) << name;
    }
    EXPECT_FALSE(fs::exists(marker)) << name << " ran as a command";
    for (const auto& entry : fs::directory_iterator(dir)) {
      EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos)
          << entry.path() << " left behind";
    }
  }
  fs::remove_all(root);
}

TEST(RenderGnuplot, AFailedRenderLeavesNoPng) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = volohm::testing::FreshTempPath("gnuplot", "bad");
  fs::create_directories(dir);
  EXPECT_FALSE(RenderGnuplot(dir.string(), "bad", "plot this is not gnuplot"));
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  EXPECT_TRUE(fs::exists(dir / "bad.gp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace volohm::core
