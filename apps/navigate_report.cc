#include "apps/navigate_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "apps/navigate_replay.h"
#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/image.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "navigation/navigation_summary.h"

namespace volohm::apps {
namespace {

using navigation::NavControllerResult;
using navigation::NavResult;

// The colours of the routes after the event, by controller, and their names
// for the report.
const core::Rgb kRouteColours[] = {
    {214, 39, 40}, {31, 119, 180}, {44, 160, 44}, {148, 103, 189}};
const char* const kRouteColourNames[] = {"red", "blue", "green", "purple"};

// The controller whose belief the map shows: the first learner or hybrid
// (they explore the whole map), else the first.
size_t BeliefShown(const NavResult& r) {
  for (size_t i = 0; i < r.controllers.size(); ++i) {
    if (r.controllers[i].controller.kind !=
        navigation::NavControllerKind::kPlanner) {
      return i;
    }
  }
  return 0;
}

// Ground truth after the event (obstacles dark), the belief of
// BeliefShown() over it (occupied columns blue-grey, unknown space beige),
// the event's cells, the routes before (grey) and after (a colour per
// controller), the start (green) and the goal (magenta).
void DrawMap(const std::string& path, const NavResult& r) {
  const navigation::NavScenario& s = r.options.scenario;
  const core::Grid<uint8_t>& truth = r.truth_after;
  const int scale = std::max(8, 640 / std::max(s.rows, s.cols));
  core::Image image(s.cols * scale, s.rows * scale);
  for (int row = 0; row < s.rows; ++row) {
    for (int col = 0; col < s.cols; ++col) {
      const core::Rgb colour = truth.at({row, col}) ? core::Rgb{40, 40, 40}
                                                    : core::Rgb{250, 250, 250};
      for (int y = 0; y < scale; ++y) {
        for (int x = 0; x < scale; ++x) {
          image.at(col * scale + x, row * scale + y) = colour;
        }
      }
    }
  }
  if (!r.controllers.empty()) {
    const navigation::NavControllerResult& shown =
        r.controllers[BeliefShown(r)];
    const double px = shown.belief_column_size / s.cell_size * scale;
    const core::Grid<mapping::CellState>& belief = shown.belief_after;
    for (int i = 0; i < belief.size(); ++i) {
      const core::Cell column = belief.CellOf(i);
      const mapping::CellState state = belief[i];
      if (state == mapping::CellState::kFree) continue;
      const int x0 = static_cast<int>(column.col * px);
      const int y0 = static_cast<int>(column.row * px);
      const int x1 = static_cast<int>((column.col + 1) * px);
      const int y1 = static_cast<int>((column.row + 1) * px);
      for (int y = y0; y < y1 && y < image.height(); ++y) {
        for (int x = x0; x < x1 && x < image.width(); ++x) {
          core::Rgb& pixel = image.at(x, y);
          if (state == mapping::CellState::kBlocked) {
            pixel = {90, 110, 150};
          } else if (pixel.r > 128) {  // unknown over free space
            pixel = {240, 228, 200};
          }
        }
      }
    }
  }
  for (const navigation::NavEvent& e : s.events) {
    for (const core::Cell& c : e.cells) {
      image.DrawDisc((c.col + 0.5) * scale, (c.row + 0.5) * scale, scale / 3.0,
                     {230, 120, 0});
    }
  }
  const auto pixel = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d((p.x() - s.origin.x()) / s.cell_size * scale,
                           (p.y() - s.origin.y()) / s.cell_size * scale);
  };
  for (size_t i = 0; i < r.controllers.size(); ++i) {
    const auto draw = [&](const std::vector<Eigen::Vector2d>& route,
                          core::Rgb colour, double width) {
      for (size_t k = 1; k < route.size(); ++k) {
        const Eigen::Vector2d a = pixel(route[k - 1]), b = pixel(route[k]);
        image.DrawLine(a.x(), a.y(), b.x(), b.y(), colour, width);
      }
    };
    draw(r.controllers[i].route_before, {170, 170, 170}, 2);
    draw(r.controllers[i].route_after, kRouteColours[i % 4], 3);
  }
  const Eigen::Vector2d start = pixel(r.start_point);
  const Eigen::Vector2d goal = pixel(r.goal_point);
  image.DrawDisc(start.x(), start.y(), scale / 4.0, {0, 160, 0});
  image.DrawDisc(goal.x(), goal.y(), scale / 4.0, {200, 0, 200});
  image.WritePng(path);
}

}  // namespace

std::vector<std::string> WriteNavigateOutputs(const std::string& dir,
                                              const NavResult& r) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  core::WriteJsonAtomically(dir + "/summary.json",
                            navigation::NavigateSummaryJson(r));
  written.push_back("summary.json");

  core::CsvTable trajectory({"controller", "episode", "time", "x", "y"});
  core::CsvTable episodes({"controller", "episode", "post_event", "return",
                           "steps", "epsilon", "outcome", "sim_time"});
  for (const NavControllerResult& c : r.controllers) {
    for (const navigation::NavTrajectoryPoint& p : c.trajectory) {
      trajectory.AddRow({c.controller.name, std::to_string(p.episode),
                         core::Fixed(p.time, 3), core::Fixed(p.position.x(), 3),
                         core::Fixed(p.position.y(), 3)});
    }
    for (const navigation::NavEpisodeRecord& e : c.episodes) {
      episodes.AddRow(
          {c.controller.name, std::to_string(e.index), e.post_event ? "1" : "0",
           core::Fixed(e.episode_return, 3), std::to_string(e.steps),
           core::Fixed(e.epsilon, 4), e.outcome, core::Fixed(e.sim_time, 2)});
    }
  }
  trajectory.WriteAtomically(dir + "/trajectory.csv");
  episodes.WriteAtomically(dir + "/episodes.csv");
  written.push_back("trajectory.csv");
  written.push_back("episodes.csv");

  DrawMap(dir + "/map.png", r);
  written.push_back("map.png");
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

  std::string colours;
  for (size_t i = 0; i < r.controllers.size(); ++i) {
    colours += std::string(i ? ", " : "") + r.controllers[i].controller.name +
               " " + kRouteColourNames[i % 4];
  }
  const std::string shown = r.controllers.empty()
                                ? ""
                                : r.controllers[BeliefShown(r)].controller.name;
  const bool traces =
      std::find(written.begin(), written.end(), "traces.png") != written.end();
  std::ostringstream md;
  md << "# volohm navigate\n\nversion " << core::Version() << "\n\n```\n"
     << navigation::FormatNavigateReport(r)
     << "```\n\nFiles: `summary.json`, `trajectory.csv`, `episodes.csv`, "
        "`map.png` (the ground truth after the event, obstacles dark; the "
     << shown
     << " belief at the end over it, occupied space blue-grey and unknown "
        "space beige; the event's cells in orange; the routes before in grey "
        "and after in colour: "
     << colours
     << "; the start green, the goal magenta), `replay.html` (the run to "
        "watch in a browser), "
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
