// navigate's replay.html in a real browser: Debian's Chromium, headless,
// loads the page with a driver script of this test's put in front of the
// page's own. The driver steps the time slider and the controller tabs,
// fingerprints the map after each step, and records every error the page
// throws; Chromium prints the resulting DOM, where the driver left its
// findings. A screenshot is taken too, for people to look at.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/text_file.h"
#include "tests/apps/volohm_process.h"
#include "tests/temp_path.h"

namespace volohm::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// Runs at the top of <head>, before the page's script: it sees every error.
constexpr const char* kDriver = R"js(<script>
window.volohmErrors = [];
window.addEventListener("error", e => window.volohmErrors.push(String(e.message)));
window.addEventListener("load", () => {
  const report = { errors: window.volohmErrors, frames: [], tabs: 0, facts: [], views: [] };
  try {
    const slider = document.getElementById("slider");
    const map = document.getElementById("map");
    const tabs = [...document.querySelectorAll("#tabs button")];
    report.tabs = tabs.length;
    for (const tab of tabs) {
      tab.click();
      for (let k = 0; k <= 10; ++k) {
        slider.value = String(k * 100);
        slider.dispatchEvent(new Event("input"));
        report.frames.push(map.toDataURL());
        report.facts.push(document.getElementById("facts").textContent);
      }
    }
    // A flight's view presets, each drawn once.
    const presets = [...document.querySelectorAll("#controls select")].find(
        s => [...s.options].some(o => o.value === "top"));
    for (const option of presets ? [...presets.options] : []) {
      presets.value = option.value;
      presets.dispatchEvent(new Event("change"));
      report.views.push(map.toDataURL());
    }
    document.getElementById("play").click();
    document.getElementById("play").click();
  } catch (e) {
    report.errors.push("driver: " + e.message);
  }
  const out = document.createElement("pre");
  out.id = "volohm-test";
  out.textContent = JSON.stringify(report);
  document.body.appendChild(out);
});
</script>)js";

struct Command {
  int exit_code = -1;
  std::string output;
};

Command Shell(const std::string& command) {
  Command run;
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return run;
  char buffer[65536];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    run.output.append(buffer, n);
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

const char* kChromium =
    "timeout 120 chromium --headless --no-sandbox --disable-gpu "
    "--hide-scrollbars --no-first-run --user-data-dir=";

class ReplayInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(Shell("command -v chromium").exit_code, 0)
        << "chromium is not installed; scripts/install_deps.sh installs it";
  }

  // Loads `page` with the driver in front and returns its findings.
  nlohmann::json Drive(const std::string& page) {
    std::string html = core::ReadTextFile(page, "replay");
    const size_t head = html.find("<head>");
    EXPECT_NE(head, std::string::npos);
    html.insert(head + 6, kDriver);
    const std::string driven = page + ".driven.html";
    std::ofstream(driven) << html;
    const Command dom = Shell(
        std::string(kChromium) + FreshTempPath("chromium", "profile") +
        " --virtual-time-budget=10000 --dump-dom 'file://" + driven + "'");
    EXPECT_EQ(dom.exit_code, 0);
    // (Not std::regex: the page holds the whole run, and its recursion
    // overflows the stack on a text that long.)
    const std::string open = "<pre id=\"volohm-test\">";
    const size_t begin = dom.output.find(open);
    const size_t end =
        begin == std::string::npos ? begin : dom.output.find("</pre>", begin);
    if (end == std::string::npos) {
      ADD_FAILURE() << "the driver left no report; the page printed:\n"
                    << dom.output.substr(0, 2000);
      return {};
    }
    std::string text =
        dom.output.substr(begin + open.size(), end - begin - open.size());
    for (const auto& [entity, c] :
         {std::pair{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}}) {
      for (size_t at; (at = text.find(entity)) != std::string::npos;) {
        text.replace(at, std::string(entity).size(), c);
      }
    }
    for (size_t at; (at = text.find("&amp;")) != std::string::npos;) {
      text.replace(at, 5, "&");
    }
    return nlohmann::json::parse(text);
  }
};

// The warehouse built-in, every controller: the page loads, steps through
// the run without an error, and shows the run moving.
TEST_F(ReplayInChromium, PlaysEveryControllerWithoutAnError) {
  const std::string out = FreshTempPath("replay", "warehouse");
  const CommandRun run = Volohm(
      "navigate --quiet --scenario builtin:warehouse --episodes 30 --out " +
      out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string page = out + "/replay.html";
  const std::string html = core::ReadTextFile(page, "replay");
  // One file, nothing fetched.
  EXPECT_THAT(html, Not(HasSubstr("http://")));
  EXPECT_THAT(html, Not(HasSubstr("https://")));
  EXPECT_THAT(html, Not(HasSubstr("<link")));

  const nlohmann::json report = Drive(page);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["errors"], nlohmann::json::array()) << report["errors"];
  EXPECT_EQ(report["tabs"], 3);  // planner, learner, hybrid
  const auto& frames = report["frames"];
  ASSERT_EQ(frames.size(), 33u);
  // Within each controller the eleven moments differ: the robot moves and
  // the belief fills in.
  for (int tab = 0; tab < 3; ++tab) {
    std::set<std::string> distinct;
    for (int k = 0; k < 11; ++k) distinct.insert(frames[tab * 11 + k]);
    EXPECT_GE(distinct.size(), 8u) << "controller " << tab;
  }
  // The panel follows the slider: before the change, then after it.
  const std::string first = report["facts"][11];
  const std::string last = report["facts"][21];
  EXPECT_THAT(first, HasSubstr("as it was"));
  EXPECT_THAT(last, HasSubstr("changed at"));
  EXPECT_THAT(last, HasSubstr("after the change"));

  const std::string shot = out + "/replay.png";
  const Command screenshot =
      Shell(std::string(kChromium) + FreshTempPath("chromium", "profile") +
            " --window-size=1100,820 --screenshot='" + shot + "' 'file://" +
            page + "#controller=hybrid&at=0.9'");
  EXPECT_EQ(screenshot.exit_code, 0);
  ASSERT_TRUE(std::filesystem::exists(shot));
  EXPECT_GT(std::filesystem::file_size(shot), 10000u);
  std::cout << "screenshot: " << shot << "\n";
}

// A flight (the hall of tests/data): the same page in an orbit view; every
// moment and every preset view draws something different.
TEST_F(ReplayInChromium, PlaysAFlightInEveryView) {
  const std::string out = FreshTempPath("replay", "flight");
  const CommandRun run =
      Volohm("navigate --quiet --scenario " + std::string(VOLOHM_TEST_DATA) +
             "/flight_hall.yaml --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json report = Drive(out + "/replay.html");
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["errors"], nlohmann::json::array()) << report["errors"];
  EXPECT_EQ(report["tabs"], 3);
  const auto& frames = report["frames"];
  ASSERT_EQ(frames.size(), 33u);
  for (int tab = 0; tab < 3; ++tab) {
    std::set<std::string> distinct;
    for (int k = 0; k < 11; ++k) distinct.insert(frames[tab * 11 + k]);
    EXPECT_GE(distinct.size(), 8u) << "controller " << tab;
  }
  EXPECT_THAT(std::string(report["facts"][11]), HasSubstr("as it was"));
  EXPECT_THAT(std::string(report["facts"][21]), HasSubstr("changed at"));
  const auto& views = report["views"];
  ASSERT_EQ(views.size(), 3u);  // isometric, top, side
  EXPECT_EQ(std::set<std::string>(views.begin(), views.end()).size(), 3u);
}

// A scenario's name is data, not markup: one that closes the page's script
// block shows as text.
TEST_F(ReplayInChromium, AScenarioNameCannotInjectMarkup) {
  const std::string dir = FreshTempPath("replay", "hostile");
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/s.yaml")
      << "name: \"</script><script>throw new Error('injected')</script>\"\n"
         "description: \"x <!--<script> y \xff\"\n"
         "world:\n  grid: |\n    ....\n    ....\nstart: [0, 0]\n"
         "goal: [1, 3]\nevents:\n  - block: [0, 2]\n";
  const CommandRun run = Volohm(
      "navigate --quiet --controllers planner "
      "--scenario " +
      dir + "/s.yaml --out " + dir + "/out");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json report = Drive(dir + "/out/replay.html");
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["errors"], nlohmann::json::array()) << report["errors"];
  EXPECT_EQ(report["tabs"], 1);
}

}  // namespace
}  // namespace volohm::testing
