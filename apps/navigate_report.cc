#include "apps/navigate_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "apps/navigate_map.h"
#include "apps/navigate_replay.h"
#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "navigation/navigation_summary.h"

namespace volohm::apps {
namespace {

using navigation::NavControllerResult;
using navigation::NavResult;

}  // namespace

core::CsvTable EpisodesTable() {
  return core::CsvTable({"controller", "episode", "post_event", "return",
                         "steps", "epsilon", "outcome", "sim_time"});
}

void AddEpisodeRows(core::CsvTable& table, const std::string& controller,
                    const std::vector<navigation::NavEpisodeRecord>& episodes) {
  for (const navigation::NavEpisodeRecord& e : episodes) {
    table.AddRow({controller, std::to_string(e.index), e.post_event ? "1" : "0",
                  core::Fixed(e.episode_return, 3), std::to_string(e.steps),
                  core::Fixed(e.epsilon, 4), e.outcome,
                  core::Fixed(e.sim_time, 2)});
  }
}

std::vector<std::string> WriteNavigateOutputs(const std::string& dir,
                                              const NavResult& r) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  core::WriteJsonAtomically(dir + "/summary.json",
                            navigation::NavigateSummaryJson(r));
  written.push_back("summary.json");

  core::CsvTable trajectory({"controller", "episode", "time", "x", "y"});
  core::CsvTable episodes = EpisodesTable();
  for (const NavControllerResult& c : r.controllers) {
    for (const navigation::NavTrajectoryPoint& p : c.trajectory) {
      trajectory.AddRow({c.controller.name, std::to_string(p.episode),
                         core::Fixed(p.time, 3), core::Fixed(p.position.x(), 3),
                         core::Fixed(p.position.y(), 3)});
    }
    AddEpisodeRows(episodes, c.controller.name, c.episodes);
  }
  trajectory.WriteAtomically(dir + "/trajectory.csv");
  episodes.WriteAtomically(dir + "/episodes.csv");
  written.push_back("trajectory.csv");
  written.push_back("episodes.csv");

  const bool map = WriteNavigateMap(dir, r);
  if (map) written.push_back("map.png");
  WriteReplay(dir + "/replay.html", r);
  written.push_back("replay.html");

  // Return and epsilon per episode, relative to the event.
  std::ostringstream data;
  std::vector<std::string> learners;
  for (const NavControllerResult& c : r.controllers) {
    if (c.episodes.empty()) continue;
    learners.push_back(c.controller.name);
    data << "# " << c.controller.name << "\n";
    for (const navigation::NavEpisodeRecord& e : c.episodes) {
      data << e.index - c.pre_episodes + 1 << " " << e.episode_return << " "
           << e.epsilon << "\n";
    }
    data << "\n\n";
  }
  if (!learners.empty()) {
    core::WriteFileAtomically(dir + "/traces.dat", data.str());
    std::ostringstream gp;
    gp << "set title 'return and epsilon around the event'\n"
          "set xlabel 'episode relative to the event'\nset ylabel 'return'\n"
          "set y2label 'epsilon'\nset ytics nomirror\nset y2tics\n"
          "set yrange [-0.05:1.05]\nset y2range [0:1.05]\nset grid\n"
          "set key outside right\n"
          "set arrow from 0.5, graph 0 to 0.5, graph 1 nohead dt 2 lc 'gray'\n"
          "plot ";
    for (size_t i = 0; i < learners.size(); ++i) {
      gp << (i ? ", " : "") << "'traces.dat' index " << i
         << " using 1:2 with points pt 7 ps 0.4 lc " << i + 1 << " title '"
         << learners[i] << " return', 'traces.dat' index " << i
         << " using 1:3 axes x1y2 with lines lw 2 lc " << i + 1 << " title '"
         << learners[i] << " epsilon'";
    }
    if (core::RenderGnuplot(dir, "traces", gp.str()))
      written.push_back("traces.png");
  }

  const bool traces =
      std::find(written.begin(), written.end(), "traces.png") != written.end();
  std::ostringstream md;
  md << "# volohm navigate\n\nversion " << core::Version() << "\n\n```\n"
     << navigation::FormatNavigateReport(r)
     << "```\n\nFiles: `summary.json`, `trajectory.csv`, `episodes.csv`, "
     << (map ? "`map.png` (a panel per controller, north up, in metres: the "
               "ground truth after the change, the controller's belief at "
               "the end, the changed cells, its route before the change and "
               "what it drove after it until it reached the goal), "
             : "`map.gp` and `map_data/` (the map's gnuplot script: gnuplot "
               "is not installed), ")
     << "`replay.html` (the run to watch in a browser), "
     << (traces ? "`traces.png` (return and epsilon), " : "")
     << "and each controller's belief before and after the event as `.bt` "
        "files (octovis opens them).\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");
  for (const NavControllerResult& c : r.controllers) {
    const std::string stem = dir + "/" + c.controller.name + "_belief_";
    if (c.belief_octree_before)
      c.belief_octree_before->Save(stem + "before.bt");
    if (c.belief_octree_after) c.belief_octree_after->Save(stem + "after.bt");
  }
  return written;
}

}  // namespace volohm::apps
