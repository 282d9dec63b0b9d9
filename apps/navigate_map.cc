#include "apps/navigate_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/image.h"
#include "core/text_table.h"
#include "navigation/change_attribution.h"

namespace volohm::apps {
namespace {

using navigation::NavControllerResult;
using navigation::NavResult;

// The controllers' colours, as in the replay.
const char* const kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

constexpr core::Rgb kObstacle{60, 60, 60};
constexpr core::Rgb kFree{252, 252, 252};
constexpr core::Rgb kBeliefBlocked{130, 150, 190};
constexpr core::Rgb kUnknown{240, 228, 200};
constexpr core::Rgb kChanged{230, 120, 0};

// The truth after the change, `c`'s belief at the end over it, and the
// changed cells framed: `scale` pixels per cell, north up (the image's top
// row is the grid's last).
core::Image Raster(const NavResult& r, const NavControllerResult& c,
                   int scale) {
  const navigation::NavScenario& s = r.options.scenario;
  core::Image image(s.cols * scale, s.rows * scale);
  const auto fill = [&](double x0, double y0, double x1, double y1,
                        const auto& paint) {
    for (int y = std::max(0, static_cast<int>(y0));
         y < std::min(image.height(), static_cast<int>(y1)); ++y) {
      for (int x = std::max(0, static_cast<int>(x0));
           x < std::min(image.width(), static_cast<int>(x1)); ++x) {
        paint(image.at(x, y));
      }
    }
  };
  // Grid row `row` spans image rows [(rows - 1 - row) scale, ... + scale).
  for (int row = 0; row < s.rows; ++row) {
    for (int col = 0; col < s.cols; ++col) {
      const int top = (s.rows - 1 - row) * scale;
      const core::Rgb colour = r.truth_after.at({row, col}) ? kObstacle : kFree;
      fill(col * scale, top, (col + 1) * scale, top + scale,
           [&](core::Rgb& p) { p = colour; });
    }
  }
  const double px = c.belief_column_size / s.cell_size * scale;
  const core::Grid<mapping::CellState>& belief = c.belief_after;
  for (int i = 0; i < belief.size(); ++i) {
    const mapping::CellState state = belief[i];
    if (state == mapping::CellState::kFree) continue;
    const core::Cell column = belief.CellOf(i);
    const double bottom = image.height() - column.row * px;
    fill(column.col * px, bottom - px, (column.col + 1) * px, bottom,
         [&](core::Rgb& p) {
           if (p.r < 128) return;  // a true obstacle stays dark
           p = state == mapping::CellState::kBlocked ? kBeliefBlocked
                                                     : kUnknown;
         });
  }
  const int frame = std::max(2, scale / 8);
  for (const navigation::NavEvent& e : s.events) {
    for (const core::Cell& cell : e.cells) {
      const int x0 = cell.col * scale, y0 = (s.rows - 1 - cell.row) * scale;
      const auto paint = [&](core::Rgb& p) { p = kChanged; };
      fill(x0, y0, x0 + scale, y0 + frame, paint);
      fill(x0, y0 + scale - frame, x0 + scale, y0 + scale, paint);
      fill(x0, y0, x0 + frame, y0 + scale, paint);
      fill(x0 + scale - frame, y0, x0 + scale, y0 + scale, paint);
    }
  }
  return image;
}

// Where the robot stood when the world changed: the planner, on its way;
// a learner, at the start of its next episode.
Eigen::Vector2d PositionAtChange(const NavResult& r,
                                 const NavControllerResult& c) {
  if (!std::isfinite(c.change_time)) {
    return Eigen::Vector2d::Constant(NAN);  // no change: no mark
  }
  if (c.controller.learns()) {
    return r.start_point;
  }
  Eigen::Vector2d at = r.start_point;
  for (const navigation::NavTrajectoryPoint& p : c.trajectory) {
    if (p.time > c.change_time) break;
    at = p.position;
  }
  return at;
}

// The path driven from the change until the robot first reached the goal
// (or the run ended), one gnuplot block per episode so that the jump back
// to the start is not drawn; and whether it reached the goal.
std::string DrivenPath(const NavResult& r, const NavControllerResult& c,
                       bool* reached) {
  constexpr size_t kMaxPoints = 20000;
  std::ostringstream dat;
  const Eigen::Vector2d start = PositionAtChange(r, c);
  dat << start.x() << " " << start.y() << "\n";
  int episode = -2;
  size_t points = 0;
  *reached = false;
  for (const navigation::NavTrajectoryPoint& p : c.trajectory) {
    if (!(p.time > c.change_time)) continue;
    if (episode != -2 && p.episode != episode) {
      dat << "\n" << r.start_point.x() << " " << r.start_point.y() << "\n";
    }
    episode = p.episode;
    dat << p.position.x() << " " << p.position.y() << "\n";
    if ((p.position - r.goal_point).norm() < 1e-3) {
      *reached = true;
      break;
    }
    if (++points >= kMaxPoints) break;
  }
  return dat.str();
}

// The shortest of a planner's trips from the start after the change's
// (0 when it drove none, or reached the goal on none).
int ShortestTrip(const NavControllerResult& c) {
  int best = 0;
  for (size_t i = 1; i < c.trips.size(); ++i) {
    if (c.trips[i].length < (best > 0 ? c.trips[best].length : INFINITY)) {
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<Eigen::Vector2d> TripPath(const NavControllerResult& c, int trip) {
  std::vector<Eigen::Vector2d> path;
  for (const navigation::NavTrajectoryPoint& p : c.trajectory) {
    if (trip > 0 && p.episode == trip) path.push_back(p.position);
  }
  return path;
}

std::string Points(const std::vector<Eigen::Vector2d>& path) {
  std::ostringstream dat;
  for (const Eigen::Vector2d& p : path) dat << p.x() << " " << p.y() << "\n";
  return path.empty() ? "NaN NaN\n" : dat.str();
}

// "planner: recovered 81.2 s after the change", then on a second line
// "drove 48.1 m to the goal, 4.06x the optimum".
std::string PanelTitle(const NavControllerResult& c) {
  std::ostringstream t;
  t << c.controller.name << ": ";
  if (c.recovered) {
    t << "recovered " << core::Fixed(c.recovery_time, 1)
      << " s after the change";
    if (c.recovery_episodes > 0)
      t << " (" << c.recovery_episodes << " episodes)";
  } else {
    t << "did not recover";
  }
  if (std::isfinite(c.goal_distance)) {
    t << "\ndrove " << core::Fixed(c.goal_distance, 1) << " m to the goal, "
      << core::Fixed(c.goal_distance / c.goal_optimum, 2) << "x the optimum "
      << core::Fixed(c.goal_optimum, 1) << " m";
  } else {
    t << "\nnever reached the goal after the change";
  }
  if (const int trip = ShortestTrip(c)) {
    const navigation::NavTripRecord& shortest = c.trips[trip];
    t << "\nits shortest trip from the start (" << trip << " of "
      << c.trips.size() - 1 << "): " << core::Fixed(shortest.length, 1) << " m";
    if (shortest.optimum > 0) {
      t << ", " << core::Fixed(shortest.length / shortest.optimum, 2)
        << "x the optimum";
    }
  }
  return t.str();
}

// A round length near a fifth of `extent` metres: 1, 2 or 5 times a power
// of ten.
double ScaleBar(double extent) {
  const double target = extent / 5;
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= target) return m * decade;
  }
  return decade;
}

// A gnuplot string in double quotes: backslashes and quotes escaped, new
// lines as \n.
std::string Quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '\n') {
      out += "\\n";
    } else {
      if (ch == '"' || ch == '\\') out += '\\';
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace

bool WriteNavigateMap(const std::string& dir, const NavResult& r) {
  const navigation::NavScenario& s = r.options.scenario;
  if (r.controllers.empty()) return false;
  const double width = s.cols * s.cell_size, height = s.rows * s.cell_size;
  const int scale = std::max(4, 720 / std::max(s.rows, s.cols));
  core::EnsureDirectory(dir + "/map_data");
  const size_t n = r.controllers.size();
  // Side by side, or stacked for a map much wider than tall.
  const bool stacked = width > 2 * height;
  const int panel_w = stacked ? 1400 : 620;
  const int panel_h = static_cast<int>(
      std::clamp(panel_w * height / width + 170, 300.0, 900.0));
  std::ostringstream gp;
  std::string changes;
  for (const navigation::NavEvent& e : s.events) {
    changes += std::string(changes.empty() ? "" : "; ") +
               navigation::NavEventKindName(e.kind) + " " +
               navigation::CellList(e.cells, 4);
  }
  const double bar = ScaleBar(width);
  const bool grid_world = !s.grid.empty();
  const double bar_y =
      grid_world ? s.origin.y() + 0.95 * height : s.origin.y() + 0.05 * height;
  const double label_y =
      grid_world ? s.origin.y() + 0.90 * height : s.origin.y() + 0.10 * height;
  // Scenario and controller names are text, not gnuplot's markup.
  gp << "set termoption noenhanced\n";
  gp << "set multiplot layout " << (stacked ? n : 1) << ", "
     << (stacked ? 1 : n) << " title "
     << Quoted(s.name + ", seed " + std::to_string(r.options.seed) +
               ": the change (" + changes +
               ") and how each controller drove "
               "after it")
     << " font ',13'\n"
     << "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)'\n"
     << "set xrange [" << s.origin.x() << ":" << s.origin.x() + width
     << "]\n"
     // A grid world keeps its text's orientation, row 0 on top, as `volohm
     // map render` draws grid maps; scanned worlds are drawn y up.
     << (grid_world ? "set yrange [" + std::to_string(s.origin.y() + height) +
                          ":" + std::to_string(s.origin.y()) + "]\n"
                    : "set yrange [" + std::to_string(s.origin.y()) + ":" +
                          std::to_string(s.origin.y() + height) + "]\n")
     << (grid_world ? "set ylabel 'y (m), row 0 on top as in the map'\n" : "")
     << "set key below horizontal maxcols 3 width -3 font ',9'\n"
     << "set tics out\n"
     << "set arrow 1 from " << s.origin.x() + 0.04 * width << "," << bar_y
     << " to " << s.origin.x() + 0.04 * width + bar << "," << bar_y
     << " nohead lw 5 lc rgb 'black' front\n"
     << "set label 1 '" << core::FormatDouble(bar) << " m' at "
     << s.origin.x() + 0.04 * width << "," << label_y << " front font ',9'\n";
  for (size_t i = 0; i < n; ++i) {
    const NavControllerResult& c = r.controllers[i];
    const std::string stem = "map_data/" + std::to_string(i);
    Raster(r, c, scale).WritePng(dir + "/" + stem + ".png");
    bool reached = false;
    core::WriteFileAtomically(dir + "/" + stem + "_driven.dat",
                              DrivenPath(r, c, &reached));
    core::WriteFileAtomically(dir + "/" + stem + "_before.dat",
                              Points(c.route_before));
    const Eigen::Vector2d at = PositionAtChange(r, c);
    core::WriteFileAtomically(dir + "/" + stem + "_marks.dat",
                              Points({r.start_point, r.goal_point, at}));
    std::vector<Eigen::Vector2d> recoveries;
    for (const navigation::NavRecoveryRecord& rec : c.recoveries) {
      recoveries.push_back(rec.position);
    }
    if (!recoveries.empty()) {
      core::WriteFileAtomically(dir + "/" + stem + "_recoveries.dat",
                                Points(recoveries));
    }
    const std::vector<Eigen::Vector2d> trip = TripPath(c, ShortestTrip(c));
    if (!trip.empty()) {
      core::WriteFileAtomically(dir + "/" + stem + "_trip.dat", Points(trip));
    }
    const char* colour = kColours[i % 4];
    const double m_per_px = s.cell_size / scale;
    gp << "set title " << Quoted(PanelTitle(c)) << " font ',10'\n"
       << "plot '" << stem << ".png' binary filetype=png dx=" << m_per_px
       << " dy=" << m_per_px << " origin=(" << s.origin.x() << ","
       << s.origin.y() << ") with rgbimage notitle, "
       << "NaN with boxes fs solid lc rgb '#3c3c3c' title 'obstacle', "
       << "NaN with boxes fs solid lc rgb '#8296be' title 'believed blocked', "
       << "NaN with boxes fs solid lc rgb '#f0e4c8' title 'unknown', "
       << "NaN with boxes fs empty border lc rgb '#e67800' lw 3 title "
          "'changed cells', '"
       << stem << "_before.dat' with lines dt 2 lw 2 lc rgb '#707070' title "
       << "'route before the change', '" << stem
       << "_driven.dat' with lines lw 2 lc rgb '" << colour << "' title "
       << Quoted(reached ? "driven after the change, to the goal"
                         : "driven after the change (never at the goal)")
       << ", '" << stem
       << "_marks.dat' every ::0::0 with points pt 7 ps 1.6 lc rgb "
          "'#00a000' title 'start', '"
       << stem
       << "_marks.dat' every ::1::1 with points pt 7 ps 1.6 lc rgb "
          "'#c800c8' title 'goal', '"
       << stem
       << "_marks.dat' every ::2::2 with points pt 9 ps 1.8 lc rgb 'black' "
          "title 'where it stood at the change'";
    if (!trip.empty()) {
      gp << ", '" << stem << "_trip.dat' with lines dt 3 lw 3 lc rgb '"
         << colour << "' title 'its shortest later trip, from the start'";
    }
    if (!recoveries.empty()) {
      gp << ", '" << stem
         << "_recoveries.dat' with points pt 3 ps 2 lw 2 lc rgb '#d00000' "
            "title 'recovery behaviour (no path on the belief)'";
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  const int canvas_w = stacked ? panel_w : panel_w * static_cast<int>(n);
  const int canvas_h = stacked ? panel_h * static_cast<int>(n) : panel_h;
  return core::RenderGnuplot(dir, "map", gp.str(), canvas_w, canvas_h + 40);
}

}  // namespace volohm::apps
