#include "core/gnuplot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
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

// Plots rendered side by side are each the PNG RenderGnuplot makes alone, and
// one that fails leaves the others rendered and named in order.
TEST(RenderGnuplots, RendersEachPlotAsRenderGnuplotDoes) {
  if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = volohm::testing::FreshTempPath("gnuplot", "many");
  fs::create_directories(dir);
  const std::vector<GnuplotPlot> plots = {
      {"sine", "plot sin(x) with lines notitle"},
      {"bad", "plot this is not gnuplot"},
      {"small", "plot x*x with lines notitle", 300, 200},
  };
  EXPECT_EQ(RenderGnuplots(dir.string(), plots),
            (std::vector<std::string>{"sine.png", "small.png"}));
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  const fs::path alone = dir / "alone";
  fs::create_directories(alone);
  ASSERT_TRUE(RenderGnuplot(alone.string(), "small", plots[2].body, 300, 200));
  const auto bytes = [](const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(bytes(dir / "small.png"), bytes(alone / "small.png"));
  EXPECT_EQ(bytes(dir / "small.gp"), bytes(alone / "small.gp"));
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos)
        << entry.path() << " left behind";
  }
  fs::remove_all(dir);
}

// A plot that cannot be written throws, once every other has finished: the
// others' PNGs are whole.
TEST(RenderGnuplots, ThrowsWhatAPlotThrowsAfterTheOthersFinish) {
  const fs::path dir = volohm::testing::FreshTempPath("gnuplot", "throws");
  fs::create_directories(dir);
  fs::create_directories(dir /
                         "blocked.gp");  // a directory where a script goes
  const std::vector<GnuplotPlot> plots = {
      {"first", "plot x with lines notitle"},
      {"blocked", "plot x with lines notitle"},
      {"last", "plot x*x with lines notitle"},
  };
  EXPECT_THROW(RenderGnuplots(dir.string(), plots), std::runtime_error);
  if (GnuplotAvailable()) {
    for (const char* name : {"first.png", "last.png"}) {
      EXPECT_GT(fs::file_size(dir / name), 0u) << name;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace volohm::core
