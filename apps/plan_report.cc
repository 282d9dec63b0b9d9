#include "apps/plan_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/atomic_file.h"
#include "core/csv_table.h"
#include "core/gnuplot.h"
#include "core/json_file.h"
#include "core/text_table.h"
#include "core/version.h"
#include "mapping/map_files.h"
#include "planning/plan_summary.h"

namespace volohm::apps {
namespace {

using planning::PlannerKindName;
using planning::PlanStatusName;

// Pictures with more paths than this show the first ones only.
constexpr size_t kMaxDrawnPaths = 200;

// Full precision for files.
std::string Exact(double value) {
  if (!std::isfinite(value)) return "";
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

core::Rgb PlannerColour(size_t index) {
  static const core::Rgb kPalette[] = {{214, 39, 40},   {31, 119, 180},
                                       {44, 160, 44},   {255, 127, 14},
                                       {148, 103, 189}, {140, 86, 75}};
  return kPalette[index % (sizeof(kPalette) / sizeof(kPalette[0]))];
}

// "#d62728": a colour as gnuplot takes it.
std::string Hex(core::Rgb c) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
  return text;
}

// paths.png: the raster of the map and its paths (`picture`) under metre
// axes, with a title and a legend naming each planner's colour. Without
// gnuplot, the raster alone. Returns whether the legend was drawn.
bool WritePathsFigure(const std::string& dir, const planning::PlanRun& run,
                      const mapping::TopDownPicture& picture) {
  const std::string raster = "paths_data/map_and_paths.png";
  core::EnsureDirectory(dir + "/paths_data");
  picture.image.WritePng(dir + "/" + raster);
  const mapping::TopDownMap& map = picture.map;
  const double width = map.cells.cols() * map.cell_size;
  const double height = map.cells.rows() * map.cell_size;
  const double m_per_px = map.cell_size / picture.scale;
  // The raster is drawn as `volohm map render` draws the map: north up for
  // scanned maps (y up), row 0 on top for grids (y down).
  const bool y_down = !mapping::RowZeroIsSouth(map.format);
  std::ostringstream gp;
  gp << "set termoption noenhanced\nset title 'volohm plan: "
     << run.problems.size() << " problems, " << run.options.planners.size()
     << " planner(s), paths coloured by planner' font ',12'\n"
     << "set size ratio -1\nset xlabel 'x (m)'\nset ylabel 'y (m)"
     << (y_down ? ", row 0 on top as in the map" : "") << "'\n"
     << "set xrange [" << map.origin.x() << ":" << map.origin.x() + width
     << "]\n";
  if (y_down) {
    gp << "set yrange [" << map.origin.y() + height << ":" << map.origin.y()
       << "]\n";
  } else {
    gp << "set yrange [" << map.origin.y() << ":" << map.origin.y() + height
       << "]\n";
  }
  gp << "set key outside right\nset tics out\nplot '" << raster
     << "' binary filetype=png" << (y_down ? " flipy" : "")
     << " dx=" << m_per_px << " dy=" << m_per_px << " origin=("
     << map.origin.x() << "," << map.origin.y() << ") with rgbimage notitle";
  for (size_t p = 0; p < run.options.planners.size(); ++p) {
    gp << ", NaN with lines lw 3 lc rgb '" << Hex(PlannerColour(p))
       << "' title '" << PlannerKindName(run.options.planners[p]) << "'";
  }
  gp << ", NaN with points pt 7 lc rgb '#00a000' title 'start', NaN with "
        "points pt 7 lc rgb '#c800c8' title 'goal'\n";
  const int w = 1000, h = static_cast<int>(std::clamp(
                          800 * height / width + 120, 300.0, 1000.0));
  if (core::RenderGnuplot(dir, "paths", gp.str(), w, h)) return true;
  picture.image.WritePng(dir + "/paths.png");
  return false;
}

}  // namespace

void WritePlanOutputs(const std::string& dir, const planning::PlanRun& run) {
  const planning::PlanningWorld& world = *run.world;
  core::EnsureDirectory(dir);
  std::vector<std::string> header = {"id",     "start_x", "start_y",
                                     "goal_x", "goal_y",  "optimal",
                                     "length", "status",  "plan_ms"};
  const bool several = run.options.planners.size() > 1;
  if (several) header.push_back("planner");
  core::CsvTable csv(header);
  for (const planning::PlanRow& row : run.rows) {
    std::vector<std::string> fields = {std::to_string(row.problem.id),
                                       Exact(row.problem.start.x()),
                                       Exact(row.problem.start.y()),
                                       Exact(row.problem.goal.x()),
                                       Exact(row.problem.goal.y()),
                                       Exact(row.problem.optimal),
                                       Exact(row.length),
                                       PlanStatusName(row.result.status),
                                       Exact(row.result.stats.plan_ms)};
    if (several) fields.push_back(PlannerKindName(row.planner));
    csv.AddRow(fields);
  }
  csv.WriteAtomically(dir + "/results.csv");
  core::CsvTable paths({"id", "planner", "waypoint", "x", "y"});
  for (const planning::PlanRow& row : run.rows) {
    for (size_t i = 0; i < row.result.path.size(); ++i) {
      paths.AddRow({std::to_string(row.problem.id),
                    PlannerKindName(row.planner), std::to_string(i),
                    Exact(row.result.path[i].x()),
                    Exact(row.result.path[i].y())});
    }
  }
  paths.WriteAtomically(dir + "/paths.csv");
  core::WriteJsonAtomically(dir + "/summary.json",
                            planning::PlanSummaryJson(run));

  mapping::TopDownPicture picture = mapping::DrawTopDown(world.top_down());
  const double stroke = std::max(1.0, picture.image.width() / 400.0);
  size_t drawn = 0;
  for (size_t p = 0; p < run.options.planners.size(); ++p) {
    for (const planning::PlanRow& row : run.rows) {
      if (row.planner != run.options.planners[p] || drawn == kMaxDrawnPaths) {
        continue;
      }
      ++drawn;
      const std::vector<Eigen::Vector2d>& path = row.result.path;
      for (size_t i = 1; i < path.size(); ++i) {
        const Eigen::Vector2d a = picture.PixelOf(path[i - 1]);
        const Eigen::Vector2d b = picture.PixelOf(path[i]);
        picture.image.DrawLine(a.x(), a.y(), b.x(), b.y(), PlannerColour(p),
                               stroke);
      }
    }
  }
  for (const planning::PlanProblem& problem : run.problems) {
    const Eigen::Vector2d s = picture.PixelOf(world.ToWorld(problem.start));
    const Eigen::Vector2d g = picture.PixelOf(world.ToWorld(problem.goal));
    picture.image.DrawDisc(s.x(), s.y(), 2 * stroke, {0, 160, 0});
    picture.image.DrawDisc(g.x(), g.y(), 2 * stroke, {200, 0, 200});
  }
  const bool legend = WritePathsFigure(dir, run, picture);

  std::ostringstream md;
  md << "# volohm plan\n\nversion " << core::Version() << "\n\n```\n"
     << planning::FormatPlanReport(run) << "```\n\n"
     << "Files: `results.csv` (one row per problem and planner), "
        "`paths.csv` (their waypoints, world metres), "
        "`summary.json` (the configuration and the figures above), "
        "`paths.png` (the map, the paths coloured by planner"
     << (legend ? " with a legend" : "") << ", starts green and goals magenta)"
     << (run.benchmark_log.empty()
             ? ""
             : ", `" + run.benchmark_log +
                   "` (OMPL's benchmark log, for ompl_benchmark_statistics.py "
                   "and Planner Arena)")
     << ".\n";
  core::WriteFileAtomically(dir + "/report.md", md.str());
}

}  // namespace volohm::apps
