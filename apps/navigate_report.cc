#include "apps/navigate_report.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/image.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "navigation/nav_world.h"
#include "navigation/navigation_config.h"

namespace volohm::apps {
namespace {

using navigation::NavControllerResult;
using navigation::NavResult;

std::string Number(double value, int decimals) {
  return std::isfinite(value) ? core::Fixed(value, decimals) : "-";
}

nlohmann::json CellsJson(const std::vector<core::Cell>& cells) {
  nlohmann::json out = nlohmann::json::array();
  for (const core::Cell& c : cells) out.push_back({c.row, c.col});
  return out;
}

nlohmann::json PathJson(const std::vector<Eigen::Vector2d>& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector2d& p : path) out.push_back({p.x(), p.y()});
  return out;
}

}  // namespace

std::string FormatNavigateReport(const NavResult& r) {
  const navigation::NavScenario& s = r.options.scenario;
  std::ostringstream out;
  out << "volohm navigate " << s.name << ": " << s.rows << " x " << s.cols
      << " cells of " << s.cell_size << " m, seed " << r.options.seed
      << "; shortest route " << Number(r.optimal_before, 2) << " m, after the "
      << "event " << Number(r.optimal_after, 2) << " m\n\n";
  for (const NavControllerResult& c : r.controllers) {
    out << c.controller.name << ":";
    if (c.controller.kind != navigation::NavControllerKind::kPlanner) {
      out << " pre-trained " << c.pre_episodes << " episodes ("
          << (c.mastered ? "mastered" : "not mastered") << ");";
    }
    out << "\n";
    int false_alarms = 0;
    for (const navigation::NavEventRecord& e : c.events) {
      if (e.type == "false_alarm") {
        ++false_alarms;
        continue;
      }
      out << "  t=" << Number(e.true_time, 1) << " s  world changes (" << e.type
          << "); detected t=" << Number(e.detected_time, 1) << " s from the "
          << e.source << " (latency " << Number(e.latency, 1) << " s, "
          << e.cells.size() << " cell" << (e.cells.size() == 1 ? "" : "s")
          << ")\n";
    }
    if (false_alarms > 0) {
      out << "  " << false_alarms
          << " Om event(s) before the change, while the map was being "
             "learned\n";
    }
    if (c.controller.kind == navigation::NavControllerKind::kPlanner) {
      out << "  " << c.replans << " replan(s) after the change\n";
    }
    out << "  " << (c.recovered ? "recovered" : "did not recover");
    if (c.recovered) {
      out << " " << Number(c.recovery_time, 1) << " s after the change";
      if (c.recovery_episodes > 0) {
        out << ", in " << c.recovery_episodes << " episodes";
      }
    }
    out << "\n";
  }
  core::TextTable table({"controller", "recovered", "time s", "episodes",
                         "hazards", "collisions", "path m", "optimum m",
                         "compute ms"});
  for (const NavControllerResult& c : r.controllers) {
    table.AddRow(
        {c.controller.name, c.recovered ? "yes" : "no",
         Number(c.recovery_time, 1),
         c.recovery_episodes > 0 ? std::to_string(c.recovery_episodes) : "-",
         std::to_string(c.hazards), std::to_string(c.collisions),
         Number(c.path_length, 2), Number(c.optimal_length, 2),
         Number(c.compute_ms, 0)});
  }
  out << "\n" << table.Render();
  core::TextTable profile({"controller", "decisions", "decisions/s", "sensing",
                           "mapping", "checking", "planning",
                           "learning + rest"});
  for (const NavControllerResult& c : r.controllers) {
    const auto share = [&](double ms) {
      return c.compute_ms > 0 ? Number(100 * ms / c.compute_ms, 0) + "%" : "-";
    };
    profile.AddRow(
        {c.controller.name, std::to_string(c.decisions),
         Number(c.compute_ms > 0 ? 1000 * c.decisions / c.compute_ms : NAN, 0),
         share(c.sensing_ms), share(c.mapping_ms), share(c.checking_ms),
         share(c.planning_ms), share(c.learning_ms())});
  }
  out << "\nwhere the compute time went (wall clock)\n" << profile.Render();
  return out.str();
}

nlohmann::json NavigateSummaryJson(const NavResult& r) {
  const navigation::NavScenario& s = r.options.scenario;
  nlohmann::json events = nlohmann::json::array();
  nlohmann::json controllers = nlohmann::json::object();
  for (const NavControllerResult& c : r.controllers) {
    for (const navigation::NavEventRecord& e : c.events) {
      events.push_back({{"controller", c.controller.name},
                        {"type", e.type},
                        {"source", e.source},
                        {"true_time", core::JsonNumber(e.true_time)},
                        {"detected_time", core::JsonNumber(e.detected_time)},
                        {"latency", core::JsonNumber(e.latency)},
                        {"cells", CellsJson(e.cells)}});
    }
    controllers[c.controller.name] = {
        {"rule", c.controller.rule},
        {"mastered", c.mastered},
        {"pre_episodes", c.pre_episodes},
        {"recovered", c.recovered},
        {"recovery_time", core::JsonNumber(c.recovery_time)},
        {"recovery_episodes", c.recovery_episodes > 0
                                  ? nlohmann::json(c.recovery_episodes)
                                  : nlohmann::json()},
        {"hazards", c.hazards},
        {"collisions", c.collisions},
        {"path_length", core::JsonNumber(c.path_length)},
        {"optimal_length", core::JsonNumber(c.optimal_length)},
        {"compute_ms", c.compute_ms},
        {"profile_ms",
         {{"sensing", c.sensing_ms},
          {"mapping", c.mapping_ms},
          {"checking", c.checking_ms},
          {"planning", c.planning_ms},
          {"learning_and_rest", c.learning_ms()}}},
        {"decisions", c.decisions},
        {"replans", c.replans},
        {"route_before", PathJson(c.route_before)},
        {"route_after", PathJson(c.route_after)}};
  }
  nlohmann::json scenario_events = nlohmann::json::array();
  for (const navigation::NavEvent& e : s.events) {
    scenario_events.push_back({{"type", navigation::NavEventKindName(e.kind)},
                               {"cells", CellsJson(e.cells)}});
  }
  return {
      {"command", "navigate"},
      {"schema", core::kOutputSchema},
      {"version", core::Version()},
      {"config", navigation::NavConfigToJson(r.options)},
      {"scenario",
       {{"name", s.name},
        {"spec", s.spec},
        {"episodes", r.options.episodes > 0 ? r.options.episodes : s.episodes},
        {"events", scenario_events}}},
      {"optimal_before", core::JsonNumber(r.optimal_before)},
      {"optimal_after", core::JsonNumber(r.optimal_after)},
      {"events", events},
      {"controllers", controllers}};
}

namespace {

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
  navigation::NavWorld world(s, 0);
  world.ApplyEvents();
  const core::Grid<uint8_t> truth = world.TrueBlockedCells();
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
  const Eigen::Vector2d start = pixel(world.Centre(s.start));
  const Eigen::Vector2d goal = pixel(world.Centre(world.goal()));
  image.DrawDisc(start.x(), start.y(), scale / 4.0, {0, 160, 0});
  image.DrawDisc(goal.x(), goal.y(), scale / 4.0, {200, 0, 200});
  image.WritePng(path);
}

}  // namespace

std::vector<std::string> WriteNavigateOutputs(const std::string& dir,
                                              const NavResult& r) {
  core::EnsureDirectory(dir);
  std::vector<std::string> written;
  core::WriteJsonAtomically(dir + "/summary.json", NavigateSummaryJson(r));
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
  std::ostringstream md;
  md << "# volohm navigate\n\nversion " << core::Version() << "\n\n```\n"
     << FormatNavigateReport(r)
     << "```\n\nFiles: `summary.json`, `trajectory.csv`, `episodes.csv`, "
        "`map.png` (the ground truth after the event, obstacles dark; the "
     << shown
     << " belief at the end over it, occupied space blue-grey and unknown "
        "space beige; the event's cells in orange; the routes before in grey "
        "and after in colour: "
     << colours
     << "; the start green, the goal magenta), `traces.png` (return and "
        "epsilon), and each controller's belief before and after the event as "
        "`.bt` files (octovis opens them).\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
  written.push_back("report.md");
  return written;
}

}  // namespace volohm::apps
